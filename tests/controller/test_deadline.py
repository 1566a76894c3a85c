"""Re-plan deadlines: recorded per re-plan and in the trace; with anytime, they bound the search."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from factorgraph_nl.control.controller_config import ControllerConfig
from factorgraph_nl.errors import FgnlError
from factorgraph_nl.sim.run import run_scenario
from factorgraph_nl.sim.scenario import load_scenario

TINY = Path(__file__).resolve().parents[1] / "evaluation" / "tiny_corpus" / "tiny_go_dining.yaml"


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(TINY)


def test_every_replan_says_whether_it_met_the_deadline(scenario) -> None:
    generous = run_scenario(scenario, config=replace(ControllerConfig(), deadline=60.0))
    assert generous.replans and all(r.deadline_met is True for r in generous.replans)
    strict = run_scenario(scenario, config=replace(ControllerConfig(), deadline=1e-6))
    assert all(r.deadline_met is False for r in strict.replans)
    # The trace has one record a re-plan, with its time.
    recorded = strict.trace.to_json()["replans"]
    assert [r["t"] for r in recorded] == [round(r.t, 9) for r in strict.replans]
    assert [r["seconds"] for r in recorded] == [r.seconds for r in strict.replans]
    assert {r["deadline_met"] for r in recorded} == {False}
    # Without anytime the deadline changes nothing but the records.
    assert [r.robot_path for r in strict.replans] == [r.robot_path for r in generous.replans]


def test_anytime_hands_the_search_what_is_left_of_the_deadline(scenario, monkeypatch) -> None:
    import factorgraph_nl.control.controller as controller

    budgets = []
    real = controller.solve_or_fallback

    def spy(graph, backend, budget=None):
        budgets.append(budget)
        return real(graph, backend, budget)

    monkeypatch.setattr(controller, "solve_or_fallback", spy)
    run_scenario(scenario, config=replace(ControllerConfig(), deadline=0.5, anytime=True))
    searched = [b for b in budgets if b is not None]
    assert searched, "no search was given a budget"
    assert all(0.05 <= b.max_seconds <= 0.5 for b in searched)
    budgets.clear()
    run_scenario(scenario, config=ControllerConfig())  # the default: no bound on the search
    assert budgets and all(b is None for b in budgets)


@pytest.mark.parametrize("field", ["deadline", "replan_period"])
def test_a_bad_deadline_or_period_is_a_one_line_error(field) -> None:
    with pytest.raises(FgnlError, match=f"{field} must be a positive number of seconds"):
        ControllerConfig(**{field: -1.0})


@pytest.mark.parametrize(
    ("args", "needle"),
    [(["--deadline", "0"], "--deadline must be"), (["--replan-period", "-1"], "--replan-period")],
)
def test_fgnl_run_refuses_a_bad_deadline_or_period(args, needle, capsys) -> None:
    from factorgraph_nl.cli import main

    assert main(["run", "--scenario", str(TINY), *args]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and "fix:" in err and len(err.splitlines()) == 1
