"""The verb families for the everyday verbs: wait, stop, return."""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.registry import lookup


def _line(*xs: float) -> np.ndarray:
    return np.array([[[x, 0.0] for x in xs]])


def test_stop_and_wait_are_separate_families() -> None:
    assert lookup("verb", "stop").name == "stop"
    assert lookup("verb", "halt").name == "stop"
    assert lookup("verb", "stay").name == "wait"


def test_stop_prefers_standing_still_over_rolling_on() -> None:
    stop = lookup("verb", "stop")
    still, rolling = (
        stop(_line(0, 0, 0.1), None, history_steps=1),
        stop(_line(0, 1, 2), None, history_steps=1),
    )
    assert still[0] > -0.2 and rolling[0] < -5


def test_bare_return_wants_the_trip_out_and_back() -> None:
    back = lookup("verb", "come back")
    assert back.name == "return"
    trip = back(_line(0, 3, 0.3), None, history_steps=1)[0]
    stayed = back(_line(0, 0, 0), None, history_steps=1)[0]
    gone = back(_line(0, 3, 6), None, history_steps=1)[0]
    assert trip > -0.5 and stayed < -3 and gone < -5


def test_return_to_a_place_is_a_going_and_to_a_person_ends_by_them() -> None:
    back = lookup("verb", "return")
    place = np.broadcast_to(np.array([9.0, 0.0]), (1, 3, 2))  # a centroid: never moves
    assert back(_line(0, 3, 6), place, history_steps=1)[0] > -0.1
    person = np.array([[[9.0, 0.0], [8.5, 0.0], [8.0, 0.0]]])
    assert back(_line(0, 4, 7.6), person, history_steps=1)[0] > -0.5
    assert back(_line(0, 1, 2), person, history_steps=1)[0] < -5
