"""Reading and validating places@1 files (the types live in :mod:`.places`)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import yaml

from factorgraph_nl.errors import PlacesError
from factorgraph_nl.world.places import (
    _OBJECT_KEYS,
    _PLACE_KEYS,
    SCHEMA,
    Place,
    Places,
    SceneObject,
    normalise_name,
)
from factorgraph_nl.world.reach import REACH, free_within_reach


def _fail(what: str, source: str, **kwargs: object) -> PlacesError:
    return PlacesError(what, source=source or None, **kwargs)  # type: ignore[arg-type]


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _point(value: object, what: str, source: str) -> np.ndarray:
    if (
        not isinstance(value, list | tuple)
        or len(value) != 2
        or not all(_is_number(v) for v in value)
    ):
        raise _fail(what, source, value=value, fix="write a point as [x, y] in metres")
    return np.array([float(value[0]), float(value[1])])


def _segments_cross(p: np.ndarray, q: np.ndarray, r: np.ndarray, s: np.ndarray) -> bool:
    """Whether closed segments pq and rs share a point."""

    def orient(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> float:
        return float((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))

    def on(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> bool:  # c on segment ab, collinear
        return min(a[0], b[0]) <= c[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= c[1] <= max(
            a[1], b[1]
        )

    d1, d2, d3, d4 = orient(r, s, p), orient(r, s, q), orient(p, q, r), orient(p, q, s)
    if ((d1 > 0 > d2) or (d1 < 0 < d2)) and ((d3 > 0 > d4) or (d3 < 0 < d4)):
        return True
    return (
        (d1 == 0 and on(r, s, p))
        or (d2 == 0 and on(r, s, q))
        or (d3 == 0 and on(p, q, r))
        or (d4 == 0 and on(p, q, s))
    )


def _self_intersection(polygon: np.ndarray) -> tuple[int, int] | None:
    """The first pair of edges (i, j) of a closed polygon that touch other than at a shared end."""
    k = len(polygon)
    for i in range(k):
        p, q = polygon[i], polygon[(i + 1) % k]
        for j in range(i + 1, k):
            r, s = polygon[j], polygon[(j + 1) % k]
            if j == i + 1 or (i == 0 and j == k - 1):
                # neighbours share a vertex; they must not fold back over each other
                shared = q if j == i + 1 else p
                other_a, other_b = (p, s) if j == i + 1 else (q, r)
                a, b = other_a - shared, other_b - shared
                cross = a[0] * b[1] - a[1] * b[0]
                if abs(cross) <= 1e-12 and float(np.dot(a, b)) > 0:
                    return (i, j)
                continue
            if _segments_cross(p, q, r, s):
                return (i, j)
    return None


def _in_map(points: np.ndarray, occupancy_map: object) -> np.ndarray:
    xmin, xmax, ymin, ymax = occupancy_map.extent()  # type: ignore[attr-defined]
    tol = 1e-9
    x, y = points[..., 0], points[..., 1]
    return (x >= xmin - tol) & (x <= xmax + tol) & (y >= ymin - tol) & (y <= ymax + tol)


def _names_of(entry: dict, label: str, source: str) -> tuple[str, tuple[str, ...]]:
    name = entry.get("name")
    if not isinstance(name, str) or not name.strip():
        raise _fail(
            f"{label} needs a 'name' (a non-empty string)",
            source,
            value=name,
            fix="write e.g. name: kitchen",
        )
    aliases = entry.get("aliases", [])
    if isinstance(aliases, str):
        aliases = [aliases]
    if not isinstance(aliases, list) or not all(isinstance(a, str) and a.strip() for a in aliases):
        raise _fail(
            f"aliases of place '{name}' must be a list of strings",
            source,
            value=aliases,
            fix="write e.g. aliases: [break room, cafeteria]",
        )
    for text in (name, *aliases):
        if text != text.lower():
            raise _fail(
                "place names and aliases must be lower case",
                source,
                value=text,
                fix=f"write '{text.lower()}'",
            )
    return normalise_name(name), tuple(normalise_name(a) for a in aliases)


def _parse_place(entry: object, index: int, source: str, occupancy_map: object) -> Place:
    label = f"place #{index + 1}"
    if not isinstance(entry, dict):
        raise _fail(
            f"{label} must be a mapping",
            source,
            value=entry,
            fix="write '- name: ...' with 'polygon:' or 'center:' and 'radius:'",
        )
    unknown = sorted(set(entry) - set(_PLACE_KEYS), key=str)
    if unknown:
        raise _fail(
            f"unknown key in {label}",
            source,
            value=unknown[0],
            choices=_PLACE_KEYS,
            fix="remove or rename the key",
        )
    name, aliases = _names_of(entry, label, source)
    label = f"place '{name}'"
    has_polygon = "polygon" in entry
    has_disc = "center" in entry or "radius" in entry
    if has_polygon == has_disc:
        raise _fail(
            f"{label} needs either 'polygon' or 'center' and 'radius'",
            source,
            fix="give polygon: [[x, y], ...] (3 or more points) or center: [x, y] and radius: r",
        )
    if has_polygon:
        vertices = entry["polygon"]
        if not isinstance(vertices, list) or len(vertices) < 3:
            raise _fail(
                f"polygon of {label} needs at least 3 points",
                source,
                value=vertices,
                fix="list 3 or more [x, y] corners",
            )
        polygon = np.array([_point(v, f"bad polygon point in {label}", source) for v in vertices])
        if (np.roll(polygon, -1, axis=0) == polygon).all(axis=1).any():
            raise _fail(
                f"polygon of {label} repeats a point",
                source,
                fix="remove the repeated corner (do not close the polygon by repeating the first)",
            )
        crossing = _self_intersection(polygon)
        if crossing is not None:
            raise _fail(
                f"polygon of {label} intersects itself",
                source,
                value=f"edges {crossing[0] + 1} and {crossing[1] + 1}",
                fix="list the corners in order around the boundary",
            )
        place = Place.from_polygon(name, polygon, aliases)
        if occupancy_map is not None and not _in_map(polygon, occupancy_map).all():
            bad = polygon[~_in_map(polygon, occupancy_map)][0]
            raise _fail(
                f"polygon of {label} leaves the map",
                source,
                value=bad.tolist(),
                fix=f"keep every corner inside the map extent {_extent_text(occupancy_map)}",
            )
        return place
    if "center" not in entry or "radius" not in entry:
        raise _fail(
            f"disc {label} needs both 'center' and 'radius'",
            source,
            fix="write center: [x, y] and radius: r",
        )
    center = _point(entry["center"], f"bad center of {label}", source)
    radius = entry["radius"]
    if not _is_number(radius) or radius <= 0:
        raise _fail(
            f"radius of {label} must be a positive number",
            source,
            value=radius,
            fix="write e.g. radius: 1.5 (metres)",
        )
    if occupancy_map is not None and not _in_map(center, occupancy_map):
        raise _fail(
            f"center of {label} is outside the map",
            source,
            value=center.tolist(),
            fix=f"put it inside the map extent {_extent_text(occupancy_map)}",
        )
    return Place.from_disc(name, center, float(radius), aliases)


def _extent_text(occupancy_map: object) -> str:
    xmin, xmax, ymin, ymax = occupancy_map.extent()  # type: ignore[attr-defined]
    return f"x {xmin:g}..{xmax:g}, y {ymin:g}..{ymax:g}"


def _parse_objects(entries: object, source: str, occupancy_map: object) -> tuple[SceneObject, ...]:
    if entries is None:
        return ()
    if not isinstance(entries, list):
        raise _fail(
            "'objects' must be a list",
            source,
            value=type(entries).__name__,
            fix="write '- class: sink' / '  xy: [x, y]' items",
        )
    counts: dict[str, int] = {}
    objects: list[SceneObject] = []
    for index, entry in enumerate(entries):
        label = f"object #{index + 1}"
        if not isinstance(entry, dict):
            raise _fail(f"{label} must be a mapping", source, value=entry, fix="give class and xy")
        unknown = sorted(set(entry) - set(_OBJECT_KEYS), key=str)
        if unknown:
            raise _fail(
                f"unknown key in {label}",
                source,
                value=unknown[0],
                choices=_OBJECT_KEYS,
                fix="remove or rename the key",
            )
        class_name = entry.get("class")
        if not isinstance(class_name, str) or not class_name.strip():
            raise _fail(
                f"{label} needs a 'class'", source, value=class_name, fix="write e.g. class: sink"
            )
        class_name = normalise_name(class_name)
        if "xy" not in entry:
            raise _fail(f"{label} ({class_name}) needs 'xy'", source, fix="write xy: [x, y]")
        xy = _point(entry["xy"], f"bad xy of {label} ({class_name})", source)
        counts[class_name] = counts.get(class_name, 0) + 1
        name = entry.get("name") or f"{class_name} {counts[class_name]}"
        if occupancy_map is not None:
            if not _in_map(xy, occupancy_map):
                raise _fail(
                    f"{label} ({class_name}) is outside the map",
                    source,
                    value=xy.tolist(),
                    fix=f"put it inside the map extent {_extent_text(occupancy_map)}",
                )
            # A detected refrigerator or copier is an obstacle to the laser that saw it, so
            # an object may sit on an occupied or unknown cell; it must only be within reach
            # of free space, where the robot can stand next to it.
            if not bool(occupancy_map.is_free(xy)) and not free_within_reach(  # type: ignore[attr-defined]
                occupancy_map, xy
            ):
                raise _fail(
                    f"{label} ({class_name}) is more than {REACH:g} m from any free cell",
                    source,
                    value=xy.tolist(),
                    fix=f"move it to within {REACH:g} m of the map's free space",
                )
        xy.setflags(write=False)
        objects.append(SceneObject(name=normalise_name(str(name)), class_name=class_name, xy=xy))
    names = [thing.name for thing in objects]
    for name in names:
        if names.count(name) > 1:
            raise _fail("duplicate object name", source, value=name, fix="rename one of them")
    return tuple(objects)


def parse_places(data: object, *, source: str = "", occupancy_map: object = None) -> Places:
    """Validate already-read YAML data of a places@1 file.

    Examples
    --------
    >>> data = {"schema": SCHEMA, "places": [{"name": "hall", "center": [1, 1], "radius": 2}]}
    >>> parse_places(data).names()
    ['hall']
    >>> parse_places({"schema": "places@2", "places": []})
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.PlacesError: unknown places schema 'places@2'; ...
    """
    if not isinstance(data, dict):
        raise _fail(
            "places file must be a mapping with 'schema' and 'places'",
            source,
            value=type(data).__name__,
            fix=f"start the file with 'schema: {SCHEMA}'",
        )
    if "schema" not in data:
        raise _fail("places file lacks 'schema'", source, fix=f"add 'schema: {SCHEMA}'")
    if data["schema"] != SCHEMA:
        raise _fail(
            "unknown places schema",
            source,
            value=data["schema"],
            choices=[SCHEMA],
            fix=f"write 'schema: {SCHEMA}'",
        )
    unknown = sorted(set(data) - {"schema", "places", "objects"}, key=str)
    if unknown:
        raise _fail(
            "unknown top-level key in places file",
            source,
            value=unknown[0],
            choices=["objects", "places", "schema"],
            fix="remove or rename the key",
        )
    if "places" not in data:
        raise _fail("places file lacks 'places'", source, fix="add a 'places:' list")
    entries = data["places"] or []
    if not isinstance(entries, list):
        raise _fail(
            "'places' must be a list",
            source,
            value=type(entries).__name__,
            fix="write '- name: ...'",
        )
    places = tuple(_parse_place(e, i, source, occupancy_map) for i, e in enumerate(entries))
    seen: dict[str, str] = {}
    for place in places:
        for text in place.names:
            if text in seen:
                owner = seen[text]
                what = "duplicate place name or alias"
                where = f" (used by '{owner}' and '{place.name}')" if owner != place.name else ""
                raise _fail(what + where, source, value=text, fix="make every name unique")
            seen[text] = place.name
    objects = _parse_objects(data.get("objects"), source, occupancy_map)
    return Places(places=places, objects=objects, source=source)


def load_places(path: str | Path, occupancy_map: object = None) -> Places:
    """Read and validate a places@1 YAML file; checked against the map when given.

    Examples
    --------
    >>> load_places("no/such/file.yaml")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.PlacesError: places file not found (in no/such/file.yaml); ...
    """
    path = Path(path)
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise _fail(
            "places file not found", source, fix="check the --places path (a places@1 YAML file)"
        ) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise _fail(
            "cannot read places file", source, fix=f"check it is a text file ({type(exc).__name__})"
        ) from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise _fail(
            f"malformed places YAML{where}", source, fix="fix the YAML syntax (docs/formats.md)"
        ) from None
    return parse_places(data, source=source, occupancy_map=occupancy_map)
