"""The judge on clauses with conditions: a gated clause must not start before its condition
holds; an 'until' clause lasts until its event; a condition that never holds fails."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.sim.judge import Motion, judge
from factorgraph_nl.sim.judge_rules import lookup_rule
from factorgraph_nl.sim.regions import Region

PLACES = {
    "lobby": Region.disc("lobby", (0.0, 0.0), 1.5),
    "kitchen": Region.disc("kitchen", (20.0, 0.0), 2.0),
}
UNTIL_TOM = {"kind": "until", "sdc": {"figure": "tom", "verb": "arrive"}}
WHEN_TOM = {"kind": "when", "sdc": {"figure": "tom", "verb": "arrive"}}
WHEN_TOM_IN_LOBBY = {
    "kind": "when",
    "sdc": {"figure": "tom", "verb": "arrive", "relation": "at", "landmark": "the lobby"},
}


def _tom(t):
    # Tom walks from the west (x=-15) into the lobby (x=-1) between t=10 and t=24 s, stays.
    x = np.clip(-15.0 + np.maximum(t - 10.0, 0.0), -15.0, -1.0)
    return np.stack([x, 0.5 + 0 * t], axis=1)


def _robot(t, leave_at):
    # In the lobby until `leave_at`, then 1 m/s to the kitchen.
    x = np.clip(t - leave_at, 0.0, 20.0)
    return np.stack([x, 0 * t], axis=1)


def _wait_then_go(condition):
    return [
        {"verb": "wait", "relation": "in", "landmark": "the lobby", "condition": condition},
        {"verb": "go", "relation": "to", "landmark": "the kitchen"},
    ]


def test_waiting_until_tom_arrives_then_going_is_obeyed():
    t = np.arange(0.0, 60.0, 0.5)
    motion = Motion(t, _robot(t, leave_at=25.0), {"tom": _tom(t)})
    verdict = judge(motion, _wait_then_go(UNTIL_TOM), PLACES)
    assert verdict.ok, verdict.summary
    # the wait clause ends at the event: Tom within 3 m of the robot
    event = verdict.clauses[0].satisfied_step
    assert np.linalg.norm(_tom(t)[event] - _robot(t, 25.0)[event]) <= 3.0
    assert np.linalg.norm(_tom(t)[event - 1] - _robot(t, 25.0)[event - 1]) > 3.0


def test_leaving_before_tom_arrives_is_not_obeyed():
    t = np.arange(0.0, 60.0, 0.5)
    motion = Motion(t, _robot(t, leave_at=5.0), {"tom": _tom(t)})
    verdict = judge(motion, _wait_then_go(UNTIL_TOM), PLACES)
    assert verdict.ok is False
    assert verdict.clauses[0].ok is False


def test_a_gated_clause_that_starts_early_fails_with_the_reason():
    t = np.arange(0.0, 60.0, 0.5)
    go = [
        {"verb": "go", "relation": "to", "landmark": "the kitchen", "condition": WHEN_TOM_IN_LOBBY}
    ]
    early = judge(Motion(t, _robot(t, leave_at=5.0), {"tom": _tom(t)}), go, PLACES)
    assert early.ok is False
    assert "started before its condition held" in early.clauses[0].reason
    late = judge(Motion(t, _robot(t, leave_at=24.0), {"tom": _tom(t)}), go, PLACES)
    assert late.ok, late.summary


def test_a_condition_that_never_holds_fails_its_clause():
    t = np.arange(0.0, 30.0, 0.5)
    far = np.tile([15.0, 3.0], (len(t), 1))
    go = [{"verb": "go", "relation": "to", "landmark": "the kitchen", "condition": WHEN_TOM}]
    verdict = judge(Motion(t, _robot(t, leave_at=40.0), {"tom": far}), go, PLACES)
    assert verdict.ok is False and "never held" in verdict.clauses[0].reason


def test_before_asks_for_the_clause_to_be_done_first():
    t = np.arange(0.0, 60.0, 0.5)
    before = {"kind": "before", "sdc": {"figure": "tom", "verb": "arrive"}}
    go = [{"verb": "go", "relation": "to", "landmark": "the kitchen", "condition": before}]
    # Tom arrives (within 3 m of the robot) at about t=22 s
    late = judge(Motion(t, _robot(t, leave_at=25.0), {"tom": _tom(t)}), go, PLACES)
    assert late.ok is False
    early = judge(Motion(t, _robot(t, leave_at=0.0), {"tom": _tom(t)}), go, PLACES)
    assert early.ok, early.summary


def test_the_gate_is_a_registered_judge_rule():
    rule = lookup_rule("condition gate")
    assert rule is not None and rule.function.__name__ == "condition_gate"


def test_a_followed_person_who_stops_ends_an_until_clause():
    t = np.arange(0.0, 40.0, 0.5)
    maria = np.stack([np.clip(t, 0.0, 15.0) + 3.0, 0 * t], axis=1)  # walks 15 m, stops at 15 s
    robot = np.stack([np.clip(t, 0.0, 15.0) + 1.5, 0 * t], axis=1)
    robot[t > 20] = robot[t > 20] - np.clip(t[t > 20, None] - 20.0, 0.0, 16.5) * [1.0, 0.0]
    sdcs = [
        {
            "verb": "follow",
            "relation": None,
            "landmark": "maria",
            "condition": {"kind": "until", "sdc": {"figure": "she", "verb": "stop"}},
        },
        {"verb": "return", "relation": None, "landmark": None},
    ]
    verdict = judge(Motion(t, robot, {"maria": maria}), sdcs, {})
    assert verdict.ok, verdict.summary
    stop_step = verdict.clauses[0].satisfied_step
    assert 15.0 <= t[stop_step] <= 17.0  # a second of standing still after she stops
