"""Free space for a disc robot, its skeleton, and the skeleton traced into a pixel graph.

This is the grid half of the roadmap (paper Fig. 4); :mod:`factorgraph_nl.world.roadmap` turns
the traced graph into metres and answers queries. Pixel coordinates are (row, col) of the
occupancy grid (row 0 at the bottom).

The pitfalls of skeleton graphs handled here: diagonal adjacency double counting (a diagonal
neighbour that is also reachable through a common 4-neighbour is not an edge, so staircases
and 2x2 blobs do not look like junctions), junction pixel clusters (merged into one node),
loops without any junction (anchored at one pixel), and tiny free islands (isolated pixels).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage
from skimage.morphology import disk, skeletonize

from factorgraph_nl.world.maps import FREE, UNKNOWN, OccupancyMap

__all__ = [
    "FreeSpace",
    "PixelGraph",
    "four_connect",
    "free_space",
    "skeleton_graph",
    "trace_skeleton",
]

_EIGHT = np.ones((3, 3), dtype=bool)
_OFFSETS = ((-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1))


@dataclass(frozen=True, eq=False)
class FreeSpace:
    """Where the robot's disc fits.

    Attributes
    ----------
    clearance : float array (rows, cols)
        Distance in metres from each cell centre to the nearest obstacle cell centre
        (UNKNOWN and anything not FREE count as obstacle; so does the area outside the map).
    inflated : bool array
        ``clearance >= robot_radius``: the robot's centre may be here.
    smoothed : bool array
        ``inflated`` after a small binary opening, which removes slivers (laser-ray streaks,
        jagged wall ends) that would otherwise grow skeleton spurs. The skeleton uses it.

    Examples
    --------
    >>> grid = np.full((9, 12), 100, dtype=np.int8)
    >>> grid[1:8, 1:11] = 0
    >>> space = free_space(OccupancyMap.from_array(grid, resolution=0.1), robot_radius=0.3)
    >>> space.inflated[4].astype(int).tolist()
    [0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 0]
    """

    clearance: np.ndarray
    inflated: np.ndarray
    smoothed: np.ndarray


def _fill_unknown_specks(grid: np.ndarray, max_cells: int) -> np.ndarray:
    """FREE where small UNKNOWN specks sit inside free space (unscanned dots, not walls)."""
    unknown = grid == UNKNOWN
    labels, count = ndimage.label(unknown, structure=_EIGHT)
    if count == 0:
        return grid == FREE
    sizes = np.bincount(labels.ravel())
    small = sizes <= max_cells
    small[0] = False
    return (grid == FREE) | small[labels]


def _bridges(inflated: np.ndarray, opened: np.ndarray) -> np.ndarray:
    """Pieces of ``inflated`` that the opening removed but that join two of its parts.

    An opening also cuts necks narrower than its disc (a door only just wide enough); adding
    such pieces back keeps the rooms connected, while pieces touching only one part (the
    slivers and jagged edges the opening is meant to remove) stay out.
    """
    removed = inflated & ~opened
    if not removed.any():
        return removed
    piece_labels, _ = ndimage.label(removed, structure=_EIGHT)
    part_labels, _ = ndimage.label(opened, structure=_EIGHT)
    rows, cols = removed.shape
    part_pad = np.pad(part_labels, 1)
    pairs = []
    for dr, dc in _OFFSETS:
        neighbour = part_pad[1 + dr : 1 + dr + rows, 1 + dc : 1 + dc + cols]
        touching = (piece_labels > 0) & (neighbour > 0)
        pairs.append(np.stack([piece_labels[touching], neighbour[touching]], axis=1))
    pairs = np.unique(np.vstack(pairs), axis=0)
    piece_ids, touches = np.unique(pairs[:, 0], return_counts=True)
    return np.isin(piece_labels, piece_ids[touches >= 2])


def _close_diagonal_pinches(mask: np.ndarray, clearance: np.ndarray) -> np.ndarray:
    """Add a corner cell wherever two cells touch only diagonally, so 8- and 4-connectivity agree.

    The added cell (the corner with more clearance) misses the robot radius by at most a
    fraction of a cell; without it, a path through the pinch would cross a blocked corner.
    """
    mask = mask.copy()
    rows, cols = mask.shape
    cpad = np.pad(clearance, 1)
    for _ in range(4):
        padded = np.pad(mask, 1)
        added = False
        for dc in (1, -1):
            diagonal = padded[2 : 2 + rows, 1 + dc : 1 + dc + cols]
            above = padded[2 : 2 + rows, 1 : 1 + cols]
            beside = padded[1 : 1 + rows, 1 + dc : 1 + dc + cols]
            r, c = np.nonzero(mask & diagonal & ~above & ~beside)
            if len(r):
                # corners of the pinch: (r + 1, c) above, (r, c + dc) beside
                up_better = cpad[r + 2, c + 1] >= cpad[r + 1, c + 1 + dc]
                mask[np.where(up_better, r + 1, r), np.where(up_better, c, c + dc)] = True
                added = True
        if not added:
            break
    return mask


def four_connect(rc: np.ndarray, mask: np.ndarray, clearance: np.ndarray) -> np.ndarray:
    """Insert a corner cell into every diagonal step of a pixel chain (prefer a free one).

    Examples
    --------
    >>> chain = np.array([[0, 0], [1, 1], [1, 2]])
    >>> mask = np.array([[True, True, False], [False, True, True]])
    >>> four_connect(chain, mask, mask.astype(float)).tolist()
    [[0, 0], [0, 1], [1, 1], [1, 2]]
    """
    if len(rc) < 2:
        return rc
    step = np.diff(rc, axis=0)
    diagonal = np.flatnonzero((step[:, 0] != 0) & (step[:, 1] != 0))
    if not len(diagonal):
        return rc
    first = rc[diagonal]
    option_a = np.stack([first[:, 0] + step[diagonal, 0], first[:, 1]], axis=1)  # row step
    option_b = np.stack([first[:, 0], first[:, 1] + step[diagonal, 1]], axis=1)  # col step

    def score(cells: np.ndarray) -> np.ndarray:
        return mask[cells[:, 0], cells[:, 1]] * 1e6 + clearance[cells[:, 0], cells[:, 1]]

    corner = np.where((score(option_a) >= score(option_b))[:, None], option_a, option_b)
    return np.insert(rc, diagonal + 1, corner, axis=0)


def free_space(
    occupancy_map: OccupancyMap, *, robot_radius: float, smoothing: float = 0.1
) -> FreeSpace:
    """Inflate obstacles by the robot radius with a Euclidean distance transform.

    A cell is free for the robot when the distance between its centre and the nearest
    obstacle cell centre is at least ``robot_radius``; a 0.8 m door at 0.1 m/px then keeps
    4 px (0.05 m/px: 6 px) of passable width for a 0.3 m robot.

    Examples
    --------
    >>> grid = np.zeros((5, 5), dtype=np.int8)
    >>> grid[2, 2] = 100
    >>> space = free_space(OccupancyMap.from_array(grid, resolution=1.0), robot_radius=1.0)
    >>> space.inflated.astype(int).tolist()[2]  # the map's border is an obstacle too
    [1, 1, 0, 1, 1]
    >>> round(float(space.clearance[0, 2]), 3)
    1.0
    """
    resolution = occupancy_map.resolution
    speck_cells = max(1, round(0.1 / resolution**2))  # specks up to 0.1 m^2
    free = _fill_unknown_specks(occupancy_map.grid, speck_cells)
    padded = np.pad(free, 1, constant_values=False)  # outside the map is an obstacle
    clearance = ndimage.distance_transform_edt(padded)[1:-1, 1:-1] * resolution
    inflated = _close_diagonal_pinches(clearance >= robot_radius - 1e-9, clearance)
    # (No wider than the grid: at a nonsensical resolution the disc would take gigabytes;
    # with no free cell left there is nothing to smooth, and the caller reports that.)
    radius_px = min(round(smoothing / resolution), max(inflated.shape))
    if radius_px >= 1 and inflated.any():
        opened = ndimage.binary_opening(inflated, structure=disk(radius_px).astype(bool))
        smoothed = opened | _bridges(inflated, opened)
    else:
        smoothed = inflated.copy()
    for array in (clearance, inflated, smoothed):
        array.setflags(write=False)
    return FreeSpace(clearance=clearance, inflated=inflated, smoothed=smoothed)


@dataclass(frozen=True, eq=False)
class PixelGraph:
    """The skeleton traced into nodes and chains, in pixel coordinates.

    Attributes
    ----------
    node_rc : int array (N, 2)
        (row, col) of each node: the best-clearance pixel of a junction cluster, an end
        pixel, or the anchor of a loop without junctions.
    edges : list of (u, v, rc)
        ``rc`` is the (K, 2) int array of pixels from node u to node v, both included.

    Examples
    --------
    >>> skeleton = np.zeros((5, 7), dtype=bool)
    >>> skeleton[2, 1:6] = True
    >>> skeleton[0:2, 3] = True
    >>> graph = trace_skeleton(skeleton, np.ones((5, 7)))
    >>> len(graph.node_rc), sorted(len(rc) for _, _, rc in graph.edges)
    (4, [3, 3, 3])
    """

    node_rc: np.ndarray
    edges: list[tuple[int, int, np.ndarray]]


def _neighbour_lists(skeleton: np.ndarray) -> tuple[np.ndarray, list[list[int]]]:
    """Pixel coordinates and adjacency without diagonal double counting (vectorised)."""
    rows, cols = skeleton.shape
    padded = np.pad(skeleton, 1)

    def shifted(dr: int, dc: int) -> np.ndarray:
        return padded[1 + dr : 1 + dr + rows, 1 + dc : 1 + dc + cols]

    coords = np.argwhere(skeleton)
    index = np.full(skeleton.shape, -1, dtype=np.int64)
    index[coords[:, 0], coords[:, 1]] = np.arange(len(coords))
    sources, targets = [], []
    for dr, dc in _OFFSETS:
        linked = skeleton & shifted(dr, dc)
        if dr and dc:  # a diagonal step that a 4-neighbour already bridges is not an edge
            linked &= ~shifted(dr, 0) & ~shifted(0, dc)
        r, c = np.nonzero(linked)
        sources.append(index[r, c])
        targets.append(index[r + dr, c + dc])
    source = np.concatenate(sources)
    target = np.concatenate(targets)
    order = np.argsort(source, kind="stable")
    source, target = source[order], target[order]
    bounds = np.searchsorted(source, np.arange(len(coords) + 1))
    target_list = target.tolist()
    neighbours = [target_list[bounds[i] : bounds[i + 1]] for i in range(len(coords))]
    return coords, neighbours


def _cluster_paths(members: list[int], root: int, coords: np.ndarray) -> dict[int, list]:
    """Breadth-first paths inside one junction cluster (8-connected), from its root."""
    paths = {root: [root]}
    frontier = [root]
    while frontier:
        nxt = []
        for pixel in frontier:
            for other in members:
                if other not in paths and np.abs(coords[other] - coords[pixel]).max() <= 1:
                    paths[other] = [*paths[pixel], other]
                    nxt.append(other)
        frontier = nxt
    return paths


def trace_skeleton(skeleton: np.ndarray, clearance: np.ndarray) -> PixelGraph:
    """Trace a one-pixel skeleton into nodes (junction clusters, ends) and pixel chains.

    Examples
    --------
    >>> ring = np.zeros((6, 6), dtype=bool)
    >>> ring[1, 1:5] = ring[4, 1:5] = ring[1:5, 1] = ring[1:5, 4] = True
    >>> graph = trace_skeleton(ring, np.ones((6, 6)))
    >>> len(graph.node_rc), [(u, v, len(rc)) for u, v, rc in graph.edges]
    (1, [(0, 0, 13)])
    """
    coords, neighbours = _neighbour_lists(skeleton)
    degree = np.array([len(n) for n in neighbours], dtype=np.int64)
    node_of = np.full(len(coords), -1, dtype=np.int64)
    node_pixels: list[int] = []
    paths_to_root: list[dict[int, list]] = []

    junction = np.zeros(skeleton.shape, dtype=bool)
    junction[coords[degree >= 3, 0], coords[degree >= 3, 1]] = True
    labels, count = ndimage.label(junction, structure=_EIGHT)
    pixel_label = labels[coords[:, 0], coords[:, 1]]
    pixel_clearance = clearance[coords[:, 0], coords[:, 1]]
    order = np.argsort(pixel_label, kind="stable")
    bounds = np.searchsorted(pixel_label[order], np.arange(1, count + 2))
    for cluster in range(count):
        members = order[bounds[cluster] : bounds[cluster + 1]].tolist()
        root = max(members, key=lambda p: (pixel_clearance[p], -p))
        node_of[members] = len(node_pixels)
        node_pixels.append(root)
        paths_to_root.append(_cluster_paths(members, root, coords))
    for pixel in np.flatnonzero(degree <= 1).tolist():
        node_of[pixel] = len(node_pixels)
        node_pixels.append(pixel)
        paths_to_root.append({pixel: [pixel]})

    edges: list[tuple[int, int, np.ndarray]] = []
    visited_steps: set[tuple[int, int]] = set()
    on_chain = np.zeros(len(coords), dtype=bool)

    def walk(start: int, first: int) -> tuple[int, list[int]]:
        chain = [start, first]
        previous, current = start, first
        while node_of[current] < 0 and current != start:
            on_chain[current] = True
            step = [n for n in neighbours[current] if n != previous]
            if not step:
                break
            previous, current = current, step[0]
            chain.append(current)
        return current, chain

    for pixel in range(len(coords)):
        node = node_of[pixel]
        if node < 0:
            continue
        for first in neighbours[pixel]:
            if node_of[first] == node or (pixel, first) in visited_steps:
                continue
            end, chain = walk(pixel, first)
            visited_steps.add((pixel, first))
            visited_steps.add((chain[-1], chain[-2]))
            other = int(node_of[end])
            head = paths_to_root[node][pixel][::-1]
            tail = paths_to_root[other][end] if other >= 0 else [end]
            full = head[:-1] + chain + tail[::-1][1:]
            edges.append((int(node), other, coords[full]))

    # loops with no junction: every pixel has degree 2 and no node was on them
    for pixel in np.flatnonzero((degree == 2) & (node_of < 0) & ~on_chain).tolist():
        if on_chain[pixel]:
            continue
        node = len(node_pixels)
        node_of[pixel] = node
        node_pixels.append(pixel)
        paths_to_root.append({pixel: [pixel]})
        _, chain = walk(pixel, neighbours[pixel][0])
        edges.append((node, node, coords[chain]))
    node_rc = coords[node_pixels] if node_pixels else np.zeros((0, 2), dtype=np.int64)
    return PixelGraph(node_rc=node_rc, edges=edges)


def skeleton_graph(space: FreeSpace) -> PixelGraph:
    """Skeletonise the smoothed free space and trace it.

    Examples
    --------
    >>> grid = np.full((12, 40), 100, dtype=np.int8)
    >>> grid[1:11, 1:39] = 0
    >>> space = free_space(OccupancyMap.from_array(grid, resolution=0.1), robot_radius=0.3)
    >>> len(skeleton_graph(space).edges) >= 1
    True
    """
    skeleton = skeletonize(space.smoothed.copy())  # the Cython kernel wants a writable array
    return trace_skeleton(skeleton, space.clearance)
