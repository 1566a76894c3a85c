"""Landmark regions for demonstrations: the map's places, plus regions derived from free space.

Maps without a places file still need landmarks, so every world gets regions derived from its
roadmap: *rooms* (discs or squares of 1.2-3.5 m around roadmap end and junction nodes),
*corridors* (rectangles around straight 6-15 m stretches of pathlets: for along, down,
across) and *roadside* regions (discs beside a pathlet, so a route can pass them: past, by).
A willow-style places file adds its hand-drawn polygons as rooms. The choice is seeded and
recorded in the training manifest.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from factorgraph_nl.models.demonstrations.motion import Router, arc_positions, at_arc
from factorgraph_nl.world.entities import Region

__all__ = ["LandmarkRegion", "derive_regions"]


@dataclass(frozen=True, eq=False)
class LandmarkRegion:
    """A landmark region with the roadmap node demonstrations route to (or through).

    Examples
    --------
    >>> r = LandmarkRegion("room", Region.disc((0.0, 0.0), 2.0), 3, "node 3")
    >>> r.kind, r.node
    ('room', 3)
    """

    kind: str  # "room", "corridor" or "roadside"
    region: Region
    node: int  # a roadmap node inside (room, corridor) or next to (roadside) the region
    name: str
    axis: np.ndarray | None = None  # unit direction of a corridor or of the road beside it
    anchor: np.ndarray | None = None  # roadside: the point of the road closest to the region

    def to_dict(self) -> dict:
        """A JSON-ready record (kind, name, node, polygon rounded to cm).

        Examples
        --------
        >>> LandmarkRegion("room", Region.disc((0.0, 0.0), 1.0), 3, "n3").to_dict()["kind"]
        'room'
        """
        return {
            "kind": self.kind,
            "name": self.name,
            "node": int(self.node),
            "polygon": np.round(self.region.polygon, 2).tolist(),
        }


def _square(center: np.ndarray, half: float, angle: float) -> np.ndarray:
    corners = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], dtype=float) * half
    c, s = np.cos(angle), np.sin(angle)
    return center + corners @ np.array([[c, s], [-s, c]])


def _rooms(world, router: Router, rng: np.random.Generator, count: int) -> list[LandmarkRegion]:
    rooms = []
    places = getattr(getattr(world, "places", None), "places", ())
    nodes_xy = np.array([router.xy(n) for n in router.nodes])
    for place in places:
        inside = place.contains(nodes_xy)
        if inside.any():
            node = router.nodes[int(np.flatnonzero(inside)[0])]
            region = Region(place.polygon, place.centroid, place.center, place.radius)
            rooms.append(LandmarkRegion("room", region, node, place.name))
    for node in rng.permutation(router.nodes)[:count]:
        node = int(node)
        center = router.xy(node) + rng.normal(0, 0.3, 2)
        size = rng.uniform(1.2, 3.5)
        if rng.random() < 0.5:
            region = Region.disc(center, size)
        else:
            region = Region(_square(center, size, rng.uniform(0, np.pi / 2)))
        if region.contains(router.xy(node)):
            rooms.append(LandmarkRegion("room", region, node, f"room at node {node}"))
    return rooms


def _straight_stretches(router: Router) -> list[tuple[object, float, float]]:
    """(pathlet, start arc, end arc) of stretches that stay within 0.5 m of their chord."""
    stretches = []
    for pathlet in router.roadmap.pathlets:
        line, cum = pathlet.polyline, arc_positions(pathlet.polyline)
        if cum[-1] < 6.0:
            continue
        for start in np.arange(0.0, cum[-1] - 6.0, 3.0):
            end = min(start + 15.0, cum[-1])
            points = at_arc(line, np.linspace(start, end, 20))
            chord = points[-1] - points[0]
            length = np.linalg.norm(chord)
            if length < 6.0:
                continue
            normal = np.array([-chord[1], chord[0]]) / length
            if np.abs((points - points[0]) @ normal).max() < 0.5:
                stretches.append((pathlet, float(start), float(end)))
                break
    return stretches


def _corridors(router: Router, rng: np.random.Generator, count: int) -> list[LandmarkRegion]:
    corridors = []
    stretches = _straight_stretches(router)
    for index in rng.permutation(len(stretches))[:count]:
        pathlet, start, end = stretches[int(index)]
        a, b = at_arc(pathlet.polyline, np.array([start, end]))
        axis = (b - a) / np.linalg.norm(b - a)
        normal = np.array([-axis[1], axis[0]])
        half_width = rng.uniform(0.7, 1.3)
        polygon = np.array(
            [
                a - normal * half_width,
                b - normal * half_width,
                b + normal * half_width,
                a + normal * half_width,
            ]
        )
        node = (
            pathlet.u
            if np.linalg.norm(router.xy(pathlet.u) - a) < np.linalg.norm(router.xy(pathlet.v) - a)
            else pathlet.v
        )
        corridors.append(
            LandmarkRegion("corridor", Region(polygon), int(node), f"corridor {pathlet.id}", axis)
        )
    return corridors


def _roadside(router: Router, rng: np.random.Generator, count: int) -> list[LandmarkRegion]:
    regions = []
    long_pathlets = [p for p in router.roadmap.pathlets if p.length >= 6.0 and p.u != p.v]
    for index in rng.permutation(len(long_pathlets))[:count]:
        pathlet = long_pathlets[int(index)]
        cum = arc_positions(pathlet.polyline)
        arc = rng.uniform(0.35, 0.65) * cum[-1]
        before, here, after = at_arc(pathlet.polyline, np.array([arc - 1.0, arc, arc + 1.0]))
        axis = (after - before) / max(np.linalg.norm(after - before), 1e-9)
        normal = np.array([-axis[1], axis[0]]) * rng.choice([-1.0, 1.0])
        radius = rng.uniform(0.5, 1.5)
        gap = rng.uniform(0.3, 2.2)
        region = Region.disc(here + normal * (radius + gap), radius)
        regions.append(
            LandmarkRegion(
                "roadside", region, int(pathlet.u), f"beside pathlet {pathlet.id}", axis, here
            )
        )
    return regions


def derive_regions(world, router: Router, rng: np.random.Generator, count: int = 30):
    """Rooms, corridors and roadside regions of one world, ``count`` of each at most.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> world = load_world("willow-2010")
    >>> regions = derive_regions(world, Router(world.roadmap), np.random.default_rng(0), 5)
    >>> sorted({r.kind for r in regions})
    ['corridor', 'roadside', 'room']
    """
    return (
        _rooms(world, router, rng, count)
        + _corridors(router, rng, count)
        + _roadside(router, rng, count)
    )
