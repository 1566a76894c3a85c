"""The topological roadmap of a map (the paper's Fig. 4): junctions, ends, and pathlets.

How it is built (:mod:`factorgraph_nl.world.skeleton`, :mod:`factorgraph_nl.world._topology`):

1. Everything not FREE is an obstacle (UNKNOWN too), except UNKNOWN specks of at most
   0.1 m^2 inside free space (unscanned dots in laser maps). A cell is free for the robot when
   its centre is at least ``robot_radius`` from every obstacle cell centre (Euclidean distance
   transform), so a 0.8 m door stays open for a 0.3 m robot at 0.1 and 0.05 m/px.
2. A binary opening (radius 0.1 m) removes slivers that would grow spurs; pieces it cut that
   joined two parts (necks such as narrow doors) are put back.
3. The result is skeletonised (scikit-image), traced into junction clusters, ends and pixel
   chains, spurs shorter than ``min_spur_length`` are pruned, junctions closer than 0.4 m are
   merged, and chain nodes are joined.
4. Each chain becomes a :class:`Pathlet`: a polyline in metres simplified to about 0.1 m
   (Douglas-Peucker) whose every segment is checked cell by cell to stay in free space.
5. The largest connected component (by length) is kept; the others are listed in
   :attr:`Roadmap.dropped` and summed up in :attr:`Roadmap.warnings` / :meth:`Roadmap.summary`.

Queries (nearest node / pathlet, routes, free points in places) live in
:mod:`factorgraph_nl.world._queries` and :mod:`factorgraph_nl.world._routes`.
"""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass, field

import networkx as nx
import numpy as np
from scipy import ndimage

from factorgraph_nl.errors import MapError
from factorgraph_nl.world._dropped import dropped_reasons, reasons_text, unreached_fraction
from factorgraph_nl.world._polyline import arc_lengths, densify, simplify_in_free_space
from factorgraph_nl.world._queries import RoadmapQueries, segment_in_mask
from factorgraph_nl.world._routes import RouteQueries
from factorgraph_nl.world._topology import clean_topology
from factorgraph_nl.world.maps import OccupancyMap
from factorgraph_nl.world.skeleton import four_connect, free_space, skeleton_graph

__all__ = ["DroppedComponent", "Pathlet", "Roadmap", "build_roadmap"]

SIMPLIFY_TOLERANCE = 0.1  # metres: how far a simplified polyline may stray from the skeleton
SMOOTHING = 0.1  # metres: radius of the binary opening applied before skeletonising
#: Above this share of unreached free space (where the robot fits) the roadmap warns.
UNREACHED_WARNING = 0.2


@dataclass(frozen=True, eq=False)
class Pathlet:
    """An edge of the roadmap: a collision-free polyline from node ``u`` to node ``v``.

    Examples
    --------
    >>> p = Pathlet(id=0, u=0, v=1, polyline=np.array([[0.0, 0.0], [3.0, 4.0]]),
    ...             length=5.0, clearance=0.4)
    >>> p.polyline.shape, p.length
    ((2, 2), 5.0)
    """

    id: int
    u: int
    v: int
    polyline: np.ndarray
    length: float
    clearance: float

    def __post_init__(self) -> None:
        polyline = np.array(self.polyline, dtype=np.float64, copy=True)
        polyline.setflags(write=False)
        object.__setattr__(self, "polyline", polyline)


@dataclass(frozen=True)
class DroppedComponent:
    """A roadmap component that was not kept (it is not connected to the largest one).

    ``reason`` says why it is cut off (a key of :data:`~factorgraph_nl.world._dropped.REASONS`:
    ``narrow``, ``unknown``, ``island`` or ``smoothing``); for ``narrow``, ``opening`` is the
    width (m) of the widest opening that joins it to the main part.

    Examples
    --------
    >>> DroppedComponent(nodes=2, pathlets=1, length=3.5, xy=(1.0, 2.0)).length
    3.5
    >>> DroppedComponent(2, 1, 3.5, (1.0, 2.0), "narrow", 0.5).explanation()
    'behind an opening 0.50 m wide (narrower than the robot)'
    """

    nodes: int
    pathlets: int
    length: float
    xy: tuple[float, float]
    reason: str = ""
    opening: float | None = None

    def explanation(self) -> str:
        """Why this component is cut off, in words.

        Examples
        --------
        >>> DroppedComponent(2, 1, 3.5, (1.0, 2.0), "island").explanation()
        'an island: walls all round'
        """
        if self.reason == "narrow" and self.opening is not None:
            return f"behind an opening {self.opening:.2f} m wide (narrower than the robot)"
        return {
            "unknown": "behind unknown (unscanned) space",
            "island": "an island: walls all round",
            "smoothing": "cut off by the roadmap's smoothing (the robot would fit)",
        }.get(self.reason, "not connected to the main roadmap")


@dataclass(eq=False)
class Roadmap(RoadmapQueries, RouteQueries):
    """The topological roadmap and the inflated free space it was built from.

    Examples
    --------
    >>> grid = np.full((50, 50), 100, dtype=np.int8)
    >>> grid[20:30, 2:48] = 0
    >>> grid[2:48, 20:30] = 0  # a plus-shaped corridor, 1 m wide
    >>> roadmap = build_roadmap(OccupancyMap.from_array(grid, resolution=0.1))
    >>> sorted(d for _, d in roadmap.graph.degree()), len(roadmap.pathlets)
    ([1, 1, 1, 1, 4], 4)
    """

    graph: nx.MultiGraph
    pathlets: tuple[Pathlet, ...]
    robot_radius: float
    map: OccupancyMap
    free_mask: np.ndarray  # (rows, cols) bool: the robot's disc fits here
    clearance_map: np.ndarray  # (rows, cols) metres from each cell centre to an obstacle
    reachable: np.ndarray  # free_mask cells connected to the kept roadmap
    dropped: tuple[DroppedComponent, ...] = ()
    warnings: tuple[str, ...] = ()
    build_seconds: float = 0.0
    _cache: dict = field(default_factory=dict, repr=False)

    def summary(self) -> str:
        """One line: counts, and what was dropped.

        Examples
        --------
        >>> grid = np.full((12, 40), 100, dtype=np.int8)
        >>> grid[1:11, 1:39] = 0
        >>> build_roadmap(OccupancyMap.from_array(grid, resolution=0.1, name="box")).summary()
        'box roadmap: 2 nodes (0 junctions, 2 ends), 1 pathlets, 2.8 m'
        """
        kinds = nx.get_node_attributes(self.graph, "kind")
        junctions = sum(1 for k in kinds.values() if k == "junction")
        total = sum(p.length for p in self.pathlets)
        text = (
            f"{self.map.name} roadmap: {self.graph.number_of_nodes()} nodes ({junctions} "
            f"junctions, {len(kinds) - junctions} ends), {len(self.pathlets)} pathlets, "
            f"{total:.1f} m"
        )
        return "; ".join([text, *self.warnings])


def _largest_component(topo) -> tuple[set[int], list[set[int]]]:
    graph = nx.MultiGraph()
    graph.add_nodes_from(topo.nodes)
    graph.add_edges_from((u, v) for u, v, _ in topo.edges.values())
    components = sorted(
        nx.connected_components(graph),
        key=lambda nodes: (
            sum(topo.length(k) for n in nodes for k in topo.incident[n]),
            len(nodes),
        ),
        reverse=True,
    )
    return components[0], components[1:]


def build_roadmap(
    occupancy_map: OccupancyMap,
    *,
    robot_radius: float = 0.3,
    min_spur_length: float = 1.0,
) -> Roadmap:
    """Build the roadmap of a map for a disc robot.

    Examples
    --------
    >>> grid = np.full((12, 40), 100, dtype=np.int8)
    >>> grid[1:11, 1:39] = 0  # a 3.8 m x 1.0 m corridor
    >>> roadmap = build_roadmap(OccupancyMap.from_array(grid, resolution=0.1))
    >>> round(roadmap.pathlets[0].length, 2), roadmap.graph.number_of_nodes()
    (2.8, 2)
    """
    started = time.perf_counter()
    resolution = occupancy_map.resolution
    if not robot_radius >= 0:
        raise MapError("robot radius must be >= 0", value=robot_radius, fix="pass e.g. 0.3")
    space = free_space(occupancy_map, robot_radius=robot_radius, smoothing=SMOOTHING)
    if not space.smoothed.any():
        raise MapError(
            "no free space is left after inflating obstacles by the robot radius",
            value=f"{robot_radius} m",
            source=occupancy_map.source or occupancy_map.name,
            fix="use a smaller robot radius, or check resolution and free_thresh in the map YAML",
        )
    topo = clean_topology(
        skeleton_graph(space),
        min_spur_px=min_spur_length / resolution,
        min_cycle_px=max(min_spur_length, 2.0 * robot_radius) / resolution,
        max_link_px=max(2.5, 0.4 / resolution),  # junctions this close are one crossing
    )
    if not topo.edges:
        raise MapError(
            "free space is too small for a roadmap (no pathlet is left)",
            value=f"robot radius {robot_radius} m",
            source=occupancy_map.source or occupancy_map.name,
            fix="use a smaller robot radius or min_spur_length, or a map with corridors",
        )
    kept, others = _largest_component(topo)
    reasons = dropped_reasons(
        occupancy_map.grid,
        space.clearance,
        space.inflated,
        tuple(topo.nodes[min(kept)]),
        [tuple(topo.nodes[min(nodes)]) for nodes in others],
        robot_radius=robot_radius,
        resolution=resolution,
    )
    dropped = []
    for nodes, (reason, opening) in zip(others, reasons, strict=True):
        keys = {k for n in nodes for k in topo.incident[n]}
        rc = np.array([topo.nodes[n] for n in nodes])
        xy = occupancy_map.cell_to_world(rc.mean(axis=0))
        length = sum(topo.length(k) for k in keys) * resolution
        dropped.append(
            DroppedComponent(
                len(nodes),
                len(keys),
                float(length),
                (float(xy[0]), float(xy[1])),
                reason,
                opening,
            )
        )
    dropped.sort(key=lambda d: -d.length)

    node_ids = {old: new for new, old in enumerate(sorted(kept))}
    graph = nx.MultiGraph()
    for old, new in node_ids.items():
        xy = occupancy_map.cell_to_world(np.array(topo.nodes[old]))
        graph.add_node(new, xy=(float(xy[0]), float(xy[1])), kind="junction")

    reach_labels, _ = ndimage.label(space.inflated, structure=np.ones((3, 3), dtype=bool))
    node_rc = np.array([topo.nodes[n] for n in sorted(kept)])
    main_label = np.bincount(reach_labels[node_rc[:, 0], node_rc[:, 1]]).argmax()
    reachable = reach_labels == main_label
    reachable.setflags(write=False)

    def segment_is_free(a: np.ndarray, b: np.ndarray) -> bool:
        return segment_in_mask(occupancy_map, space.inflated, a, b)

    pathlets = []
    kept_keys = sorted(k for k, (u, _, _) in topo.edges.items() if u in kept)
    for key in kept_keys:
        u, v, rc = topo.edges[key]
        points = occupancy_map.cell_to_world(four_connect(rc, space.inflated, space.clearance))
        polyline = simplify_in_free_space(points, SIMPLIFY_TOLERANCE, segment_is_free)
        samples, _ = densify(polyline, resolution / 2.0)
        cells = occupancy_map.world_to_cell(samples)
        clearance = float(space.clearance[cells[:, 0], cells[:, 1]].min())
        pathlet = Pathlet(
            id=len(pathlets),
            u=node_ids[u],
            v=node_ids[v],
            polyline=polyline,
            length=float(arc_lengths(polyline)[-1]),
            clearance=clearance,
        )
        pathlets.append(pathlet)
        graph.add_edge(pathlet.u, pathlet.v, key=pathlet.id, pathlet=pathlet)
    for node in graph.nodes:
        graph.nodes[node]["kind"] = "end" if graph.degree(node) == 1 else "junction"

    warnings = []
    if dropped:
        lost = sum(d.length for d in dropped)
        why = reasons_text([(d.reason, d.opening) for d in dropped], [d.length for d in dropped])
        warnings.append(
            f"dropped {len(dropped)} roadmap component(s) not connected to the main one "
            f"({lost:.1f} m of pathlets; largest at x={dropped[0].xy[0]:.1f}, "
            f"y={dropped[0].xy[1]:.1f}): {why}"
        )
    unreached = unreached_fraction(space.inflated, reachable)
    if unreached > UNREACHED_WARNING:
        warnings.append(
            f"the roadmap does not reach {100 * unreached:.0f}% of the free space where the "
            "robot fits (see the dropped components: fgnl map)"
        )
    return Roadmap(
        graph=graph,
        pathlets=tuple(pathlets),
        robot_radius=float(robot_radius),
        map=occupancy_map,
        free_mask=space.inflated,
        clearance_map=space.clearance,
        reachable=reachable,
        dropped=tuple(dropped),
        warnings=tuple(warnings),
        build_seconds=time.perf_counter() - started,
    )


@functools.lru_cache(maxsize=1)
def _example_roadmap() -> Roadmap:
    """A plus-shaped 1 m wide corridor, 5 m x 5 m, centre (2.5, 2.5): for examples."""
    grid = np.full((50, 50), 100, dtype=np.int8)
    grid[20:30, 2:48] = 0
    grid[2:48, 20:30] = 0
    return build_roadmap(OccupancyMap.from_array(grid, resolution=0.1, name="plus"))
