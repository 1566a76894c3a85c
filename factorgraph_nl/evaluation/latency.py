"""Re-plan latency as a robot needs it: percentiles and deadline misses, not the mean.

A robot that re-plans at 5 to 10 Hz is held up by its slowest re-plans, so runs and
benchmarks report the 50th, 95th and 99th percentile re-plan times and how many re-plans
took longer than the deadline.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

__all__ = ["DEFAULT_DEADLINE_S", "format_latency", "latency_summary"]

#: The re-plan deadline the summaries count misses against (seconds).
DEFAULT_DEADLINE_S = 0.1


def latency_summary(seconds: Iterable[float], deadline_s: float = DEFAULT_DEADLINE_S) -> dict:
    """Percentiles (ms) of re-plan times and the number over ``deadline_s``.

    A percentile is a measured time (the nearest rank at or above it), never an
    interpolation between two re-plans.

    Examples
    --------
    >>> s = latency_summary([0.01] * 197 + [0.05, 0.05, 0.2])
    >>> s["p50_ms"], s["p95_ms"], s["p99_ms"], s["max_ms"], s["deadline_misses"], s["replans"]
    (10.0, 10.0, 50.0, 200.0, 1, 200)
    >>> latency_summary([])["p99_ms"] is None
    True
    """
    import numpy as np

    values = np.asarray(list(seconds), dtype=float) * 1000.0
    out: dict[str, Any] = {"replans": int(values.size), "deadline_ms": 1000.0 * deadline_s}
    if values.size == 0:
        out.update(p50_ms=None, p95_ms=None, p99_ms=None, max_ms=None, mean_ms=None)
        out["deadline_misses"] = 0
        return out
    for q in (50, 95, 99):
        out[f"p{q}_ms"] = round(float(np.percentile(values, q, method="higher")), 3)
    out["max_ms"] = round(float(values.max()), 3)
    out["mean_ms"] = round(float(values.mean()), 3)
    out["deadline_misses"] = int((values > 1000.0 * deadline_s).sum())
    return out


def format_latency(summary: dict) -> str:
    """One line: the percentiles and the deadline misses.

    Examples
    --------
    >>> format_latency(latency_summary([0.01, 0.02, 0.3]))
    're-plan p50 20 ms, p95 300 ms, p99 300 ms, max 300 ms; 1 of 3 over the 100 ms deadline'
    """
    if not summary["replans"]:
        return "no re-plans"
    return (
        f"re-plan p50 {summary['p50_ms']:.0f} ms, p95 {summary['p95_ms']:.0f} ms, "
        f"p99 {summary['p99_ms']:.0f} ms, max {summary['max_ms']:.0f} ms; "
        f"{summary['deadline_misses']} of {summary['replans']} over the "
        f"{summary['deadline_ms']:.0f} ms deadline"
    )
