"""Hand-made worlds and motions for the judge and trace tests (no map needed)."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.world.places import Place, Places, SceneObject

DT = 0.5


def box(name: str, x0: float, y0: float, x1: float, y1: float) -> Place:
    """An axis-aligned rectangle place, built from the contract's fields only."""
    polygon = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=float)
    centroid = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    return Place(name=name, aliases=(), polygon=polygon, centroid=centroid)


def disc(name: str, cx: float, cy: float, r: float) -> Place:
    """A disc place (polygon as a 32-gon, as the contract stores discs)."""
    angles = np.arange(32) * 2 * np.pi / 32
    polygon = np.stack([cx + r * np.cos(angles), cy + r * np.sin(angles)], axis=1)
    return Place(
        name=name,
        aliases=(),
        polygon=polygon,
        centroid=np.array([cx, cy]),
        center=np.array([cx, cy]),
        radius=r,
    )


def world_places() -> Places:
    """kitchen [10,12]x[-1,1], lounge [-12,-10]x[-1,1], hall [0,20]x[-1,1] shifted to y=10,
    column disc at (10, 3) r=1, big room [30,40]x[-5,5], a fridge inside the kitchen and a
    plant standing in no place."""
    places = (
        box("kitchen", 10, -1, 12, 1),
        box("lounge", -12, -1, -10, 1),
        box("hall", 0, 9, 20, 11),
        disc("column", 10, 3, 1),
        box("big room", 30, -5, 40, 5),
    )
    objects = (
        SceneObject("refrigerator 1", "refrigerator", np.array([11.5, 0.5])),
        SceneObject("plant 1", "plant", np.array([-5.0, 5.0])),
    )
    return Places(places=places, objects=objects, source="")


def path(*legs: tuple[float, float, float], start: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    """Positions every DT seconds: from ``start`` along legs (x, y, seconds), constant speed
    per leg; a leg with the same point is a wait."""
    points = [np.array(start, dtype=float)]
    for x, y, seconds in legs:
        here = points[-1]
        steps = max(round(seconds / DT), 1)
        target = np.array([x, y], dtype=float)
        for i in range(1, steps + 1):
            points.append(here + (target - here) * i / steps)
    return np.array(points)


def pad(track: np.ndarray, length: int) -> np.ndarray:
    """Repeat the last row until ``track`` has ``length`` rows."""
    if len(track) >= length:
        return track[:length]
    return np.vstack([track, np.repeat(track[-1:], length - len(track), axis=0)])


def sdc(verb: str | None, relation: str | None = None, landmark: str | None = None) -> dict:
    return {"figure": "you", "verb": verb, "relation": relation, "landmark": landmark}


def room_map():
    """A 20 x 10 m room (0.1 m cells): walls round it, a wall at x = 10 from y = 0 to 7
    (so the way from left to right goes over the top), and a closed box x 15..19, y 1..4."""
    from factorgraph_nl.world.maps import FREE, OCCUPIED, OccupancyMap

    grid = np.full((100, 200), FREE, dtype=np.int8)
    grid[:2, :] = grid[-2:, :] = OCCUPIED
    grid[:, :2] = grid[:, -2:] = OCCUPIED
    grid[:70, 99:101] = OCCUPIED
    grid[10:41, 150:152] = grid[10:41, 189:191] = OCCUPIED  # box sides
    grid[10:12, 150:191] = grid[39:41, 150:191] = OCCUPIED  # box bottom and top
    return OccupancyMap.from_array(grid, resolution=0.1, name="testroom")


_ROADMAP = {}


def room_roadmap():
    """The roadmap of :func:`room_map` (built once per process)."""
    if "roadmap" not in _ROADMAP:
        from factorgraph_nl.world.roadmap import build_roadmap

        _ROADMAP["roadmap"] = build_roadmap(room_map())
    return _ROADMAP["roadmap"]
