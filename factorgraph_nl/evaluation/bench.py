"""The inference benchmark behind ``fgnl bench`` (numbers, ratios, scaling, memory).

On the built-in Willow map with the verb models, for 1-, 2- and 3-SDC commands:

- re-plan latency (median ms) of each backend at 100, 1000 and 10,000 candidate path
  pairs (robot paths x person paths). A re-plan starts from fresh evidence: the factor
  tables are computed inside the timed call, as they are at every controller step;
- the same work by :func:`~factorgraph_nl.inference.enumerate.alg1_loop` (Alg. 1 as
  written, one pair at a time) and by pgmpy where it can run, as ratios;
- how latency grows with candidates, with depth (beam depth, max-product horizon) and
  with the number of SDCs; peak memory (tracemalloc) of enumeration;
- max-product exact over a 30-pathlet horizon; the feature extractors' timings.

BLAS is limited to one thread (threadpoolctl) so the numbers are single-core.
"""

from __future__ import annotations

import contextlib
import math
import platform
import statistics
import sys
import time
import tracemalloc
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np

__all__ = [
    "COMMANDS",
    "PAIRS",
    "PGMPY_MAX_JOINT",
    "TARGETS",
    "format_report",
    "load_result",
    "plot",
    "run_benchmark",
    "targets",
    "update_markdown",
]

# The presentation lives in bench_report; re-exported so callers need one module.
from factorgraph_nl.evaluation.bench_report import format_report, plot, update_markdown

#: The benchmark's commands by number of SDCs (as the parser splits them).
COMMANDS = {
    1: "Follow the person.",
    2: "Follow the person to the kitchen.",
    3: "Go to the kitchen, then follow the person, then go to the lounge.",
}
#: Candidate path pairs (robot paths x person paths) per planning step.
PAIRS = (100, 1000, 10_000)


def _single_thread() -> contextlib.AbstractContextManager:
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # pragma: no cover - threadpoolctl ships with scikit-learn
        return contextlib.nullcontext()
    return threadpool_limits(limits=1)


def _median_ms(run: Callable[[], Any], repeats: int, warm: bool = True) -> tuple[float, Any]:
    # One untimed call first (lazy caches, first-touch allocations) unless it is slow.
    if warm:
        run()
    times, result = [], None
    for _ in range(repeats):
        started = time.perf_counter()
        result = run()
        times.append(1000.0 * (time.perf_counter() - started))
    return statistics.median(times), result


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


def _graphs(quick: bool) -> dict[int, Any]:
    from factorgraph_nl.sim.first_step import first_step_graph

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return {k: first_step_graph(text) for k, text in COMMANDS.items() if not quick or k < 3}


def _view(graph: Any, pairs: int) -> Any:
    """A fresh graph (no cached tables) with about ``pairs`` candidate pairs."""
    from factorgraph_nl.inference.enumerate import person_pairs

    robot = graph.paths("robot_path")
    count = max(1, min(len(robot), round(pairs / person_pairs(graph))))
    return graph.with_candidates(robot=robot.select(np.arange(count)))


def _fresh(view: Any) -> Any:
    """The same graph and candidates with no factor table computed yet."""
    return view.with_candidates(robot=view.paths("robot_path"))


def _pairs_of(view: Any) -> int:
    from factorgraph_nl.inference.enumerate import person_pairs

    return view.variables["robot_path"].size * person_pairs(view)


def _log(message: str, progress: bool) -> None:
    if progress:
        print(f"fgnl bench: {message}", file=sys.stderr, flush=True)


def _latencies(graphs, pair_counts, repeats, loop_limit, progress) -> dict[str, Any]:
    """Per command and pair count: re-plan, tables, search; Alg. 1 loop; pgmpy; memory.

    The loop runs at every count up to ``loop_limit`` and, for the 2-SDC command, at the
    largest count too (seconds there; the other commands would add minutes).
    """
    from factorgraph_nl.inference.enumerate import Enumerate, alg1_loop

    rows = []
    for k, graph in graphs.items():
        for pairs in pair_counts:
            _log(f"{k} SDC(s), {pairs} pairs", progress)
            base = _view(graph, pairs)
            row: dict[str, Any] = {"sdcs": k, "pairs": _pairs_of(base), "pairs_target": pairs}
            ms, plan = _median_ms(lambda base=base: Enumerate().plan(_fresh(base)), repeats)
            row["enumerate_ms"], row["enumerate_cost"] = ms, plan.cost
            row["tables_ms"], _ = _median_ms(lambda base=base: _fresh(base).tables(), repeats)
            cached = _fresh(base)
            cached.tables()
            row["enumerate_search_ms"], _ = _median_ms(
                lambda cached=cached: Enumerate().plan(cached), repeats
            )
            if row["pairs"] <= loop_limit or (k == 2 and pairs == max(pair_counts)):
                ms, loop_plan = _median_ms(lambda base=base: alg1_loop(_fresh(base)), 1, warm=False)
                row["alg1_loop_ms"], row["alg1_loop_cost"] = ms, loop_plan.cost
                row["loop_over_enumerate"] = ms / row["enumerate_ms"]
                row["same_optimum_loop"] = abs(loop_plan.cost - plan.cost) <= 1e-9
            row.update(_pgmpy_columns(base, cached, row, repeats))
            tracemalloc.start()
            Enumerate().plan(_fresh(base))
            row["enumerate_peak_mb"] = tracemalloc.get_traced_memory()[1] / 2**20
            tracemalloc.stop()
            rows.append(row)
    return {"rows": rows}


#: Largest joint table (product of all domain sizes) the benchmark hands to pgmpy. The
#: registered backend refuses above 200,000 (see ``PgmpyBP.can_run``); the benchmark goes
#: further because it checks pgmpy's optimum against enumeration's instead.
PGMPY_MAX_JOINT = 5 * 10**6


def _pgmpy_columns(base, cached, row: dict[str, Any], repeats: int) -> dict[str, Any]:
    """pgmpy as its user would run it on the same factor tables, timed three ways.

    Both of pgmpy's MAP routes run (belief propagation, variable elimination) on a network
    built from the tables with integer states (the cheaper export), each answer evaluated
    into the same :class:`~factorgraph_nl.graph.plan.Plan` as enumeration's; the faster route
    that reaches enumeration's optimum is pgmpy's number. Ratios (medians of per-repeat
    ratios, the two calls alternating): the whole re-plan (tables computed in the timed
    call for both), inference only (export + MAP + plan against enumeration's search on
    the same cached tables), and pgmpy's MAP call alone on a network already built
    (against enumeration's whole search).
    """
    from factorgraph_nl.graph.pgmpy_export import to_pgmpy
    from factorgraph_nl.inference.pgmpy import METHODS, PgmpyBP, map_indices, solve_network

    joint = math.prod(v.size for v in cached.variables.values())
    if joint > PGMPY_MAX_JOINT:
        return {
            "pgmpy_refused": f"{joint} joint assignments (the benchmark's limit is "
            f"{PGMPY_MAX_JOINT})"
        }
    out: dict[str, Any] = {"pgmpy_joint": joint}
    accepted = PgmpyBP().can_run(cached)
    if accepted is not True:
        out["pgmpy_backend_refuses"] = accepted
    from factorgraph_nl.inference.enumerate import Enumerate

    timed = {}
    for method in METHODS:
        ms, plan = _median_ms(
            lambda m=method: cached.plan(map_indices(cached, m), backend="pgmpy"), repeats
        )
        same = abs(plan.cost - row["enumerate_cost"]) <= 1e-9
        out[f"pgmpy_{method}_search_ms"] = ms
        out[f"same_optimum_pgmpy_{method}"] = same
        timed[method] = (not same, ms)
    method = min(timed, key=timed.get)
    out["pgmpy_method"] = method
    if out.get("same_optimum_pgmpy_belief_propagation"):
        # The registered backend's route (docs/inference.md): its MAP from the cached tables
        # against enumeration's search, from the two medians.
        out["pgmpy_bp_over_enumerate_search"] = out["pgmpy_belief_propagation_search_ms"] / max(
            row["enumerate_search_ms"], 1e-9
        )

    def replan():
        fresh = _fresh(base)
        return fresh.plan(map_indices(fresh, method), backend="pgmpy")

    # Whole re-plan and inference only, each timed alternately with enumeration's, three
    # times as often as a median elsewhere (a ratio of two noisy times needs more).
    paired = 3 * repeats
    mine, ms, ratio, _, plan = _paired(lambda: Enumerate().plan(_fresh(base)), replan, paired)
    out["pgmpy_ms"], out["pgmpy_cost"], out["pgmpy_over_enumerate"] = ms, plan.cost, ratio
    out["enumerate_paired_ms"] = mine
    out["same_optimum_pgmpy"] = abs(plan.cost - row["enumerate_cost"]) <= 1e-9
    mine, ms, ratio, _, _ = _paired(
        lambda: Enumerate().plan(cached),
        lambda: cached.plan(map_indices(cached, method), backend="pgmpy"),
        paired,
    )
    out["pgmpy_search_ms"], out["pgmpy_search_over_enumerate_search"] = ms, ratio
    out["enumerate_search_paired_ms"] = mine
    out["pgmpy_export_ms"], network = _median_ms(
        lambda: to_pgmpy(cached, state_names=False), repeats
    )
    mine, ms, ratio, _, _ = _paired(
        lambda: Enumerate().plan(cached), lambda: solve_network(network, method), paired
    )
    out["pgmpy_map_ms"], out["pgmpy_map_over_enumerate_search"] = ms, ratio
    return out


def _deep(graphs, repeats, progress) -> dict[str, Any]:
    from factorgraph_nl.inference.beam import BeamSearch
    from factorgraph_nl.inference.enumerate import Enumerate, person_pairs
    from factorgraph_nl.inference.max_product import MaxProduct
    from factorgraph_nl.inference.registry import Budget, collect_stats

    rows = []
    for k, graph in graphs.items():
        _log(f"beam and max_product, {k} SDC(s)", progress)
        base = _view(graph, 1000)
        enum_plan = Enumerate().plan(_fresh(base))
        budget = Budget(max_candidates=_pairs_of(base))
        for depth in (2, 4, 8, 16):
            # A width that lets `depth` levels fit in the budget (about 3 children a path).
            width = max(2, _pairs_of(base) // (3 * person_pairs(base) * depth))
            beam = BeamSearch(width=width, depth=depth)
            with collect_stats() as stats:
                ms, plan = _median_ms(
                    lambda b=beam, base=base, budget=budget: b.plan(_fresh(base), budget=budget),
                    repeats,
                )
            rows.append(
                {
                    "sdcs": k,
                    "backend": "beam",
                    "depth": depth,
                    "width": width,
                    "ms": ms,
                    "cost": plan.cost,
                    "enumerate_cost": enum_plan.cost,
                    "candidates": stats.candidates,
                    "pathlets": len(plan.assignment["robot_path"].split(",")),
                }
            )
        product = MaxProduct()
        if product.can_run(base) is True:
            for horizon in (5, 10, 20, 30):
                solver = MaxProduct(horizon=horizon)
                with collect_stats() as stats:
                    ms, plan = _median_ms(lambda s=solver, base=base: s.plan(_fresh(base)), repeats)
                rows.append(
                    {
                        "sdcs": k,
                        "backend": "max_product",
                        "depth": horizon,
                        "ms": ms,
                        "cost": plan.cost,
                        "enumerate_cost": enum_plan.cost,
                        "candidates": stats.candidates,
                        "pathlets": len(plan.assignment["robot_path"].split(",")),
                    }
                )
    return {"rows": rows}


def _horizon_30(repeats: int, progress: bool) -> dict[str, Any]:
    """Max-sum over 30 pathlets: a horizon long enough that 30 pathlets fit in it."""
    from factorgraph_nl.candidates.breadth_first import CandidateConfig
    from factorgraph_nl.control.graph_building import build_graph
    from factorgraph_nl.inference._chain import decomposable_sdcs, solve_chain
    from factorgraph_nl.inference.max_product import MaxProduct
    from factorgraph_nl.sim.first_step import first_step_graph

    _log("max_product over a 30-pathlet horizon", progress)
    text = "Go to the kitchen, then go to the lounge."
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        small = first_step_graph(text)
        from factorgraph_nl.language import parse_command

        config = CandidateConfig(horizon_seconds=150.0, max_paths=50)
        graph = build_graph(
            parse_command(text), small.world, history=small.evidence.history, candidates=config
        )
    sdcs = decomposable_sdcs(graph)
    chain_ms, chain = _median_ms(lambda: solve_chain(graph, sdcs, horizon=30), repeats)
    solver = MaxProduct(horizon=30)
    total_ms, plan = _median_ms(lambda: solver.plan(_fresh(graph)), repeats)
    return {
        "command": text,
        "horizon_pathlets": len(chain.cost) - 1,
        "chain_states": int(chain.cost[0].size),
        "chain_ms": chain_ms,
        "plan_ms": total_ms,
        "plan_pathlets": len(plan.assignment["robot_path"].split(",")),
        "cost": plan.cost,
    }


#: Issue #6's targets: enumeration of 1000 pairs and max-product over 30 pathlets (ms,
#: at most), and how many times faster than pgmpy (at least, with the same optimum).
TARGETS = {"enumerate_1000_pairs_ms": 20.0, "max_product_horizon_30_ms": 100.0, "pgmpy_ratio": 50.0}


def _extremes(rows: list[dict[str, Any]], key: str) -> tuple[float | None, float | None]:
    values = [r[key] for r in rows if key in r and r.get("same_optimum_pgmpy", True)]
    return (min(values), max(values)) if values else (None, None)


def targets(rows: list[dict[str, Any]], horizon: dict[str, Any]) -> dict[str, Any]:
    """Each target of issue #6 with the measured value and whether it is met.

    The pgmpy ratio is met in a sense when it holds on every instance pgmpy ran with the
    same optimum; ``*_met_at`` lists the instances (SDCs, pairs) where it holds.

    Examples
    --------
    >>> rows = [{"sdcs": 1, "pairs": 999, "enumerate_ms": 5.0, "enumerate_search_ms": 0.1,
    ...          "pgmpy_over_enumerate": 1.5, "pgmpy_search_over_enumerate_search": 60.0,
    ...          "pgmpy_map_over_enumerate_search": 20.0, "same_optimum_pgmpy": True}]
    >>> t = targets(rows, {"plan_ms": 40.0})
    >>> t["enumerate_1000_pairs_met"], t["pgmpy_whole_replan_met"], t["pgmpy_inference_met"]
    (True, False, True)
    """
    at_1000 = [r for r in rows if 500 <= r["pairs"] <= 1500]
    enum_1000 = max((r["enumerate_ms"] for r in at_1000), default=None)
    h30 = horizon.get("plan_ms")
    out: dict[str, Any] = {
        "enumerate_1000_pairs_ms": enum_1000,
        "enumerate_1000_pairs_target_ms": TARGETS["enumerate_1000_pairs_ms"],
        "enumerate_1000_pairs_met": None
        if enum_1000 is None
        else enum_1000 <= TARGETS["enumerate_1000_pairs_ms"],
        "enumerate_1000_pairs_search_ms": max(
            (r["enumerate_search_ms"] for r in at_1000), default=None
        ),
        "max_product_horizon_30_ms": h30,
        "max_product_horizon_30_target_ms": TARGETS["max_product_horizon_30_ms"],
        "max_product_horizon_30_met": None
        if h30 is None
        else h30 <= TARGETS["max_product_horizon_30_ms"],
        "pgmpy_over_enumerate_target": TARGETS["pgmpy_ratio"],
        "pgmpy_same_optimum_everywhere": all(
            r["same_optimum_pgmpy"] for r in rows if "same_optimum_pgmpy" in r
        ),
    }
    senses = {
        "whole_replan": "pgmpy_over_enumerate",
        "inference": "pgmpy_search_over_enumerate_search",
        "map_call": "pgmpy_map_over_enumerate_search",
        "registered_backend": "pgmpy_bp_over_enumerate_search",
    }
    for sense, key in senses.items():
        low, high = _extremes(rows, key)
        out[f"{key}_min"], out[f"{key}_max"] = low, high
        out[f"pgmpy_{sense}_met"] = None if low is None else low >= TARGETS["pgmpy_ratio"]
        out[f"pgmpy_{sense}_met_at"] = [
            [r["sdcs"], r["pairs"]]
            for r in rows
            if r.get(key, 0.0) >= TARGETS["pgmpy_ratio"] and r.get("same_optimum_pgmpy")
        ]
    return out


def run_benchmark(
    *, quick: bool = False, progress: bool = True, repeats: int | None = None
) -> dict[str, Any]:
    """Run the benchmark; every number in one JSON-ready dict.

    ``quick`` uses the 1- and 2-SDC commands at 100 pairs only, three repeats (for tests).

    Examples
    --------
    >>> result = run_benchmark(quick=True, progress=False)  # doctest: +SKIP
    >>> sorted(result)[:3]  # doctest: +SKIP
    ['deep', 'environment', 'features']
    """
    repeats = repeats or (3 if quick else 5)
    started = time.perf_counter()
    with _single_thread(), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import pgmpy.inference  # noqa: F401  (its ~2 s import is not pgmpy's latency)

        _log("loading Willow and building graphs", progress)
        graphs = _graphs(quick)
        pair_counts = (100,) if quick else PAIRS
        latency = _latencies(graphs, pair_counts, repeats, 1000, progress)
        deep = _deep({k: g for k, g in graphs.items() if not quick or k == 2}, repeats, progress)
        horizon = _horizon_30(repeats, progress)
        from factorgraph_nl.models.feature_bench import run_feature_benchmark

        _log("feature extractors", progress)
        features = run_feature_benchmark(
            n_paths=100 if quick else 1000, n_steps=50 if quick else 100, repeats=repeats
        )
    rows = latency["rows"]
    return {
        "schema": "factorgraph_nl/bench@1",
        "quick": quick,
        "environment": {
            "python": platform.python_version(),
            "numpy": np.__version__,
            "machine": platform.machine(),
            "threads": 1,
            "repeats": repeats,
        },
        "latency": rows,
        "deep": deep["rows"],
        "max_product_horizon_30": horizon,
        "features": {key: 1000.0 * value for key, value in features.items()},
        "targets": targets(rows, horizon),
        "seconds": time.perf_counter() - started,
    }


#: Keys every saved benchmark result has (what the report and the plot read).
RESULT_KEYS = ("latency", "deep", "max_product_horizon_30", "features", "targets", "environment")


def load_result(path: str) -> dict[str, Any]:
    """A result that ``fgnl bench --json`` saved, checked, to report or plot it again.

    Examples
    --------
    >>> import json, pathlib, tempfile
    >>> saved = pathlib.Path(tempfile.mkdtemp()) / "bench.json"
    >>> _ = saved.write_text(json.dumps({"schema": "factorgraph_nl/bench@1", "latency": []}))
    >>> load_result(str(saved))
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: the benchmark result misses keys ...
    """
    import json
    from pathlib import Path

    from factorgraph_nl.errors import FgnlError

    fix = "pass a file that fgnl bench --json wrote"
    try:
        result = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise FgnlError("no such benchmark result", value=path, fix=fix) from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise FgnlError(f"cannot read the benchmark result ({err})", value=path, fix=fix) from None
    schema = result.get("schema") if isinstance(result, dict) else None
    if schema != "factorgraph_nl/bench@1":
        raise FgnlError(
            "not a benchmark result of this version",
            value=f"{path} (schema {schema!r})",
            choices=["factorgraph_nl/bench@1"],
            fix=fix,
        )
    missing = [key for key in RESULT_KEYS if key not in result]
    if missing:
        raise FgnlError("the benchmark result misses keys", value=missing, fix=fix)
    return result
