"""Someone the robot was told of but has not seen: it waits for them, then gives up.

With perception on, "meet Bob in the kitchen" may come before Bob is in view. The phrase
then matches nobody; the controller drives to the kitchen and re-plans until Bob is seen
(control/unseen_people.py), and fails, naming him, after its patience.
"""

from __future__ import annotations

from factorgraph_nl.control import Controller
from factorgraph_nl.control.controller_config import ControllerConfig
from factorgraph_nl.control.observations import Observation
from factorgraph_nl.testing import corridor_world, sdc
from factorgraph_nl.world.path_config import CandidateConfig

CONFIG = ControllerConfig(candidates=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8))
MEET_IN_KITCHEN = [sdc("meet", None, "bob"), sdc(None, "in", "the kitchen")]


def _controller(known=("bob",)):
    return Controller(MEET_IN_KITCHEN, corridor_world(), CONFIG, dt=0.5, known_people=known)


def test_an_unseen_person_the_robot_was_told_of_is_waited_for_at_the_place():
    controller = _controller()
    action = controller.tick(Observation(0.0, (2.0, 1.0)))  # nobody in view
    assert controller.outcome is None
    assert action is not None and action.route[-1][0] > 16.0  # on its way to the kitchen


def test_once_seen_they_are_planned_for_as_usual():
    controller = _controller()
    controller.tick(Observation(0.0, (2.0, 1.0)))
    for step in range(1, 4):
        controller.tick(Observation(0.5 * step, (2.0 + 0.6 * step, 1.0), {"bob": (18.0, 1.0)}))
    assert controller.outcome is None
    assert controller.replans and controller.groundings[0]["name"] == "bob"


def test_after_its_patience_the_run_fails_naming_whom_it_never_saw():
    controller = _controller()
    controller._unseen.patience = 2.0
    for step in range(8):
        controller.tick(Observation(0.5 * step, (2.0, 1.0)))
        if controller.outcome is not None:
            break
    assert controller.outcome.status == "failed"
    assert "never saw 'bob'" in controller.outcome.reason


def test_without_anyone_told_of_an_unmatched_phrase_fails_at_once():
    controller = _controller(known=())
    controller.tick(Observation(0.0, (2.0, 1.0)))
    assert controller.outcome is not None and controller.outcome.status == "failed"
    assert "matches 'bob'" in controller.outcome.reason
