"""Inference alone against pgmpy, at stated joint sizes: part of ``fgnl bench``.

Both sides start from the same factor tables, already computed: ours as the graph's cached
log tables, pgmpy's as the ``DiscreteMarkovNetwork`` exported from them (integer states).
Timed is the search alone: enumeration's argmin over the joint states
(:func:`~factorgraph_nl.inference._scoring.state_costs`) against pgmpy's MAP query by
belief propagation and by variable elimination (:func:`~factorgraph_nl.inference.pgmpy.
solve_network`), each pair of calls back to back, in alternating order. The joint size is
the product of every variable's domain (robot paths x person paths x Φ), set by how many
robot paths the graph keeps; a ratio counts only where pgmpy's answer has enumeration's
optimum. Computing the tables is the same work on both sides (pgmpy has to be given
them), so it is not part of either time.
"""

from __future__ import annotations

import math
import sys
from typing import Any

__all__ = [
    "JOINT_SIZES",
    "PGMPY_RATIO_TARGET",
    "format_pgmpy",
    "pgmpy_inference",
    "pgmpy_target",
    "plot_pgmpy",
]

#: The joint sizes (product of all domain sizes) the comparison is made at.
JOINT_SIZES = (10**3, 10**4, 10**5, 10**6)
#: Times faster than each of pgmpy's MAP routes at the largest size, with the same optimum.
PGMPY_RATIO_TARGET = 50.0
#: A graph counts for a size when its joint size is within this factor of it.
_SIZE_TOLERANCE = 1.5
_ROUTES = {"bp": "belief_propagation", "ve": "variable_elimination"}


def _joint(graph: Any) -> int:
    return math.prod(v.size for v in graph.variables.values())


def _at_size(graph: Any, size: int) -> Any | None:
    """The graph with as many robot paths as make its joint size about ``size``, or None."""
    import numpy as np

    robot = graph.paths("robot_path")
    per_path = _joint(graph) / len(robot)
    count = round(size / per_path)
    if not 1 <= count <= len(robot):
        return None
    view = graph.with_candidates(robot=robot.select(np.arange(count)))
    if not 1 / _SIZE_TOLERANCE <= _joint(view) / size <= _SIZE_TOLERANCE:
        return None
    return view


def pgmpy_inference(
    graphs: dict[int, Any],
    repeats: int,
    *,
    sizes: tuple[int, ...] = JOINT_SIZES,
    progress: bool = False,
) -> list[dict[str, Any]]:
    """One row per (command, joint size) that the command's candidates reach.

    Each row: ``sdcs``, ``joint_target``, ``joint``, ``robot_paths``, ``ours_ms`` (enumeration's
    search), and per pgmpy route (``bp``, ``ve``) its median ms, the median of the per-pair
    ratios pgmpy / ours, and whether its answer has enumeration's optimum.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> rows = pgmpy_inference({1: example_graph()}, 1, sizes=(100,))
    >>> [(r["joint_target"], r["same_optimum_bp"], r["same_optimum_ve"]) for r in rows]
    [(100, True, True)]
    """
    import warnings

    from factorgraph_nl.evaluation.bench_common import _paired
    from factorgraph_nl.graph.pgmpy_export import to_pgmpy
    from factorgraph_nl.inference._scoring import state_costs
    from factorgraph_nl.inference.pgmpy import solve_network

    rows = []
    for sdcs, graph in graphs.items():
        for size in sizes:
            view = _at_size(graph, size)
            if view is None:
                continue
            if progress:
                print(f"fgnl bench: pgmpy, {sdcs} SDC(s), {size} joint", file=sys.stderr)
            view.tables()
            ours = state_costs(view).argmin()
            best = view.cost(ours)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                network = to_pgmpy(view, state_names=False)
            row: dict[str, Any] = {
                "sdcs": sdcs,
                "joint_target": size,
                "joint": _joint(view),
                "robot_paths": view.variables["robot_path"].size,
            }
            mine = []
            for short, method in _ROUTES.items():
                ms_ours, ms, ratio, _, found = _paired(
                    lambda view=view: state_costs(view).argmin(),
                    lambda network=network, method=method: solve_network(network, method),
                    3 * repeats,
                )
                answer = {v: found.get(v, 0) for v in view.variables}
                mine.append(ms_ours)
                row[f"{short}_ms"], row[f"{short}_ratio"] = ms, ratio
                row[f"same_optimum_{short}"] = abs(view.cost(answer) - best) <= 1e-9
            row["ours_ms"] = min(mine)
            rows.append(row)
    return rows


def pgmpy_target(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """The target at the largest joint size measured: ≥ 50x both routes, same optimum.

    Examples
    --------
    >>> rows = [{"joint_target": 10**6, "bp_ratio": 300.0, "ve_ratio": 60.0,
    ...          "same_optimum_bp": True, "same_optimum_ve": True}]
    >>> t = pgmpy_target(rows)
    >>> t["met"], t["joint"], t["bp_min"], t["ve_min"]
    (True, 1000000, 300.0, 60.0)
    >>> pgmpy_target([])["met"] is None
    True
    """
    out: dict[str, Any] = {"target": PGMPY_RATIO_TARGET, "joint": max(JOINT_SIZES)}
    largest = [r for r in rows if r["joint_target"] == max(JOINT_SIZES)]
    if not largest:
        out["met"] = None
        return out
    same = all(r[f"same_optimum_{s}"] for r in largest for s in _ROUTES)
    for short in _ROUTES:
        out[f"{short}_min"] = min(r[f"{short}_ratio"] for r in largest)
    out["same_optimum"] = same
    out["met"] = same and all(out[f"{s}_min"] >= PGMPY_RATIO_TARGET for s in _ROUTES)
    return out


def format_pgmpy(rows: list[dict[str, Any]], target: dict[str, Any] | None) -> list[str]:
    """The comparison as text lines: a table, then the target's verdict.

    Examples
    --------
    >>> rows = [{"sdcs": 3, "joint_target": 10**6, "joint": 1000512, "robot_paths": 772,
    ...          "ours_ms": 0.3, "bp_ms": 90.0, "ve_ms": 150.0, "bp_ratio": 300.0,
    ...          "ve_ratio": 500.0, "same_optimum_bp": True, "same_optimum_ve": True}]
    >>> print(format_pgmpy(rows, pgmpy_target(rows))[-1])
      at 10^6 joint: 300x BP, 500x VE, same optimum: MET
    """
    from factorgraph_nl.evaluation.bench_common import _num, _table

    lines = [
        "inference alone against pgmpy, from the same factor tables (median ms; a ratio is the",
        "median of pgmpy / enumerate over pairs of calls made back to back; BP = belief",
        "propagation, VE = variable elimination, pgmpy's two MAP routes)",
    ]
    cells = [
        (
            r["sdcs"],
            f"10^{round(math.log10(r['joint_target']))}",
            r["joint"],
            _num(r["ours_ms"], 3),
            _num(r["bp_ms"], 2),
            _num(r["ve_ms"], 2),
            _num(r["bp_ratio"], 0) + ("" if r["same_optimum_bp"] else " (other optimum)"),
            _num(r["ve_ratio"], 0) + ("" if r["same_optimum_ve"] else " (other optimum)"),
        )
        for r in rows
    ]
    lines += _table(
        ("SDCs", "size", "joint", "enumerate", "pgmpy BP", "pgmpy VE", "BP/enum", "VE/enum"),
        cells,
    )
    if target:
        goal = _num(target.get("target"), 0)
        exponent = round(math.log10(target["joint"]))
        if target.get("met") is None:
            lines.append(f"  >= {goal}x at 10^{exponent} joint assignments: not measured")
        else:
            verdict = "MET" if target["met"] else "NOT MET"
            lines.append(
                f"  at 10^{exponent} joint: {_num(target['bp_min'], 0)}x BP, "
                f"{_num(target['ve_min'], 0)}x VE, same optimum"
                f"{'' if target['same_optimum'] else ' NOT everywhere'}: {verdict}"
            )
    return lines


def plot_pgmpy(ax: Any, rows: list[dict[str, Any]]) -> None:
    """Inference time against joint size, ours and pgmpy's two routes, on ``ax``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> plot_pgmpy(ax, [{"sdcs": 3, "joint": 1000, "ours_ms": 0.1, "bp_ms": 10.0,
    ...     "ve_ms": 1.0, "bp_ratio": 100.0, "ve_ratio": 10.0}])
    >>> len(ax.lines)
    3
    >>> plt.close(fig)
    """
    styles = {1: "o", 2: "s", 3: "^"}
    series = (
        ("ours_ms", "enumerate", "tab:green", "-"),
        ("bp_ms", "pgmpy belief propagation", "tab:red", "--"),
        ("ve_ms", "pgmpy variable elimination", "tab:purple", ":"),
    )
    for sdcs in sorted({r["sdcs"] for r in rows}):
        mine = sorted((r for r in rows if r["sdcs"] == sdcs), key=lambda r: r["joint"])
        for key, label, colour, line in series:
            ax.plot(
                [r["joint"] for r in mine],
                [r[key] for r in mine],
                styles.get(sdcs, "o") + line,
                color=colour,
                label=f"{label}, {sdcs} SDC",
            )
    largest = [r for r in rows if r["joint"] == max((r["joint"] for r in rows), default=0)]
    for r in largest:
        ax.annotate(
            f"{r['bp_ratio']:.0f}x / {r['ve_ratio']:.0f}x",
            (r["joint"], r["ours_ms"]),
            textcoords="offset points",
            xytext=(-10, 10),
            ha="right",
            fontsize=8,
        )
    ax.set(xscale="log", yscale="log", xlabel="joint assignments", ylabel="inference ms")
    times = [r[key] for r in rows for key, *_ in series if r[key] > 0]
    if times:  # room below the lines for the legend
        ax.set_ylim(min(times) / 60, max(times) * 2)
        ax.legend(fontsize=7, ncol=2, loc="lower right")
    ax.set_title("inference alone vs pgmpy (BP / VE ratio at the largest)")
