"""The node's adapter to the controller (no ROS needed): commands, observations, routes."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.errors import FgnlError, UnknownNameError
from factorgraph_nl.ros.live import FORGET_AFTER, LiveRun
from factorgraph_nl.world import load_world


@pytest.fixture(scope="module")
def house():
    return load_world("aws-small-house")


def test_a_person_not_on_the_people_topic_is_bad_input_with_the_topic_in_the_fix(house):
    with pytest.raises(UnknownNameError) as caught:
        LiveRun(house, "Follow Bob.", robot=(0.0, 0.0), people={"kim": (2.0, 0.0)})
    text = str(caught.value)
    assert "'bob'" in text and "kim" in text and "people topic" in text and "\n" not in text


def test_an_empty_command_is_bad_input(house):
    with pytest.raises(FgnlError, match="empty command"):
        LiveRun(house, "  ", robot=(0.0, 0.0))


def test_a_person_lost_from_view_is_forgotten_after_two_seconds(house):
    run = LiveRun(house, "Follow the person.", robot=(0.0, 0.0), people={"person": (2.0, 0.0)})
    run.tick((0.0, 0.0), {"person": (2.0, 0.0)})
    steps = round(FORGET_AFTER / run.dt)
    for _ in range(steps):
        run.skip((0.0, 0.0), {})
    track = run.controller.log.person_history("person")
    assert np.allclose(track[-1], (2.0, 0.0))  # still where last seen
    run.skip((0.0, 0.0), {})
    assert np.isnan(run.controller.log.person_history("person")[-1]).all()


def test_each_new_plan_is_flagged_once_and_the_run_ends_with_the_controller(house):
    run = LiveRun(house, "Go to the kitchen.", robot=(0.0, 1.5), max_time=3.0)
    flags = [run.tick((0.0, 1.5), {}).new_plan for _ in range(40)]
    assert flags[0] and sum(flags) <= 4
    assert run.status == "timeout" and "clause 0" in run.reason
    assert run.groundings() == {0: {"kind": "place", "name": "kitchen"}}
