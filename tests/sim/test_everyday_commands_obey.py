"""The everyday commands quoted in the commands issue obey, each in a scenario that suits it.

Refusals before the run (typos, a turn at a place the map does not have, unplannable
verbs) are tested at the command line in tests/test_cli_everyday.py. Each scenario here is
written so that a person watching could see the command carried out: the person to follow
starts ahead of the robot, the person waited for comes to the place.
"""

from __future__ import annotations

import pytest

from factorgraph_nl.sim.run import run_scenario
from factorgraph_nl.sim.scenario import builtin_scenario_path, load_scenario

_WILLOW = "schema: factorgraph_nl/scenario@1\nmap: willow\nseed: 0\n"
SCENARIOS = {
    "wait_person": _WILLOW + "robot: {at: kitchen}\nlimits: {max_time: 150}\npeople:\n"
    "  - name: person\n    at: cubicles\n"
    "    behavior: {kind: walk_to, goal: elevators, speed: 0.8, delay: 5}\n",
    "her_ahead": _WILLOW + "robot: {at: lobby}\nlimits: {max_time: 200}\npeople:\n"
    "  - name: person\n    at: kitchen\n"
    "    behavior: {kind: walk_to, goal: conference room, speed: 0.8, delay: 8}\n",
    "alice_later": _WILLOW + "robot: {at: lounge}\nlimits: {max_time: 240}\npeople:\n"
    "  - name: alice\n    at: cubicles\n"
    "    behavior: {kind: walk_to, goal: kitchen, speed: 0.8, delay: 40}\n",
    "bob_to_lounge": _WILLOW + "robot: {at: kitchen}\nlimits: {max_time: 200}\npeople:\n"
    "  - name: bob\n    at: cubicles\n"
    "    behavior: {kind: walk_to, goal: lounge, speed: 0.8, delay: 0}\n",
    "two_described": _WILLOW + "robot: {at: kitchen}\nlimits: {max_time: 200}\npeople:\n"
    "  - name: ann\n    description: woman in the red shirt\n    at: lobby\n"
    "    behavior: {kind: walk_to, goal: lounge, speed: 0.8, delay: 8}\n"
    "  - name: carl\n    description: man with the cart\n    at: cubicles\n"
    "    behavior: {kind: walk_to, goal: copy room, speed: 0.8, delay: 8}\n",
}
COMMANDS = [
    ("aws_go", "Go to the bathroom and then the study."),
    ("aws_go", "Go to the bathroom, then to the study, and then come back to the kitchen."),
    ("willow_go", "Go to the copy room and then return."),
    ("willow_go", "go 2 the kitchen"),
    ("willow_go", "Go to the kitchen and then come back."),
    ("willow_go", "Get away from the elevators."),
    ("willow_go", "Turn left at corridor."),
    ("willow_go", "Go to the “kitchen”."),
    ("willow_default", "Follow her."),
    ("wait_person", "Wait for the person at the elevators."),
    ("her_ahead", "follow her into the conference room"),
    ("alice_later", "Go to the kitchen and wait there for Alice"),
    ("bob_to_lounge", "Go meet Bob in the lounge."),
    ("two_described", "Please follow the woman in the red shirt."),
]


def _scenario(name: str, tmp_path):
    if name not in SCENARIOS:
        return load_scenario(builtin_scenario_path(name))
    path = tmp_path / f"{name}.yaml"
    path.write_text(SCENARIOS[name] + 'command: "-"\n')
    return load_scenario(path)


@pytest.mark.parametrize(("scenario", "command"), COMMANDS, ids=[c for _, c in COMMANDS])
def test_the_issue_s_command_obeys(scenario, command, tmp_path):
    result = run_scenario(_scenario(scenario, tmp_path), command)
    assert result.verdict.ok, result.verdict.summary
