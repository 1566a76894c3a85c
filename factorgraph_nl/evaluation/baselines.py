"""The null robots as rows of the evaluation: one CSV row per (scenario, null robot).

A null robot's row has the planner row's columns
(:data:`~factorgraph_nl.evaluation.columns.COLUMNS`); ``robot`` names it, ``success`` is the
judge's verdict on its run against the gold clauses, and the planner-only columns (re-plans,
parse, demonstrators) are empty.
"""

from __future__ import annotations

import time
from typing import Any

__all__ = ["evaluate_null_entry", "unfair_rows"]


def evaluate_null_entry(
    entry: Any, robot: str, condition: str = "hand", runs_dir: str | None = None
) -> dict[str, Any]:
    """Run null robot ``robot`` on one corpus entry and judge it; a row of the results CSV.

    With ``runs_dir`` the run's trace goes to ``<runs_dir>/<id>.<robot>.json``.

    Examples
    --------
    >>> from factorgraph_nl.evaluation.corpus import load_corpus
    >>> entry = next(e for e in load_corpus() if e.id == "go_copy_room")
    >>> row = evaluate_null_entry(entry, "stay")
    >>> row["robot"], row["success"], row["touched"]
    ('stay', False, False)
    """
    from factorgraph_nl.evaluation.columns import COLUMNS, approach_columns
    from factorgraph_nl.evaluation.detector import auto_world
    from factorgraph_nl.evaluation.null_robots import run_null_robot

    started, cpu_started = time.perf_counter(), time.process_time()
    scenario = entry.load()
    world = scenario.load_world()
    run_world = auto_world(world, scenario.seed) if condition == "auto" else world
    trace, verdict = run_null_robot(robot, scenario, world, entry.expected)
    if runs_dir is not None:
        from pathlib import Path

        from factorgraph_nl.sim.trace import write_trace

        write_trace(Path(runs_dir) / f"{entry.id}.{robot}.json", trace)
    row: dict[str, Any] = {
        "scenario": entry.id,
        "command": scenario.command,
        "category": entry.category,
        "verbs": "+".join(entry.verbs),
        "map": entry.map or scenario.map,
        "condition": condition,
        "backend": "",
        "success": verdict.ok is True,
        "status": trace.status,
        "reason": "",
        "verdict": verdict.summary,
        "sim_time": float(trace.times()[-1]) if trace.steps else 0.0,
        "replans": 0,
        "fallback_replans": 0,
        "replan_mean_seconds": 0.0,
        "objects": len(world.places.objects),
        "detected_objects": len(run_world.places.objects),
        "robot": robot,
        **approach_columns(verdict),
    }
    row["wall_seconds"] = time.perf_counter() - started
    row["cpu_seconds"] = time.process_time() - cpu_started
    return {column: row.get(column) for column in COLUMNS}


def unfair_rows(frame: Any) -> Any:
    """The null-robot rows that passed a scenario they must fail.

    Examples
    --------
    >>> import pandas as pd
    >>> frame = pd.DataFrame({"robot": ["planner", "stay", "chase"], "scenario": "meet_x",
    ...                       "category": "meet",
    ...                       "verbs": "meet", "success": [True, True, True]})
    >>> unfair_rows(frame)["robot"].tolist()
    ['stay']
    >>> unfair_rows(frame[frame["robot"] == "planner"]).empty
    True
    """
    import pandas as pd

    from factorgraph_nl.evaluation.null_robots import must_fail

    nulls = frame[frame["robot"] != "planner"]
    passed = nulls["success"].astype(bool)
    wanted = [
        must_fail(r, str(v).split("+")) for r, v in zip(nulls["robot"], nulls["verbs"], strict=True)
    ]
    return nulls[passed & pd.Series(wanted, index=nulls.index, dtype=bool)]
