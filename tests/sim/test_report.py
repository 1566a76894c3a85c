"""What a user reads about a run: one numbering from 1, no word of success on a failure."""

from __future__ import annotations

from types import SimpleNamespace as S

import numpy as np

from factorgraph_nl.sim.judge import Motion, judge
from factorgraph_nl.sim.regions import Region
from factorgraph_nl.sim.report import (
    clause_span,
    failure_point,
    stop_words,
    switch_words,
    verdict_lines,
)

GO = {"figure": "you", "verb": "go", "relation": "to", "landmark": "the kitchen"}
AVOID = {"figure": "you", "verb": "avoid", "relation": None, "landmark": "bob"}


def test_the_stop_never_says_completed_and_numbers_from_one() -> None:
    for status in ("completed", "timeout", "failed"):
        words = stop_words(status, "clause 0 arrived")
        assert "completed" not in words
        assert "SDC 1 arrived" in words and "clause 0" not in words


def test_an_avoid_standing_order_is_not_reported_arrived() -> None:
    line = switch_words(S(t=2.0, sdc=0, reason="arrived"), [AVOID, GO])
    assert "arrived" not in line and "standing order" in line and "SDC 1" in line
    assert "(arrived)" in switch_words(S(t=9.0, sdc=1, reason="arrived"), [AVOID, GO])


def test_a_follow_with_its_destination_is_one_clause() -> None:
    follow = {"verb": "follow", "relation": None, "landmark": "the nurse"}
    to = {"verb": None, "relation": "to", "landmark": "the kitchen"}
    assert clause_span([GO, follow, to], 2) == [1, 2]
    assert clause_span([GO, follow, to], 0) == [0]


def _failed_go():
    # The robot stops 4 m short of the kitchen disc: "go to the kitchen" is not obeyed.
    kitchen = Region.disc("kitchen", (10.0, 0.0), 1.0)
    t = np.arange(6.0)
    robot = np.stack([np.minimum(t, 5.0), 0 * t], axis=1)
    return t, judge(Motion(t, robot), [GO], {"kitchen": kitchen})


def test_a_failed_verdict_reads_as_failure_numbered_from_one() -> None:
    t, verdict = _failed_go()
    assert verdict.ok is False
    lines = verdict_lines(verdict, list(t))
    assert lines[0] == "verdict: NOT OBEYED"
    assert lines[1].strip().startswith("SDC 1 go to 'the kitchen': not obeyed")


def test_the_failure_is_placed_at_a_step_of_the_run() -> None:
    t, verdict = _failed_go()
    step, words = failure_point(verdict, list(t))
    assert 0 <= step < len(t) and words.startswith("SDC 1 go to 'the kitchen'")
    contact = S(person="bob", distance=0.2, step=3, t=3.0)
    touched = S(ok=False, clauses=verdict.clauses, contact=contact)
    assert failure_point(touched, list(t)) == (3, "touched bob (0.20 m)")
    assert failure_point(S(ok=True, clauses=()), list(t)) is None
