"""Why a roadmap component was dropped, and how much free space the roadmap misses.

A component of the roadmap that is not joined to the main one is cut off in one of these
ways, tested in order from a cell of each:

* ``narrow``: the map's free cells join it to the main part, but only through an opening
  narrower than the robot (its disc does not fit through); the widest such opening is
  measured (to a cell) and reported;
* ``unknown``: its free space joins the main part only across unknown (unscanned) cells;
* ``island``: free space enclosed on every side by walls (or the map's edge);
* ``smoothing``: the robot fits through to the main part, but the roadmap's skeleton did not
  join them (a neck the smoothing removed).

Examples
--------
>>> REASONS["island"]
'islands walled all round'
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy import ndimage

__all__ = ["REASONS", "dropped_reasons", "reasons_text", "unreached_fraction"]

#: How each reason reads in a summary.
REASONS = {
    "narrow": "behind openings narrower than the robot",
    "unknown": "behind unknown space",
    "island": "islands walled all round",
    "smoothing": "cut off by the roadmap's smoothing",
}

_EIGHT = np.ones((3, 3), dtype=bool)


def dropped_reasons(
    grid: np.ndarray,
    clearance: np.ndarray,
    inflated: np.ndarray,
    main_cell: tuple[int, int],
    cells: Sequence[tuple[int, int]],
    *,
    robot_radius: float,
    resolution: float,
) -> list[tuple[str, float | None]]:
    """For each dropped component (a free cell of it), its reason and, for ``narrow``, the
    width (m) of the widest opening that joins it to the main part (to about a cell).

    ``clearance`` is the distance (m) from each cell centre to the nearest obstacle (0 on
    obstacles), ``inflated`` where the robot's disc fits.

    Examples
    --------
    >>> grid = np.full((5, 11), 100, dtype=np.int8)
    >>> grid[1:4, 1:5] = 0
    >>> grid[1:4, 6:10] = 0
    >>> grid[2, 5] = 0  # a one-cell gap
    >>> free = grid == 0
    >>> clearance = ndimage.distance_transform_edt(np.pad(free, 1))[1:-1, 1:-1] * 0.1
    >>> dropped_reasons(grid, clearance, clearance >= 0.2, (2, 2), [(2, 8)],
    ...                 robot_radius=0.2, resolution=0.1)
    [('narrow', 0.15)]
    >>> grid[2, 5] = -1  # unknown instead
    >>> free = grid == 0
    >>> clearance = ndimage.distance_transform_edt(np.pad(free, 1))[1:-1, 1:-1] * 0.1
    >>> dropped_reasons(grid, clearance, clearance >= 0.2, (2, 2), [(2, 8)],
    ...                 robot_radius=0.2, resolution=0.1)
    [('unknown', None)]
    """
    free = clearance > 0
    free_labels, _ = ndimage.label(free, structure=_EIGHT)
    robot_labels, _ = ndimage.label(inflated, structure=_EIGHT)
    with_unknown, _ = ndimage.label(free | (grid < 0), structure=_EIGHT)
    main = tuple(main_cell)
    widths: dict[float, np.ndarray] = {}

    def joined_at(radius: float) -> np.ndarray:
        if radius not in widths:
            widths[radius] = ndimage.label(clearance >= radius - 1e-9, structure=_EIGHT)[0]
        return widths[radius]

    reasons: list[tuple[str, float | None]] = []
    for cell in cells:
        cell = tuple(cell)
        if robot_labels[cell] and robot_labels[cell] == robot_labels[main]:
            reasons.append(("smoothing", None))
        elif free_labels[cell] == free_labels[main]:
            # The widest opening: the largest clearance at which both sides still join.
            radius = robot_radius
            while radius > resolution:
                radius = round(radius - resolution / 2.0, 6)
                labels = joined_at(radius)
                if labels[cell] and labels[cell] == labels[main]:
                    break
            # A gap of n cells has a clearance of n / 2 (n even) or (n + 1) / 2 cells (odd)
            # at its middle: the width is known to about a cell.
            reasons.append(("narrow", round(max(2.0 * radius - resolution / 2, resolution), 2)))
        elif with_unknown[cell] == with_unknown[main]:
            reasons.append(("unknown", None))
        else:
            reasons.append(("island", None))
    return reasons


def reasons_text(reasons: Sequence[tuple[str, float | None]], lengths: Sequence[float]) -> str:
    """The reasons summed up, the biggest share first: count and metres of pathlets each.

    Examples
    --------
    >>> reasons_text([("island", None), ("narrow", 0.5), ("island", None)], [1.0, 5.0, 2.0])
    '1 behind openings narrower than the robot (5.0 m; widest 0.50 m), 2 islands walled all \
round (3.0 m)'
    """
    parts = []
    for key in REASONS:
        picked = [(w, n) for (k, w), n in zip(reasons, lengths, strict=True) if k == key]
        if not picked:
            continue
        metres = sum(n for _, n in picked)
        widest = max((w for w, _ in picked if w is not None), default=None)
        extra = f"; widest {widest:.2f} m" if widest is not None else ""
        parts.append((metres, f"{len(picked)} {REASONS[key]} ({metres:.1f} m{extra})"))
    parts.sort(key=lambda p: -p[0])
    return ", ".join(text for _, text in parts)


def unreached_fraction(inflated: np.ndarray, reachable: np.ndarray) -> float:
    """The share of the free space where the robot fits that the roadmap does not reach.

    Examples
    --------
    >>> unreached_fraction(np.ones((2, 2), bool), np.array([[True, False], [False, False]]))
    0.75
    """
    room = int(inflated.sum())
    return 0.0 if room == 0 else round(1.0 - float(reachable.sum()) / room, 6)
