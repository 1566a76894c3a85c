"""The simulated detector's rates on a large seeded sample match the documented ones."""

from dataclasses import replace

import numpy as np

from factorgraph_nl.evaluation.detector import DetectorRates, auto_world, detect_objects
from factorgraph_nl.world import load_world
from factorgraph_nl.world.places import SceneObject


def test_rates_on_a_large_sample():
    world = load_world("aws-small-house")
    spot = np.array([1.0, 3.5])  # free floor in the dining room
    assert bool(world.map.is_free(spot[None])[0])
    count = 4000
    truth = tuple(SceneObject(f"couch {k + 1}", "couch", spot) for k in range(count))
    places = replace(world.places, objects=truth)
    rates = DetectorRates()
    found = detect_objects(places, world.roadmap, seed=11, rates=rates)
    near = [o for o in found if np.linalg.norm(np.asarray(o.xy) - spot) < 1.5]
    far = [o for o in found if np.linalg.norm(np.asarray(o.xy) - spot) >= 1.5]
    kept = len(near) / count
    confused = sum(o.class_name == "chair" for o in near) / max(1, len(near))
    spurious = len(far) / count
    # 4000 draws: standard errors below 0.007; allow about 4 of them (spurious objects that
    # land within 1.5 m of the spot are counted as kept, a few per thousand at most).
    assert abs(kept - (1 - rates.miss_rate)) < 0.03
    assert abs(confused - rates.confusion_rate) < 0.03
    assert abs(spurious - rates.false_positive_rate) < 0.03
    assert all(bool(world.map.is_free(np.asarray(o.xy)[None])[0]) for o in found)


def test_same_seed_same_detections_and_the_cached_world_is_untouched():
    world = load_world("willow")
    before = tuple(world.places.objects)
    first, second = auto_world(world, seed=5), auto_world(world, seed=5)
    assert [(o.name, o.class_name, tuple(o.xy)) for o in first.places.objects] == [
        (o.name, o.class_name, tuple(o.xy)) for o in second.places.objects
    ]
    assert world.places.objects == before
    assert first.places.places == world.places.places  # rooms stay hand-labelled
    assert auto_world(world, seed=6).places.objects != first.places.objects
