"""Occupancy maps: ROS map_server YAML + PGM/PNG, read with map_server's semantics.

The grid is int8 with FREE = 0, OCCUPIED = 100, UNKNOWN = -1 (scale mode keeps its in-between
values 1..99, raw mode its raw values 0..100; see :mod:`factorgraph_nl.world._mapimage`).
``grid[0]`` is the BOTTOM image row, so the row index grows with y. ``origin`` (x, y, yaw) is the
pose of the lower-left corner of the lower-left cell; cells are rotated by yaw about it.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from factorgraph_nl.errors import MapError
from factorgraph_nl.world._mapfile import read_map_yaml
from factorgraph_nl.world._mapimage import FREE, OCCUPIED, UNKNOWN

__all__ = [
    "FREE",
    "OCCUPIED",
    "UNKNOWN",
    "OccupancyMap",
    "builtin_map_names",
    "builtin_map_path",
    "load_map",
]

_BUILTIN_ROOT = Path(__file__).resolve().parent.parent / "data" / "maps"


@dataclass(frozen=True, eq=False)
class OccupancyMap:
    """An occupancy grid in the map frame (metres, x right, y up).

    Examples
    --------
    >>> grid = np.array([[0, 0, 100], [0, -1, 0]], dtype=np.int8)
    >>> m = OccupancyMap.from_array(grid, resolution=0.5, origin=(1.0, 2.0, 0.0))
    >>> m.shape, int(m.free.sum())
    ((2, 3), 4)
    >>> m.cell_to_world(np.array([1, 2])).tolist()
    [2.25, 2.75]
    """

    name: str
    source: str
    grid: np.ndarray
    resolution: float
    origin: tuple[float, float, float]

    def __post_init__(self) -> None:
        grid = np.array(self.grid, dtype=np.int8, copy=True)
        if grid.ndim != 2 or grid.size == 0:
            raise MapError(
                "map grid must be a non-empty 2-D array",
                value=f"shape {grid.shape}",
                fix="pass an int8 array of shape (rows, cols)",
                source=self.source or None,
            )
        grid.setflags(write=False)
        object.__setattr__(self, "grid", grid)
        if not (isinstance(self.resolution, int | float) and math.isfinite(self.resolution)):
            raise MapError(
                "map resolution must be a number",
                value=self.resolution,
                fix="give metres per cell, e.g. 0.05",
                source=self.source or None,
            )
        if self.resolution <= 0:
            raise MapError(
                "map resolution must be positive",
                value=self.resolution,
                fix="give metres per cell, e.g. 0.05",
                source=self.source or None,
            )
        object.__setattr__(self, "resolution", float(self.resolution))
        origin = tuple(float(v) for v in self.origin)
        if len(origin) != 3 or not all(math.isfinite(v) for v in origin):
            raise MapError(
                "map origin must be three finite numbers [x, y, yaw]",
                value=self.origin,
                fix="write e.g. origin: [0.0, 0.0, 0.0]",
                source=self.source or None,
            )
        object.__setattr__(self, "origin", origin)
        if not np.any(grid == FREE):
            raise MapError(
                "map has no free space",
                value=self.name,
                fix="check negate and free_thresh in the YAML (free pixels must be light)",
                source=self.source or None,
            )

    @classmethod
    def from_array(
        cls,
        grid: np.ndarray,
        *,
        resolution: float,
        origin: tuple[float, float, float] = (0.0, 0.0, 0.0),
        name: str = "array",
    ) -> OccupancyMap:
        """An in-memory map; ``grid[0]`` is the bottom row.

        Examples
        --------
        >>> m = OccupancyMap.from_array(np.zeros((4, 5)), resolution=0.1)
        >>> m.name, m.source, m.grid.dtype.name
        ('array', '', 'int8')
        """
        return cls(
            name=name, source="", grid=np.asarray(grid), resolution=resolution, origin=origin
        )

    @functools.cached_property
    def free(self) -> np.ndarray:
        """Boolean grid, True where the cell is FREE.

        Examples
        --------
        >>> OccupancyMap.from_array(np.array([[0, 100, -1, 50]]), resolution=1.0).free.tolist()
        [[True, False, False, False]]
        """
        free = self.grid == FREE
        free.setflags(write=False)
        return free

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, cols) of the grid.

        Examples
        --------
        >>> OccupancyMap.from_array(np.zeros((3, 7)), resolution=1.0).shape
        (3, 7)
        """
        return (int(self.grid.shape[0]), int(self.grid.shape[1]))

    def _rotation(self) -> tuple[float, float]:
        yaw = self.origin[2]
        return math.cos(yaw), math.sin(yaw)

    def world_to_local(self, xy: np.ndarray) -> np.ndarray:
        """Coordinates in the grid frame (metres from the origin corner along the cell axes).

        Examples
        --------
        >>> m = OccupancyMap.from_array(np.zeros((2, 2)), resolution=1.0, origin=(1, 1, np.pi / 2))
        >>> np.round(m.world_to_local(np.array([1.0, 2.0])), 6).tolist()
        [1.0, 0.0]
        """
        xy = np.asarray(xy, dtype=np.float64)
        c, s = self._rotation()
        dx = xy[..., 0] - self.origin[0]
        dy = xy[..., 1] - self.origin[1]
        return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=-1)

    def world_to_cell(self, xy: np.ndarray) -> np.ndarray:
        """(row, col) of the cell holding each point; may lie outside the grid.

        Examples
        --------
        >>> m = OccupancyMap.from_array(np.zeros((10, 20)), resolution=0.5, origin=(-1, 0, 0))
        >>> m.world_to_cell(np.array([[0.1, 0.1], [-0.9, 4.9]])).tolist()
        [[0, 2], [9, 0]]
        """
        local = self.world_to_local(xy) / self.resolution
        return np.stack([np.floor(local[..., 1]), np.floor(local[..., 0])], axis=-1).astype(
            np.int64
        )

    def cell_to_world(self, rc: np.ndarray) -> np.ndarray:
        """Centres (x, y) of cells given as (row, col).

        Examples
        --------
        >>> m = OccupancyMap.from_array(np.zeros((10, 20)), resolution=0.5, origin=(-1, 0, 0))
        >>> m.cell_to_world(np.array([[0, 2], [9, 0]])).tolist()
        [[0.25, 0.25], [-0.75, 4.75]]
        """
        rc = np.asarray(rc, dtype=np.float64)
        u = (rc[..., 1] + 0.5) * self.resolution
        v = (rc[..., 0] + 0.5) * self.resolution
        c, s = self._rotation()
        return np.stack([self.origin[0] + c * u - s * v, self.origin[1] + s * u + c * v], axis=-1)

    def _cells_in_bounds(self, rc: np.ndarray) -> np.ndarray:
        rows, cols = self.shape
        return (rc[..., 0] >= 0) & (rc[..., 0] < rows) & (rc[..., 1] >= 0) & (rc[..., 1] < cols)

    def in_bounds(self, xy: np.ndarray) -> np.ndarray:
        """Whether each point lies on the grid.

        Examples
        --------
        >>> m = OccupancyMap.from_array(np.zeros((2, 2)), resolution=1.0)
        >>> m.in_bounds(np.array([[0.5, 0.5], [2.5, 0.5], [-0.1, 1.0]])).tolist()
        [True, False, False]
        """
        return self._cells_in_bounds(self.world_to_cell(xy))

    def is_free(self, xy: np.ndarray) -> np.ndarray:
        """Whether each point lies in a FREE cell (False outside the map).

        Examples
        --------
        >>> m = OccupancyMap.from_array(np.array([[0, 100]]), resolution=1.0)
        >>> m.is_free(np.array([[0.5, 0.5], [1.5, 0.5], [9.0, 9.0]])).tolist()
        [True, False, False]
        """
        rc = self.world_to_cell(xy)
        inside = self._cells_in_bounds(rc)
        rows = np.clip(rc[..., 0], 0, self.shape[0] - 1)
        cols = np.clip(rc[..., 1], 0, self.shape[1] - 1)
        return inside & self.free[rows, cols]

    def extent(self) -> tuple[float, float, float, float]:
        """(xmin, xmax, ymin, ymax) of the grid's bounding box in the map frame.

        Examples
        --------
        >>> OccupancyMap.from_array(np.zeros((2, 4)), resolution=0.5, origin=(1, 2, 0)).extent()
        (1.0, 3.0, 2.0, 3.0)
        """
        rows, cols = self.shape
        u = np.array([0.0, cols, cols, 0.0]) * self.resolution
        v = np.array([0.0, 0.0, rows, rows]) * self.resolution
        c, s = self._rotation()
        xs = self.origin[0] + c * u - s * v
        ys = self.origin[1] + s * u + c * v
        return (float(xs.min()), float(xs.max()), float(ys.min()), float(ys.max()))


def builtin_map_names() -> list[str]:
    """Names of the maps shipped with the package.

    Examples
    --------
    >>> "willow" in builtin_map_names()
    True
    """
    if not _BUILTIN_ROOT.is_dir():
        return []
    return sorted(p.name for p in _BUILTIN_ROOT.iterdir() if (p / f"{p.name}.yaml").is_file())


def builtin_map_path(name: str) -> Path:
    """The YAML file of a built-in map.

    Examples
    --------
    >>> builtin_map_path("willow").name
    'willow.yaml'
    """
    names = builtin_map_names()
    if name not in names:
        raise MapError(
            "unknown built-in map",
            value=name,
            choices=names,
            fix="use one of the built-in names or give the path of a map_server YAML file",
        )
    return _BUILTIN_ROOT / name / f"{name}.yaml"


def _looks_like_path(name_or_path: str | Path) -> bool:
    if isinstance(name_or_path, Path):
        return True
    text = str(name_or_path)
    return "/" in text or "\\" in text or text.endswith((".yaml", ".yml")) or Path(text).exists()


def load_map(name_or_path: str | Path) -> OccupancyMap:
    """Load a built-in map by name ("willow") or a ROS map_server YAML file by path.

    Examples
    --------
    >>> m = load_map("willow")
    >>> m.name, m.shape, m.resolution
    ('willow', (587, 540), 0.1)
    """
    if _looks_like_path(name_or_path):
        path = Path(name_or_path)
        name = path.stem
    else:
        name = str(name_or_path)
        path = builtin_map_path(name)
    grid, resolution, origin = read_map_yaml(path)
    return OccupancyMap(
        name=name, source=str(path), grid=grid, resolution=resolution, origin=origin
    )
