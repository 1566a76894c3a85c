"""Every shipped scenario is a fair test: the null robots that misread its command fail it
on its clauses, and the robot and the people start at least 1 m apart.

Covers the four evaluation corpora (hand-written gold clauses) and the developer scenarios
in factorgraph_nl/data/scenarios (gold from the parser: they are in no corpus).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from factorgraph_nl.evaluation.corpus import load_corpus
from factorgraph_nl.evaluation.fairness import fairness_problems, gold_of_command
from factorgraph_nl.evaluation.null_robots import must_fail, run_null_robot
from factorgraph_nl.sim.scenario import Scenario, default_scenario, load_scenario

DATA = Path(__file__).resolve().parents[2] / "factorgraph_nl" / "data"
CORPORA = ("evaluation", "evaluation_beyond", "evaluation_tuw", "evaluation_temporal")
#: Scenarios a null robot still passes (strict xfail: a fixed one fails here until it is
#: taken off). May only shrink; empty since people who cannot get nearer the end of their
#: walk (someone stands on it) count as arrived instead of circling it.
KNOWN_UNFAIR: set[str] = set()


def _corpus_cases():
    for name in CORPORA:
        for entry in load_corpus(DATA / name):
            case = f"{name}:{entry.id}"
            marks = (
                [pytest.mark.xfail(strict=True, reason="a null robot passes (KNOWN_UNFAIR)")]
                if case in KNOWN_UNFAIR
                else []
            )
            yield pytest.param(entry, id=case, marks=marks)


@pytest.mark.parametrize("entry", list(_corpus_cases()))
def test_corpus_scenario_is_fair(entry):
    scenario = entry.load()
    problems = fairness_problems(scenario, scenario.load_world(), entry.expected, entry.verbs)
    assert not problems, "; ".join(problems)


@pytest.mark.parametrize("path", sorted((DATA / "scenarios").glob("*.yaml")), ids=lambda p: p.stem)
def test_developer_scenario_is_fair(path):
    scenario = load_scenario(path)
    gold = gold_of_command(scenario.command)
    verbs = [g["verb"] for g in gold if g["verb"]]
    problems = fairness_problems(scenario, scenario.load_world(), gold, verbs)
    assert not problems, "; ".join(problems)


# -- the test can fail: an unfair scenario is caught -------------------------------------------
def test_a_person_who_never_comes_near_makes_avoid_unfair():
    # "Avoid the person" with the person standing in another room: standing still passes
    scenario = Scenario.from_dict(
        {
            "schema": "factorgraph_nl/scenario@1",
            "map": "willow",
            "command": "Avoid the person.",
            "robot": {"at": "lounge"},
            "people": [{"name": "person", "at": "kitchen", "behavior": {"kind": "stay"}}],
            "limits": {"max_time": 30},
        }
    )
    gold = [{"verb": "avoid", "relation": None, "landmark": "the person"}]
    problems = fairness_problems(scenario, scenario.load_world(), gold, ["avoid"])
    assert any("null robot 'stay' passes" in p for p in problems), problems


def test_starting_on_top_of_each_other_is_unfair():
    scenario = default_scenario("Go to the kitchen.")
    world = scenario.load_world()
    robot_at = np.asarray(scenario.resolve(scenario.robot_at, world), float)
    spec = scenario.people[0]
    from dataclasses import replace

    close = replace(
        scenario, people=(replace(spec, at=(float(robot_at[0]) + 0.5, float(robot_at[1]))),)
    )
    gold = [{"verb": "go", "relation": "to", "landmark": "the kitchen"}]
    problems = fairness_problems(close, world, gold, ["go"])
    assert any("start 0.50 m apart" in p for p in problems), problems


def test_the_lead_robot_fails_following_and_the_straight_one_racing_fails_follow_to_l():
    scenario = default_scenario("Follow the person to the kitchen.")
    world = scenario.load_world()
    gold = [
        {"verb": "follow", "relation": None, "landmark": "the person"},
        {"verb": None, "relation": "to", "landmark": "the kitchen"},
    ]
    assert must_fail("lead", ["follow"]) and must_fail("straight", ["follow"])
    for robot in ("lead", "straight"):
        _, verdict = run_null_robot(robot, scenario, world, gold)
        assert not verdict.clauses[0].ok, (robot, verdict.summary)


def _after_the_man_leaves(delay, at="kitchen"):
    return Scenario.from_dict(
        {
            "schema": "factorgraph_nl/scenario@1",
            "map": "willow",
            "command": "After the man leaves the kitchen, go to the kitchen.",
            "robot": {"at": "lobby"},
            "people": [
                {
                    "name": "man",
                    "at": at,
                    "behavior": {"kind": "walk_to", "goal": "copy room", "delay": delay},
                }
            ],
            "limits": {"max_time": 90},
        }
    )


_AFTER_GOLD = [
    {
        "verb": "go",
        "relation": "to",
        "landmark": "the kitchen",
        "condition": {
            "kind": "after",
            "sdc": {"figure": "the man", "verb": "leave", "landmark": "the kitchen"},
        },
    }
]


def test_the_at_once_robot_must_fail_only_scenarios_with_a_held_back_clause():
    assert must_fail("at once", ["go", "condition"]) and not must_fail("at once", ["go"])
    scenario = _after_the_man_leaves(delay=20)
    _, verdict = run_null_robot("at once", scenario, scenario.load_world(), _AFTER_GOLD)
    assert verdict.clauses[0].ok is False
    assert "started before its condition held" in verdict.clauses[0].reason


def test_a_condition_that_holds_at_once_makes_the_at_once_robot_pass():
    # the man is out of the kitchen from the start: ignoring the condition costs nothing
    scenario = _after_the_man_leaves(delay=0, at="lounge")
    problems = fairness_problems(scenario, scenario.load_world(), _AFTER_GOLD, ["go", "condition"])
    assert any("null robot 'at once' passes" in p for p in problems), problems
