"""fgnl bench: the targets' verdicts and the pgmpy columns (no timing assertions)."""

from __future__ import annotations

import pytest

from factorgraph_nl.evaluation.bench import PGMPY_MAX_JOINT, TARGETS, _pgmpy_columns, targets
from factorgraph_nl.evaluation.bench_report import format_report
from factorgraph_nl.testing import example_graph


def _row(sdcs, pairs, whole, infer, call, same=True, enum_ms=5.0):
    return {
        "sdcs": sdcs,
        "pairs": pairs,
        "enumerate_ms": enum_ms,
        "enumerate_search_ms": 0.1,
        "pgmpy_ms": whole * enum_ms,
        "pgmpy_over_enumerate": whole,
        "pgmpy_search_over_enumerate_search": infer,
        "pgmpy_map_over_enumerate_search": call,
        "same_optimum_pgmpy": same,
    }


def test_targets_say_in_which_sense_the_pgmpy_ratio_holds() -> None:
    rows = [_row(1, 999, 1.2, 8.0, 4.0), _row(3, 9018, 1.5, 60.0, 80.0, enum_ms=50.0)]
    t = targets(rows, {"plan_ms": 120.0})
    assert t["pgmpy_over_enumerate_target"] == TARGETS["pgmpy_ratio"] == 50.0
    assert (t["pgmpy_over_enumerate_min"], t["pgmpy_over_enumerate_max"]) == (1.2, 1.5)
    assert t["pgmpy_whole_replan_met"] is False and t["pgmpy_whole_replan_met_at"] == []
    assert t["pgmpy_inference_met"] is False  # not on every instance
    assert t["pgmpy_inference_met_at"] == [[3, 9018]]
    assert t["pgmpy_map_call_met_at"] == [[3, 9018]]
    assert t["enumerate_1000_pairs_ms"] == 5.0 and t["enumerate_1000_pairs_met"] is True
    assert t["max_product_horizon_30_met"] is False
    assert t["pgmpy_same_optimum_everywhere"] is True


def test_a_ratio_without_the_same_optimum_counts_for_nothing() -> None:
    rows = [_row(1, 999, 90.0, 90.0, 90.0, same=False), _row(2, 999, 2.0, 9.0, 5.0)]
    t = targets(rows, {})
    assert t["pgmpy_same_optimum_everywhere"] is False
    assert t["pgmpy_over_enumerate_max"] == 2.0
    assert t["pgmpy_whole_replan_met_at"] == []
    assert t["max_product_horizon_30_met"] is None


def test_report_prints_the_verdicts_and_both_ratios() -> None:
    rows = [_row(1, 999, 1.2, 8.0, 4.0), _row(3, 9018, 1.5, 60.0, 80.0)]
    result = {
        "latency": rows,
        "deep": [],
        "max_product_horizon_30": {},
        "features": {},
        "targets": targets(rows, {"plan_ms": 40.0}),
        "environment": {"repeats": 5},
    }
    text = format_report(result)
    assert "whole re-plan: 1.2x to 1.5x: NOT MET" in text
    assert "inference only: 8.0x to 60.0x: NOT MET (>= 50x at 3 SDC/9018)" in text
    assert "max_product over 30 pathlets <= 100 ms: 40.0 ms: MET" in text
    assert "median of 5 timed run(s)" in text


def test_pgmpy_columns_on_a_small_graph_reach_enumerations_optimum() -> None:
    from factorgraph_nl.inference.enumerate import Enumerate

    graph = example_graph()
    base = graph.with_candidates(robot=graph.paths("robot_path"))
    cached = base.with_candidates(robot=base.paths("robot_path"))
    cached.tables()
    plan = Enumerate().plan(cached)
    row = {"enumerate_cost": plan.cost, "enumerate_ms": 1.0, "enumerate_search_ms": 0.1}
    out = _pgmpy_columns(base, cached, row, repeats=1)
    assert out["same_optimum_pgmpy"] is True
    assert out["pgmpy_cost"] == pytest.approx(plan.cost, abs=1e-9)
    assert out["pgmpy_method"] in ("belief_propagation", "variable_elimination")
    for key in ("pgmpy_ms", "pgmpy_search_ms", "pgmpy_export_ms", "pgmpy_map_ms"):
        assert out[key] > 0
    # Ratios come from alternating pairs of calls, not from the row's own medians.
    for key in ("pgmpy_over_enumerate", "pgmpy_search_over_enumerate_search"):
        assert out[key] > 0
    assert out["enumerate_paired_ms"] > 0 and out["enumerate_search_paired_ms"] > 0
    assert out["pgmpy_joint"] <= PGMPY_MAX_JOINT


def test_the_registered_backends_route_is_a_sense_of_its_own() -> None:
    # belief propagation is what the registered pgmpy backend runs (docs/inference.md)
    rows = [
        {**_row(1, 999, 1.2, 8.0, 4.0), "pgmpy_bp_over_enumerate_search": 20.0},
        {**_row(2, 999, 1.3, 9.0, 5.0), "pgmpy_bp_over_enumerate_search": 70.0},
    ]
    t = targets(rows, {})
    assert t["pgmpy_registered_backend_met"] is False
    assert t["pgmpy_registered_backend_met_at"] == [[2, 999]]
    assert (t["pgmpy_bp_over_enumerate_search_min"], t["pgmpy_bp_over_enumerate_search_max"]) == (
        20.0,
        70.0,
    )
