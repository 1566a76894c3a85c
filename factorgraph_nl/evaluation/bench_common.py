"""Helpers shared by the benchmark's parts: timing calls in pairs, and text tables."""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Callable
from typing import Any

__all__: list[str] = []


def _num(value: Any, digits: int = 1) -> str:
    if value is None:
        return "-"
    if isinstance(value, float) and math.isfinite(value):
        return f"{value:.{digits}f}"
    return str(value)


def _table(head: tuple[str, ...], rows: list[tuple], width: int = 10) -> list[str]:
    lines = ["  ".join(f"{h:>{width}}" for h in head)]
    lines += ["  ".join(f"{c!s:>{width}}" for c in cells) for cells in rows]
    return lines


def _timed(run: Callable[[], Any]) -> tuple[float, Any]:
    started = time.perf_counter()
    result = run()
    return 1000.0 * (time.perf_counter() - started), result


def _paired(ours: Callable[[], Any], theirs: Callable[[], Any], repeats: int) -> tuple:
    """Two calls timed back to back ``repeats`` times (after a warm-up of each): their
    median ms, the median of the per-repeat ratios theirs / ours, and each last result.

    Back to back puts both under the same load at nearly the same moment, so the ratio is
    steadier than a ratio of medians taken minutes apart on a shared machine; the order
    alternates, since the second call of a pair tends to pay for the first's garbage.
    """
    ours(), theirs()
    mine, other, ratios = [], [], []
    a = b = None
    for i in range(repeats):
        if i % 2:
            (tb, b), (ta, a) = _timed(theirs), _timed(ours)
        else:
            (ta, a), (tb, b) = _timed(ours), _timed(theirs)
        mine.append(ta)
        other.append(tb)
        ratios.append(tb / max(ta, 1e-9))
    return statistics.median(mine), statistics.median(other), statistics.median(ratios), a, b
