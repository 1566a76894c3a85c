"""Per verb, on Willow and on the AWS small house: the closed loop obeys, as judged.

The runs use ``fgnl run``'s defaults; the judge (docs/judge.md) decides, never the
controller. A known miss is cut to 60 simulated seconds to keep the folder fast.
"""

from functools import cache

import numpy as np
import pytest

from factorgraph_nl.sim.run import run_scenario
from factorgraph_nl.sim.scenario import builtin_scenario_path, load_scenario

# scenario -> (verb, map); the second map is aws-small-house (its places are hand-labelled)
CASES = {
    "willow_go": ("go", "willow"),
    "willow_default": ("follow", "willow"),
    "willow_meet_me": ("meet", "willow"),
    "willow_avoid_walker": ("avoid", "willow"),
    "willow_avoid": ("avoid", "willow"),  # a two-minute chase: dead ends are traps
    "willow_bring_visitor": ("bring", "willow"),
    "aws_go": ("go", "aws-small-house"),
    "aws_follow": ("follow", "aws-small-house"),
    "aws_meet": ("meet", "aws-small-house"),
    "aws_avoid": ("avoid", "aws-small-house"),
    "aws_bring": ("bring", "aws-small-house"),
}
# Runs the default models do not get right (none today); xfail, not strict, so a fix shows up
# as XPASS. See docs/closed_loop.md, "What fails and why".
KNOWN_MISSES: dict[str, str] = {}
#: Shipped scenarios the planner obeyed before the robot kept clear of people and people
#: stepped round it, and no longer does (marked expected failures until fixed; may only
#: shrink): reported in the release note with their reasons.
REGRESSED: dict[str, str] = {
    "willow_avoid": "runs into a dead end and passes the pursuer at 2.49 m on the way out",
}


@cache
def _run(name: str):
    limit = 60.0 if name in KNOWN_MISSES else None
    return run_scenario(load_scenario(builtin_scenario_path(name)), max_time=limit)


@pytest.mark.parametrize("name", sorted(CASES))
def test_the_command_is_obeyed(name):
    result = _run(name)
    if name in KNOWN_MISSES and not result.obeyed:
        pytest.xfail(KNOWN_MISSES[name])
    if name in REGRESSED and not result.obeyed:
        pytest.xfail(REGRESSED[name])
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
