"""Human-like motion along roadmap routes: speed changes, hesitations, lateral wobble.

A demonstrator chooses *where* a mover goes (a polyline, usually a roadmap route) and this
module decides *how*: :func:`speed_profile` draws a per-step speed with slow variation and
random pauses, :func:`walk` integrates it along the polyline, and :func:`wobble` adds a smooth
sideways offset so no two demonstrations of the same route coincide.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import pairwise

import networkx as nx
import numpy as np

__all__ = [
    "Router",
    "arc_positions",
    "at_arc",
    "hold",
    "speed_profile",
    "walk",
    "wobble",
]


def arc_positions(polyline: np.ndarray) -> np.ndarray:
    """Cumulative arc length at each vertex of a (K, 2) polyline.

    Examples
    --------
    >>> arc_positions(np.array([[0.0, 0], [3, 4], [3, 5]])).tolist()
    [0.0, 5.0, 6.0]
    """
    steps = np.linalg.norm(np.diff(polyline, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(steps)])


def at_arc(polyline: np.ndarray, arc: np.ndarray) -> np.ndarray:
    """Points at arc lengths ``arc`` (clipped to the polyline): (M,) -> (M, 2).

    Examples
    --------
    >>> at_arc(np.array([[0.0, 0], [2, 0]]), np.array([-1.0, 0.5, 9.0])).tolist()
    [[0.0, 0.0], [0.5, 0.0], [2.0, 0.0]]
    """
    cum = arc_positions(polyline)
    arc = np.clip(np.asarray(arc, dtype=float), 0.0, cum[-1])
    return np.stack([np.interp(arc, cum, polyline[:, 0]), np.interp(arc, cum, polyline[:, 1])], 1)


def speed_profile(
    rng: np.random.Generator,
    steps: int,
    *,
    dt: float,
    speed: float,
    variation: float = 0.2,
    pause_rate: float = 0.04,
    pause_seconds: tuple[float, float] = (0.5, 2.5),
) -> np.ndarray:
    """Per-step speeds (m/s): ``speed`` modulated by a slow AR(1) factor, with pauses.

    ``pause_rate`` is the chance per second of starting a hesitation, during which the
    speed drops to zero for a duration drawn uniformly from ``pause_seconds``.

    Examples
    --------
    >>> v = speed_profile(np.random.default_rng(0), 50, dt=0.1, speed=1.0, pause_rate=0.0)
    >>> v.shape, bool((v > 0.4).all())
    ((50,), True)
    """
    keep = np.exp(-dt / 3.0)  # ~3 s correlation time
    noise = rng.normal(0.0, variation * np.sqrt(1 - keep**2), steps)
    factor = np.empty(steps)
    level = rng.normal(0.0, variation)
    for i in range(steps):
        level = keep * level + noise[i]
        factor[i] = level
    speeds = speed * np.clip(1.0 + factor, 0.4, 1.6)
    t = 0
    while t < steps:
        if rng.random() < pause_rate * dt:
            length = int(rng.uniform(*pause_seconds) / dt)
            speeds[t : t + length] = 0.0
            t += length
        t += 1
    return speeds


def walk(polyline: np.ndarray, speeds: np.ndarray, *, dt: float, start_arc: float = 0.0):
    """Positions (T, 2) of a mover covering ``polyline`` at ``speeds``; it stops at the end.

    Returns the positions and the arc length reached at each step.

    Examples
    --------
    >>> xy, arc = walk(np.array([[0.0, 0], [1, 0]]), np.full(4, 5.0), dt=0.1)
    >>> xy[:, 0].tolist(), arc.tolist()
    ([0.0, 0.5, 1.0, 1.0], [0.0, 0.5, 1.0, 1.0])
    """
    total = arc_positions(polyline)[-1]
    arc = start_arc + np.concatenate([[0.0], np.cumsum(speeds[:-1] * dt)])
    arc = np.minimum(arc, total)
    return at_arc(polyline, arc), arc


def hold(xy: np.ndarray, steps: int) -> np.ndarray:
    """``xy`` (T, 2) padded (or cut) to ``steps`` by repeating its last point.

    Examples
    --------
    >>> hold(np.array([[0.0, 0], [1, 0]]), 3).tolist()
    [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]]
    """
    if len(xy) >= steps:
        return xy[:steps]
    return np.concatenate([xy, np.repeat(xy[-1:], steps - len(xy), axis=0)])


def wobble(rng: np.random.Generator, xy: np.ndarray, amplitude: float = 0.15) -> np.ndarray:
    """Add a smooth sideways offset (about ``amplitude`` m) perpendicular to the motion.

    Examples
    --------
    >>> line = np.stack([np.linspace(0, 5, 30), np.zeros(30)], 1)
    >>> out = wobble(np.random.default_rng(1), line, 0.1)
    >>> bool(np.abs(out[:, 1]).max() < 0.5), bool(np.allclose(out[:, 0], line[:, 0]))
    (True, True)
    """
    n = len(xy)
    if n < 3 or amplitude <= 0:
        return xy.copy()
    knots = max(2, n // 20)
    offsets = np.interp(np.arange(n), np.linspace(0, n - 1, knots), rng.normal(0, amplitude, knots))
    tangent = np.gradient(xy, axis=0)
    norm = np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.where(
        norm > 1e-9, np.stack([-tangent[:, 1], tangent[:, 0]], 1) / np.maximum(norm, 1e-9), 0.0
    )
    return xy + offsets[:, None] * normal


@dataclass(eq=False)
class Router:
    """Shortest routes between roadmap nodes, as polylines built from the pathlets.

    Faster than ``Roadmap.route`` for node-to-node queries (one Dijkstra per source node,
    cached), which the corpus generator makes thousands of.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> router = Router(load_world("willow").roadmap)
    >>> a, b = router.nodes[0], router.nodes[5]
    >>> line = router.route(a, b)
    >>> bool(np.allclose(line[0], router.xy(a)) and np.allclose(line[-1], router.xy(b)))
    True
    """

    roadmap: object

    def __post_init__(self) -> None:
        graph = self.roadmap.graph
        self._graph = nx.Graph()
        for u, v, data in graph.edges(data=True):
            pathlet = data["pathlet"]
            if u == v:
                continue
            old = self._graph.get_edge_data(u, v)
            if old is None or old["weight"] > pathlet.length:
                self._graph.add_edge(u, v, weight=pathlet.length, pathlet=pathlet)
        self.nodes = sorted(self._graph.nodes)
        self._cache: dict[int, dict[int, list[int]]] = {}
        self._lengths: dict[int, dict[int, float]] = {}

    def xy(self, node: int) -> np.ndarray:
        """The position of a node.

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world
        >>> router = Router(corridor_world().roadmap)  # node 0: the junction at x = 10 m
        >>> router.xy(1).round(2).tolist(), router.xy(2).round(2).tolist()  # the two ends
        ([1.15, 1.15], [19.15, 1.15])
        """
        return np.asarray(self.roadmap.node_xy(node), dtype=float)

    def distance(self, a: int, b: int) -> float:
        """Route length (m) from ``a`` to ``b`` (inf when unreachable).

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world
        >>> router = Router(corridor_world().roadmap)  # node 0: the junction at x = 10 m
        >>> round(router.distance(1, 2), 3)  # west end to east end, through the junction
        18.001
        """
        self._paths_from(a)
        return self._lengths[a].get(b, np.inf)

    def _paths_from(self, a: int) -> dict[int, list[int]]:
        if a not in self._cache:
            lengths, paths = nx.single_source_dijkstra(self._graph, a)
            self._cache[a], self._lengths[a] = paths, lengths
        return self._cache[a]

    def reachable(self, a: int) -> list[int]:
        """Nodes reachable from ``a``, sorted.

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world
        >>> router = Router(corridor_world().roadmap)  # node 0: the junction at x = 10 m
        >>> router.reachable(3)  # the corridor is connected
        [0, 1, 2, 3]
        """
        return sorted(self._paths_from(a))

    def route(self, a: int, b: int) -> np.ndarray:
        """The polyline (K, 2) of the shortest route from node ``a`` to node ``b``.

        Examples
        --------
        >>> from factorgraph_nl.testing import corridor_world
        >>> router = Router(corridor_world().roadmap)  # node 0: the junction at x = 10 m
        >>> router.route(1, 2).round(2).tolist()  # via the junction
        [[1.15, 1.15], [10.05, 1.05], [19.15, 1.15]]
        >>> router.route(1, 1).shape  # a route to itself: the one node
        (1, 2)
        """
        nodes = self._paths_from(a)[b]
        if len(nodes) == 1:
            return self.xy(a)[None].copy()
        parts = []
        for u, v in pairwise(nodes):
            pathlet = self._graph[u][v]["pathlet"]
            line = pathlet.polyline if pathlet.u == u else pathlet.polyline[::-1]
            parts.append(line if not parts else line[1:])
        return np.concatenate(parts)
