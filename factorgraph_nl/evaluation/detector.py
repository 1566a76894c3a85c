"""The "Auto" condition: a seeded simulated object detector replaces the hand-labelled objects.

The paper's Auto row used a semantic map whose *objects* came from a camera-based detector
(Felzenszwalb et al., 2008); the room polygons stayed hand-labelled. Likewise here only the
places file's ``objects`` are replaced; places (names, aliases, polygons) are kept as they are.
Every hand-labelled object independently

* is **missed** with probability ``miss_rate`` (0.20),
* otherwise is reported with its class **confused** with probability ``confusion_rate``
  (0.15) for a look-alike class from :data:`CONFUSIONS` (classes without look-alikes are never
  confused), at its position plus Gaussian noise of ``position_sigma`` (0.20 m), kept on free
  floor;

and for every hand-labelled object a **false positive** appears with probability
``false_positive_rate`` (0.10): a spurious object of a class drawn uniformly from the map's
classes, at a uniformly drawn free cell. Same places, rates and seed give the same detections.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

__all__ = ["CONFUSIONS", "DetectorRates", "auto_world", "detect_objects"]

#: Look-alike classes a detector mixes up (symmetric where both classes occur).
CONFUSIONS: dict[str, tuple[str, ...]] = {
    "microwave": ("oven",),
    "oven": ("microwave",),
    "couch": ("chair",),
    "chair": ("couch",),
    "refrigerator": ("vending machine",),
    "vending machine": ("refrigerator",),
    "printer": ("copier",),
    "copier": ("printer",),
    "desk": ("table",),
    "table": ("desk",),
    "tv": ("computer",),
    "computer": ("tv",),
    "sink": ("toilet",),
    "toilet": ("sink",),
    "whiteboard": ("projector",),
    "projector": ("whiteboard",),
    "bookshelf": ("cabinet",),
    "bed": ("couch",),
}


@dataclass(frozen=True)
class DetectorRates:
    """The simulated detector's error rates (module docstring).

    Examples
    --------
    >>> DetectorRates().miss_rate, DetectorRates().false_positive_rate
    (0.2, 0.1)
    """

    miss_rate: float = 0.20
    confusion_rate: float = 0.15
    false_positive_rate: float = 0.10
    position_sigma: float = 0.20


def _free_draws(roadmap: Any, rng: np.random.Generator, count: int) -> np.ndarray:
    xmin, xmax, ymin, ymax = roadmap.map.extent()
    found: list[np.ndarray] = []
    while sum(len(f) for f in found) < count:
        draws = rng.uniform([xmin, ymin], [xmax, ymax], size=(max(64, 4 * count), 2))
        found.append(draws[np.asarray(roadmap.map.is_free(draws), bool)])
    return np.vstack(found)[:count]


def detect_objects(
    places: Any, roadmap: Any, seed: int, rates: DetectorRates = DetectorRates()
) -> tuple[Any, ...]:
    """Simulated detections of ``places.objects`` (a tuple of SceneObject).

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("aws-small-house")
    >>> found = detect_objects(world.places, world.roadmap, seed=0)
    >>> found == detect_objects(world.places, world.roadmap, seed=0)
    True
    """
    from factorgraph_nl.world.places import SceneObject

    rng = np.random.default_rng([int(seed), 40961])
    truth = list(places.objects)
    reported: list[tuple[str, np.ndarray]] = []
    for thing in truth:
        missed, confused = rng.random() < rates.miss_rate, rng.random() < rates.confusion_rate
        noise = rng.normal(0.0, rates.position_sigma, 2)
        if missed:
            continue
        class_name = thing.class_name
        if confused and class_name in CONFUSIONS:
            class_name = str(rng.choice(CONFUSIONS[class_name]))
        xy = np.asarray(thing.xy, float) + noise
        if not bool(np.asarray(roadmap.map.is_free(xy[None])).ravel()[0]):
            xy = np.asarray(thing.xy, float)  # noise into a wall: keep the true position
        reported.append((class_name, xy))
    classes = sorted({t.class_name for t in truth})
    spurious = int(rng.binomial(len(truth), rates.false_positive_rate)) if truth else 0
    if spurious:
        for xy in _free_draws(roadmap, rng, spurious):
            reported.append((str(rng.choice(classes)), xy))
    counts: dict[str, int] = {}
    objects = []
    for class_name, xy in reported:
        counts[class_name] = counts.get(class_name, 0) + 1
        objects.append(SceneObject(f"{class_name} {counts[class_name]}", class_name, xy))
    return tuple(objects)


def auto_world(world: Any, seed: int, rates: DetectorRates = DetectorRates()) -> Any:
    """A copy of ``world`` whose objects come from the simulated detector (places unchanged).

    The cached world is not touched.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("aws-small-house")
    >>> auto = auto_world(world, seed=1)
    >>> auto.places.names() == world.places.names(), auto is world
    (True, False)
    """
    places = replace(world.places, objects=detect_objects(world.places, world.roadmap, seed, rates))
    return replace(world, places=places)
