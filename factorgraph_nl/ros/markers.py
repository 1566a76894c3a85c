"""Markers for RViz and Foxglove: the places (outline and name) and the committed plan.

Examples
--------
>>> from factorgraph_nl.world import load_world
>>> msg = place_markers(load_world("willow").places, 0.0)
>>> sorted({m.ns for m in msg.markers})
['place_names', 'places']
"""

from __future__ import annotations

from typing import Any

import numpy as np

from factorgraph_nl.ros.messages import _header, _pose, make

__all__ = ["place_markers", "plan_markers"]


def _point(xy: Any) -> Any:
    return make("geometry_msgs/msg/Point", x=float(xy[0]), y=float(xy[1]), z=0.0)


def _color(r: float, g: float, b: float, a: float = 1.0) -> Any:
    return make("std_msgs/msg/ColorRGBA", r=r, g=g, b=b, a=a)


def place_markers(places: Any, t: float) -> Any:
    """Each place's outline (a closed line strip) and its name (text facing the viewer).

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> places = load_world("willow").places
    >>> len(place_markers(places, 0.0).markers) == 2 * len(places)
    True
    """
    markers = []
    for k, place in enumerate(places.places):
        ring = np.vstack([place.polygon, place.polygon[:1]])
        markers.append(
            make(
                "visualization_msgs/msg/Marker",
                header=_header(t),
                ns="places",
                id=k,
                type=4,  # LINE_STRIP
                pose=_pose((0.0, 0.0)),
                scale=make("geometry_msgs/msg/Vector3", x=0.05, y=0.0, z=0.0),
                color=_color(0.2, 0.45, 0.8, 0.9),
                points=[_point(p) for p in ring],
            )
        )
        markers.append(
            make(
                "visualization_msgs/msg/Marker",
                header=_header(t),
                ns="place_names",
                id=k,
                type=9,  # TEXT_VIEW_FACING
                pose=_pose(place.centroid),
                scale=make("geometry_msgs/msg/Vector3", x=0.0, y=0.0, z=0.5),
                color=_color(0.1, 0.25, 0.6),
                text=place.name,
            )
        )
    return make("visualization_msgs/msg/MarkerArray", markers=markers)


def plan_markers(route: np.ndarray, goal: tuple[float, float, float], t: float) -> Any:
    """The committed plan as a line and the next goal as an arrow (ids fixed: each replaces
    the last).

    Examples
    --------
    >>> msg = plan_markers(np.array([[0.0, 0.0], [1.0, 0.0]]), (1.0, 0.0, 0.0), 0.0)
    >>> [m.type for m in msg.markers]
    [4, 0]
    """
    line = make(
        "visualization_msgs/msg/Marker",
        header=_header(t),
        ns="plan",
        id=0,
        type=4,
        pose=_pose((0.0, 0.0)),
        scale=make("geometry_msgs/msg/Vector3", x=0.08, y=0.0, z=0.0),
        color=_color(0.1, 0.6, 0.2),
        points=[_point(p) for p in np.asarray(route, dtype=float).reshape(-1, 2)],
    )
    arrow = make(
        "visualization_msgs/msg/Marker",
        header=_header(t),
        ns="goal",
        id=0,
        type=0,  # ARROW
        pose=_pose(goal[:2], goal[2]),
        scale=make("geometry_msgs/msg/Vector3", x=0.6, y=0.12, z=0.12),
        color=_color(0.9, 0.2, 0.2),
    )
    return make("visualization_msgs/msg/MarkerArray", markers=[line, arrow])
