"""Through a place means across it: in on one side, out on another.

The judge (sim/rules.py ``_through``) asks that the robot leaves at least half the place's
narrower side from where it came in; the planner's factor (models/relations/route.py) asks
0.6 of it, and the controller does not end a through clause while the robot is inside.
"""

from __future__ import annotations

import re

from factorgraph_nl.sim.run import run_scenario
from factorgraph_nl.sim.scenario import builtin_scenario_path, load_scenario


def test_walking_through_the_kitchen_crosses_it():
    scenario = load_scenario(builtin_scenario_path("willow_go"))
    result = run_scenario(scenario, "Walk through the kitchen.")
    assert result.verdict.ok, result.verdict.summary
    across = re.search(
        r"left it ([0-9.]+) m from where it came in", result.verdict.clauses[0].reason
    )
    assert across is not None and float(across.group(1)) >= 3.0  # the kitchen is 5.9 m wide
