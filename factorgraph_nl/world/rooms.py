"""Suggest the rooms and corridors of a map, for a places file the user then renames.

:func:`suggest_rooms` splits the free space where doors narrow it (``fgnl places suggest``):

1. The free cells (unknown specks inside free space count as free) get their distance to
   the nearest obstacle (Euclidean distance transform).
2. Seeds are the connected parts of the free space that are wider than a door: cells more
   than half of ``door_width`` from every obstacle. A door, narrower, separates two seeds.
3. A watershed on the negated distance grows every seed over the whole free space; the
   borders between regions fall where the free space is narrowest between two seeds: at the
   doors.
4. Regions smaller than ``min_area`` join the neighbour they share the longest border with
   (a wide spot in a corridor, a bay between shelves); what is still smaller is left out.
5. A region is a *corridor* when it is long for its width (its area is more than
   ``corridor_ratio`` squares of its widest width), else a *room*. Each becomes a polygon
   (its outline, simplified to about two cells) named ``room_1``, ``room_2``, ... and
   ``corridor_1``, ... in order of area.

Examples
--------
>>> import numpy as np
>>> from factorgraph_nl.world.maps import OccupancyMap
>>> grid = np.full((40, 81), 100, dtype=np.int8)
>>> grid[1:39, 1:40] = 0  # two 3.9 m square rooms ...
>>> grid[1:39, 41:80] = 0
>>> grid[18:26, 40] = 0  # ... joined by a 0.8 m door
>>> found = suggest_rooms(OccupancyMap.from_array(grid, resolution=0.1))
>>> [(r.name, round(r.area)) for r in found.rooms]
[('room_1', 15), ('room_2', 15)]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from factorgraph_nl.errors import MapError
from factorgraph_nl.world.maps import FREE, OccupancyMap

__all__ = ["RoomSuggestion", "SuggestedRoom", "places_yaml", "suggest_rooms"]

#: The range of door widths (m) tried when none is given: the one that separates the most
#: seeds wins (free space narrower than the door width separates rooms).
DOOR_WIDTHS = (0.8, 3.0)
#: The smallest seed (m^2) that counts when choosing the door width.
SEED_AREA = 0.5
#: The smallest room kept (m^2).
MIN_AREA = 2.0
#: Area over the square of the widest width above which a region is a corridor.
CORRIDOR_RATIO = 4.0


@dataclass(frozen=True, eq=False)
class SuggestedRoom:
    """One suggested place: its name, kind, polygon (metres) and floor area (m^2).

    Examples
    --------
    >>> room = SuggestedRoom("room_1", "room", np.array([[0, 0], [2, 0], [2, 2.0]]), 2.0, 1.0)
    >>> room.kind, room.area
    ('room', 2.0)
    """

    name: str
    kind: str
    polygon: np.ndarray
    area: float
    width: float


@dataclass(frozen=True)
class RoomSuggestion:
    """What :func:`suggest_rooms` found: the rooms, the door width it split at, and how many
    regions it left out because the robot cannot reach them.

    Examples
    --------
    >>> RoomSuggestion((), 1.0, 2).left_out
    2
    """

    rooms: tuple[SuggestedRoom, ...]
    door_width: float
    left_out: int = 0


def _free_cells(occupancy_map: OccupancyMap) -> np.ndarray:
    free = occupancy_map.grid == FREE
    # Unknown specks of at most 0.1 m^2 inside free space are unscanned dots, not walls.
    holes = ~free & (occupancy_map.grid < 0)
    labels, count = ndimage.label(holes)
    if count:
        sizes = np.bincount(labels.ravel())
        small = sizes <= max(1, round(0.1 / occupancy_map.resolution**2))
        small[0] = False
        free = free | small[labels]
    return free


def _merge_small(labels: np.ndarray, min_cells: int) -> np.ndarray:
    """Join each region under ``min_cells`` to the neighbour with the longest shared border."""
    structure = np.ones((3, 3), dtype=bool)
    while True:
        sizes = np.bincount(labels.ravel())
        small = [k for k in np.argsort(sizes) if k > 0 and 0 < sizes[k] < min_cells]
        merged = False
        for k in small:
            ring = ndimage.binary_dilation(labels == k, structure) & (labels != k) & (labels > 0)
            if not ring.any():
                continue
            neighbours = np.bincount(labels[ring])
            labels[labels == k] = int(np.argmax(neighbours))
            merged = True
            break  # sizes changed: look again from the smallest
        if not merged:
            return labels


def _outline(mask: np.ndarray, occupancy_map: OccupancyMap) -> np.ndarray | None:
    """The region's outline in metres, simplified as much as keeps it a simple polygon."""
    from skimage.measure import approximate_polygon, find_contours

    from factorgraph_nl.world.places_file import _self_intersection

    # One-cell necks make an outline touch itself: open them, keep the largest piece.
    opened = ndimage.binary_opening(mask, np.ones((3, 3), dtype=bool))
    pieces, count = ndimage.label(opened)
    if count == 0:
        return None
    opened = pieces == np.argmax(np.bincount(pieces.ravel())[1:]) + 1
    contours = find_contours(np.pad(opened, 1).astype(float), 0.5)
    ring = max(contours, key=len) - 1.0  # back to unpadded (row, col)
    for tolerance in (2.0, 1.5, 1.0, 0.75):
        simple = approximate_polygon(ring, tolerance=tolerance)[:-1]  # (closed: drop the end)
        # Cell (r, c)'s centre is cell_to_world((r, c)): contour points are in that frame.
        xy = np.round(occupancy_map.cell_to_world(simple), 2)
        xy = xy[np.any(xy != np.roll(xy, 1, axis=0), axis=1)]
        if len(xy) >= 3 and _self_intersection(xy) is None:
            return xy
    return None


def _best_door_width(distance: np.ndarray, resolution: float) -> float:
    """The door width that splits the free space into the most seeds of at least a
    ``SEED_AREA``, between ``DOOR_WIDTHS`` (the narrowest on a tie)."""
    structure = np.ones((3, 3), dtype=bool)
    min_cells = max(1, round(SEED_AREA / resolution**2))
    best, best_count = DOOR_WIDTHS[0], -1
    for width in np.arange(DOOR_WIDTHS[0], DOOR_WIDTHS[1] + 1e-9, 0.1):
        labels, count = ndimage.label(distance > width / 2.0, structure=structure)
        if count == 0:
            break
        sizes = np.bincount(labels.ravel())[1:]
        seeds = int((sizes >= min_cells).sum())
        if seeds > best_count:
            best, best_count = float(width), seeds
    return round(best, 2)


def suggest_rooms(
    occupancy_map: OccupancyMap,
    *,
    door_width: float | None = None,
    min_area: float = MIN_AREA,
    corridor_ratio: float = CORRIDOR_RATIO,
    reachable: np.ndarray | None = None,
) -> RoomSuggestion:
    """Split a map's free space into rooms and corridors at door-wide narrowings.

    See the module docstring for the steps. Without ``door_width`` the width that makes the
    most seeds is chosen. With ``reachable`` (a roadmap's reachable cells) regions with no
    reachable cell are left out (counted in :attr:`RoomSuggestion.left_out`): a place the
    robot cannot get to is no use to a command. Raises
    :class:`~factorgraph_nl.errors.MapError` when no part of the free space is wider than a
    door.

    Examples
    --------
    >>> grid = np.full((30, 120), 100, dtype=np.int8)
    >>> grid[1:29, 1:29] = 0  # a 2.8 m room ...
    >>> grid[8:22, 30:119] = 0  # ... a 1.4 m x 8.9 m corridor ...
    >>> grid[11:19, 29] = 0  # ... through a 0.8 m door
    >>> found = suggest_rooms(OccupancyMap.from_array(grid, resolution=0.1))
    >>> [(r.name, r.kind) for r in found.rooms], found.door_width
    ([('corridor_1', 'corridor'), ('room_1', 'room')], 0.8)
    """
    from skimage.segmentation import watershed

    for label, value in (("door width", door_width), ("minimum area", min_area)):
        if value is not None and not value > 0:
            raise MapError(f"{label} must be positive", value=value, fix="give e.g. 1.0")
    resolution = occupancy_map.resolution
    free = _free_cells(occupancy_map)
    distance = ndimage.distance_transform_edt(np.pad(free, 1))[1:-1, 1:-1] * resolution
    structure = np.ones((3, 3), dtype=bool)
    if door_width is None:
        door_width = _best_door_width(distance, resolution)
    seeds, count = ndimage.label(distance > door_width / 2.0, structure=structure)
    if count == 0:
        raise MapError(
            "no part of the free space is wider than a door",
            value=f"door width {door_width} m",
            source=occupancy_map.source or occupancy_map.name,
            fix="give a smaller --door-width, or check resolution and free_thresh in the map YAML",
        )
    labels = watershed(-distance, seeds, mask=free, connectivity=2)
    labels = _merge_small(labels, max(1, round(min_area / resolution**2)))
    regions = []
    left_out = 0
    for k in np.unique(labels[labels > 0]):
        mask = labels == k
        area = float(mask.sum()) * resolution**2
        if area < min_area:
            continue
        if reachable is not None and not (mask & reachable).any():
            left_out += 1
            continue
        width = 2.0 * float(distance[mask].max())
        kind = "corridor" if area > corridor_ratio * width * width else "room"
        regions.append((kind, area, width, mask))
    regions.sort(key=lambda r: -r[1])
    rooms = []
    numbers = {"room": 0, "corridor": 0}
    for kind, area, width, mask in regions:
        numbers[kind] += 1
        polygon = _outline(mask, occupancy_map)
        if polygon is None:
            continue
        rooms.append(SuggestedRoom(f"{kind}_{numbers[kind]}", kind, polygon, area, width))
    rooms.sort(key=lambda r: (r.kind, int(r.name.rsplit("_", 1)[1])))
    return RoomSuggestion(tuple(rooms), float(door_width), left_out)


def places_yaml(rooms: list[SuggestedRoom], map_name: str) -> str:
    """The suggested rooms as a places@1 file, each with a comment giving its size.

    Examples
    --------
    >>> room = SuggestedRoom("room_1", "room", np.array([[0, 0], [2, 0], [2, 2.0]]), 2.0, 1.4)
    >>> print(places_yaml([room], "home"))  # doctest: +NORMALIZE_WHITESPACE
    # Rooms and corridors suggested for home by 'fgnl places suggest'.
    # Rename each place to what people call it (kitchen, lobby, ...), add aliases,
    # delete what nobody names, and check the picture: fgnl map --map MAP --places FILE
    schema: factorgraph_nl/places@1
    places:
      # room, 2.0 m^2, 1.4 m at its widest
      - name: room_1
        aliases: []
        polygon: [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]]
    objects: []
    """
    lines = [
        f"# Rooms and corridors suggested for {map_name} by 'fgnl places suggest'.",
        "# Rename each place to what people call it (kitchen, lobby, ...), add aliases,",
        "# delete what nobody names, and check the picture: fgnl map --map MAP --places FILE",
        "schema: factorgraph_nl/places@1",
        "places:",
    ]
    for room in rooms:
        points = ", ".join(f"[{float(x)}, {float(y)}]" for x, y in np.round(room.polygon, 2))
        lines += [
            f"  # {room.kind}, {room.area:.1f} m^2, {room.width:.1f} m at its widest",
            f"  - name: {room.name}",
            "    aliases: []",
            f"    polygon: [{points}]",
        ]
    lines.append("objects: []")
    return "\n".join(lines) + "\n"
