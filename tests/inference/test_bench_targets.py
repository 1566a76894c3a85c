"""fgnl bench: the targets' verdicts and the pgmpy comparison (no timing assertions)."""

from __future__ import annotations

from factorgraph_nl.evaluation.bench import TARGETS, targets
from factorgraph_nl.evaluation.bench_pgmpy import JOINT_SIZES, pgmpy_inference, pgmpy_target
from factorgraph_nl.evaluation.bench_report import format_report
from factorgraph_nl.testing import example_graph


def _pgmpy_row(sdcs, size, bp, ve, same_bp=True, same_ve=True):
    return {
        "sdcs": sdcs,
        "joint_target": size,
        "joint": size + 7,
        "robot_paths": 10,
        "ours_ms": 0.2,
        "bp_ms": 0.2 * bp,
        "ve_ms": 0.2 * ve,
        "bp_ratio": bp,
        "ve_ratio": ve,
        "same_optimum_bp": same_bp,
        "same_optimum_ve": same_ve,
    }


def test_the_pgmpy_target_is_both_routes_at_a_million_joint_assignments() -> None:
    assert max(JOINT_SIZES) == 10**6 and min(JOINT_SIZES) == 10**3
    small = _pgmpy_row(2, 10**3, 20.0, 6.0)  # below the target, but not at 10^6
    rows = [small, _pgmpy_row(3, 10**6, 300.0, 60.0)]
    t = pgmpy_target(rows)
    assert t["met"] is True and (t["bp_min"], t["ve_min"]) == (300.0, 60.0)
    assert t["target"] == TARGETS["pgmpy_ratio"] == 50.0
    assert pgmpy_target([small, _pgmpy_row(3, 10**6, 300.0, 40.0)])["met"] is False
    assert pgmpy_target([small])["met"] is None


def test_a_ratio_without_the_same_optimum_counts_for_nothing() -> None:
    t = pgmpy_target([_pgmpy_row(3, 10**6, 300.0, 400.0, same_ve=False)])
    assert t["met"] is False and t["same_optimum"] is False


def test_latency_targets() -> None:
    rows = [
        {"sdcs": 1, "pairs": 999, "enumerate_ms": 5.0, "enumerate_search_ms": 0.1},
        {"sdcs": 3, "pairs": 1003, "enumerate_ms": 25.0, "enumerate_search_ms": 0.2},
    ]
    t = targets(rows, {"plan_ms": 120.0})
    assert t["enumerate_1000_pairs_ms"] == 25.0 and t["enumerate_1000_pairs_met"] is False
    assert t["max_product_horizon_30_met"] is False
    assert targets(rows, {})["max_product_horizon_30_met"] is None


def test_report_prints_the_verdicts_and_no_issue_numbers() -> None:
    pgmpy = [_pgmpy_row(2, 10**3, 20.0, 6.0), _pgmpy_row(3, 10**6, 300.0, 60.0)]
    rows = [{"sdcs": 1, "pairs": 999, "enumerate_ms": 5.0, "enumerate_search_ms": 0.1}]
    result = {
        "latency": rows,
        "pgmpy": pgmpy,
        "deep": [],
        "max_product_horizon_30": {},
        "features": {},
        "targets": targets(rows, {"plan_ms": 40.0}, pgmpy),
        "environment": {"repeats": 5},
    }
    text = format_report(result)
    assert (
        "inference >= 50x pgmpy at 10^6 joint assignments, same optimum: 300x BP, 60x VE: MET"
        in text
    )
    assert "max_product over 30 pathlets <= 100 ms: 40.0 ms: MET" in text
    assert "10^6" in text and "median of 5 timed run(s)" in text
    assert "issue" not in text.lower() and "#" not in text


def test_pgmpy_on_a_small_graph_reaches_enumerations_optimum() -> None:
    rows = pgmpy_inference({1: example_graph()}, 1, sizes=(50, 10**9))
    assert [r["joint_target"] for r in rows] == [50]  # 10^9 is beyond its candidates
    (row,) = rows
    assert row["same_optimum_bp"] is True and row["same_optimum_ve"] is True
    assert 50 / 1.5 <= row["joint"] <= 50 * 1.5
    for key in ("ours_ms", "bp_ms", "ve_ms", "bp_ratio", "ve_ratio"):
        assert row[key] > 0


def test_report_shows_the_closed_loop_percentiles_per_corpus() -> None:
    from factorgraph_nl.evaluation.latency import latency_summary

    row = {**latency_summary([0.01] * 9 + [0.3]), "runs": 2, "obeyed": 2, "fallback_replans": 0}
    result = {
        "latency": [],
        "deep": [],
        "max_product_horizon_30": {},
        "features": {},
        "targets": {},
        "closed_loop": {"paper": row, "tuw_crowd_20": row},
    }
    lines = format_report(result).splitlines()
    start = lines.index(
        "closed loop: re-plan wall time over whole runs (ms; misses over the deadline)"
    )
    assert lines[start + 2].split() == ["paper", "2", "2", "10", "10.0", "300.0", "300.0",
                                        "300.0", "1", "0"]  # fmt: skip
    assert lines[start + 3].split()[0] == "tuw_crowd_20"
    assert lines[start + 4] == "  deadline 100 ms"
