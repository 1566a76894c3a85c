"""Read a ROS map_server YAML file and its image into a grid (validated, one-line errors)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import yaml

from factorgraph_nl.errors import MapError
from factorgraph_nl.fileio.yaml11 import yaml11_float
from factorgraph_nl.world._mapimage import MODES, interpret_pixels, read_image

__all__ = ["read_map_yaml"]

_REQUIRED_KEYS = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh")


def _number(meta: dict, key: str, source: str) -> float:
    value = yaml11_float(meta[key])  # ("5e-2", which map_server reads as a number)
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise MapError(
            f"map YAML key '{key}' must be a number",
            value=value,
            fix=f"write e.g. {key}: 0.5",
            source=source,
        )
    return float(value)


def _read_yaml(path: Path) -> dict:
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise MapError(
            "map YAML not found",
            value=source,
            fix="give the path of a map_server YAML file or a built-in name",
        ) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MapError(
            "cannot read map YAML",
            value=source,
            fix=f"check the file is a readable text file ({type(exc).__name__})",
        ) from None
    try:
        meta = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise MapError(
            f"malformed map YAML{where}",
            source=source,
            fix="fix the YAML syntax (see the ROS map_server YAML format)",
        ) from None
    if not isinstance(meta, dict):
        raise MapError(
            "map YAML must be a mapping of keys",
            value=type(meta).__name__,
            source=source,
            fix="write 'image:', 'resolution:', 'origin:', ... as top-level keys",
        )
    missing = [key for key in _REQUIRED_KEYS if key not in meta]
    if missing:
        raise MapError(
            "map YAML lacks required key(s)",
            value=", ".join(missing),
            source=source,
            fix="add " + ", ".join(f"'{k}'" for k in missing) + " (ROS map_server format)",
        )
    return meta


def read_map_yaml(path: Path) -> tuple[np.ndarray, float, tuple[float, float, float]]:
    """Grid (row 0 at the bottom), resolution and origin of a map_server YAML + image.

    Examples
    --------
    >>> from factorgraph_nl.world.maps import builtin_map_path
    >>> grid, resolution, origin = read_map_yaml(builtin_map_path("willow"))
    >>> grid.shape, resolution, origin
    ((587, 540), 0.1, (0.0, 0.0, 0.0))
    """
    source = str(path)
    meta = _read_yaml(path)
    resolution = _number(meta, "resolution", source)
    if resolution <= 0:
        raise MapError(
            "map resolution must be positive",
            value=meta["resolution"],
            source=source,
            fix="give metres per pixel, e.g. resolution: 0.05",
        )
    occupied = _number(meta, "occupied_thresh", source)
    free = _number(meta, "free_thresh", source)
    if not (0.0 <= free < occupied <= 1.0):
        raise MapError(
            "map thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1",
            value=f"free_thresh={free}, occupied_thresh={occupied}",
            source=source,
            fix="use e.g. free_thresh: 0.196 and occupied_thresh: 0.65",
        )
    negate = meta["negate"]
    if negate not in (0, 1) or isinstance(negate, float):
        raise MapError(
            "map YAML key 'negate' must be 0 or 1",
            value=negate,
            source=source,
            fix="write negate: 0 (white is free) or negate: 1 (black is free)",
        )
    mode = str(meta.get("mode", "trinary")).lower()
    if mode not in MODES:
        raise MapError(
            "unknown map mode",
            value=meta.get("mode"),
            choices=MODES,
            source=source,
            fix="set mode to trinary (the default), scale or raw",
        )
    origin = meta["origin"]
    if isinstance(origin, list | tuple):
        origin = [yaml11_float(v) for v in origin]
    if (
        not isinstance(origin, list | tuple)
        or len(origin) != 3
        or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in origin)
    ):
        raise MapError(
            "map origin must be a list of three numbers [x, y, yaw]",
            value=origin,
            source=source,
            fix="write e.g. origin: [0.0, 0.0, 0.0]",
        )
    image_entry = meta["image"]
    if not isinstance(image_entry, str) or not image_entry.strip():
        raise MapError(
            "map YAML key 'image' must be a file name",
            value=image_entry,
            source=source,
            fix="write e.g. image: map.pgm",
        )
    image_path = Path(image_entry)
    if not image_path.is_absolute():
        image_path = path.parent / image_path
    pixels = read_image(image_path)
    values = interpret_pixels(
        pixels, negate=bool(negate), occupied_thresh=occupied, free_thresh=free, mode=mode
    )
    origin_xyz = (float(origin[0]), float(origin[1]), float(origin[2]))
    return values[::-1], resolution, origin_xyz  # image row 0 is the top; grid row 0 the bottom
