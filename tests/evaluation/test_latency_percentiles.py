"""Re-plan percentiles: printed by `fgnl run`, kept per corpus by `fgnl bench --closed-loop`."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from factorgraph_nl.evaluation.bench_closed_loop import CROWD, closed_loop, crowded_scenario
from factorgraph_nl.evaluation.latency import latency_summary

TINY = Path(__file__).resolve().parent / "tiny_corpus"
DATA = Path(__file__).resolve().parents[2] / "factorgraph_nl" / "data"


def test_percentiles_are_measured_times_and_misses_count_over_the_deadline() -> None:
    seconds = [0.001 * k for k in range(1, 201)]  # 1 .. 200 ms
    s = latency_summary(seconds, deadline_s=0.15)
    assert (s["p50_ms"], s["p95_ms"], s["p99_ms"], s["max_ms"]) == (101.0, 191.0, 199.0, 200.0)
    assert s["deadline_misses"] == 50 and s["replans"] == 200
    assert latency_summary(seconds)["deadline_misses"] == 100  # the 100 ms default


def test_a_crowd_is_seeded_and_nobody_starts_near_anyone() -> None:
    path = DATA / CROWD["corpus"] / CROWD["scenario"]
    crowd = crowded_scenario(path, 20, seed=1)
    assert crowded_scenario(path, 20, seed=1) == crowd
    assert crowded_scenario(path, 20, seed=2) != crowd
    wanderers = [p for p in crowd.people if p.behavior.kind == "wander"]
    assert len(wanderers) == 20 and len(crowd.people) == 21
    starts = np.array([p.at for p in wanderers] + [crowd.robot_at])
    gaps = np.hypot(*(starts[:, None, :] - starts[None, :, :]).transpose(2, 0, 1))
    assert gaps[~np.eye(len(starts), dtype=bool)].min() >= 1.5


def test_closed_loop_summarises_each_corpus_and_the_crowd(monkeypatch) -> None:
    import factorgraph_nl.evaluation.bench_closed_loop as bench

    monkeypatch.setattr(bench, "CORPORA", {"tiny": str(TINY)})
    summary = closed_loop(quick=True, progress=False)
    assert list(summary) == ["tiny", "tuw_crowd_5"]
    tiny = summary["tiny"]
    assert tiny["runs"] == 2 and tiny["replans"] > 10
    assert tiny["p50_ms"] <= tiny["p95_ms"] <= tiny["p99_ms"] <= tiny["max_ms"]
    assert 0 <= tiny["deadline_misses"] <= tiny["replans"]
    assert summary["tuw_crowd_5"]["runs"] == 1 and summary["tuw_crowd_5"]["replans"] > 0


def test_fgnl_run_prints_the_percentiles(capsys) -> None:
    from factorgraph_nl.cli import main

    main(["run", "--scenario", str(TINY / "tiny_go_dining.yaml")])
    out = capsys.readouterr().out
    (line,) = [x for x in out.splitlines() if x.startswith("re-plan p50 ")]
    assert " ms, p95 " in line and " ms, p99 " in line and "over the 100 ms deadline" in line
