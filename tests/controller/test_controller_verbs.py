"""Per verb, on Willow and on the AWS small house: the closed loop obeys, as judged.

The runs use a smaller candidate budget than ``fgnl run`` so the folder stays fast; the
judge (DESIGN.md §6) decides, never the controller.
"""

from dataclasses import replace
from functools import cache

import numpy as np
import pytest

from factorgraph_nl.controller import CONTROLLER_CANDIDATES, ControllerConfig
from factorgraph_nl.run import run_scenario
from factorgraph_nl.sim.scenario import builtin_scenario_path, load_scenario

FAST = ControllerConfig(
    candidates=replace(
        CONTROLLER_CANDIDATES, max_paths=100, max_person_paths=5, history_seconds=30.0
    )
)

# scenario -> (verb, map); the second map is aws-small-house (its places are hand-labelled)
CASES = {
    "willow_go": ("go", "willow"),
    "willow_default": ("follow", "willow"),
    "willow_meet_me": ("meet", "willow"),
    "willow_avoid_walker": ("avoid", "willow"),
    "willow_bring_visitor": ("bring", "willow"),
    "aws_go": ("go", "aws-small-house"),
    "aws_follow": ("follow", "aws-small-house"),
    "aws_meet": ("meet", "aws-small-house"),
    "aws_avoid": ("avoid", "aws-small-house"),
    "aws_bring": ("bring", "aws-small-house"),
}
# Runs the current (learned) models do not get right; xfail, not strict, so a model that
# fixes them shows up as XPASS. See docs/closed_loop.md, "What fails and why".
KNOWN_MISSES: dict[str, str] = {
    "willow_bring_visitor": "the bring verb does not make the robot fetch a waiting visitor",
    "aws_bring": "the nurse is collected, but 'to the bedroom' stops short of the room",
    "aws_follow": "follows (93%) but 'to the kitchen' settles 1 m outside the small kitchen",
    "willow_default": "follows at 63-67% (< 75%) at this test budget; obeyed at fgnl run's",
}


@cache
def _run(name: str):
    return run_scenario(load_scenario(builtin_scenario_path(name)), config=FAST)


@pytest.mark.parametrize("name", sorted(CASES))
def test_the_command_is_obeyed(name):
    result = _run(name)
    if name in KNOWN_MISSES and not result.obeyed:
        pytest.xfail(KNOWN_MISSES[name])
    verb, map_name = CASES[name]
    assert result.trace.map == map_name
    assert result.trace.sdcs[0]["verb"] == verb
    assert result.outcome.status == "completed", result.outcome.reason
    assert result.verdict.ok, result.verdict.summary


@pytest.mark.parametrize("name", ["willow_go", "aws_avoid"])
def test_every_run_ends_with_a_status_and_follows_the_trace_contract(name):
    result = _run(name)
    trace = result.trace
    assert trace.status in ("completed", "timeout", "failed")
    times = trace.times()
    assert np.allclose(np.diff(times), trace.dt)
    assert trace.steps[-1].t <= result.scenario.limits.max_time + 1e-9
    # the active clause never goes back, and every step after the first carries a plan cost
    active = [s.active_sdc for s in trace.steps]
    assert active == sorted(active)
    assert all(s.plan_cost is not None for s in trace.steps[1:])
