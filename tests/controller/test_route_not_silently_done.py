"""A route direction is not done while the robot stands where the clause began.

When no plan finds "the second door on your right" (none ahead), going and staying cost
the same, which the arrived rule would read as done: the run used to end "completed" with
the robot not having moved. It now stalls and, after its re-plan, fails saying so.
"""

from __future__ import annotations

from factorgraph_nl.control import Controller
from factorgraph_nl.control.controller_config import ControllerConfig
from factorgraph_nl.control.observations import Observation
from factorgraph_nl.testing import corridor_world, sdc
from factorgraph_nl.world.path_config import CandidateConfig

CONFIG = ControllerConfig(candidates=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8))


def test_a_door_no_plan_finds_is_never_done_standing_still():
    controller = Controller(
        [sdc("take", "on your right", "the fifth door")], corridor_world(), CONFIG, dt=0.5
    )
    for step in range(400):
        controller.tick(Observation(0.5 * step, (2.0, 1.0)))  # the robot stays where it is
        if controller.outcome is not None:
            break
    assert controller.outcome is not None
    assert controller.outcome.status == "failed" and "stalled" in controller.outcome.reason


def test_down_the_hall_to_a_place_is_a_going_there_not_a_route_direction():
    # As the planner reads it (language.routes.route_steps): the hall leads to the kitchen,
    # so the clause may end however little the robot moved (a perturbed copy of "go down
    # the hall to the elevators" stalled and failed without moving when it was held back).
    going = Controller(
        [sdc("go", "down", "the hall"), sdc(None, "to", "the kitchen")],
        corridor_world(),
        CONFIG,
        dt=0.5,
    )
    going.tick(Observation(0.0, (2.0, 1.0)))
    hall = Controller([sdc("go", "down", "the hall")], corridor_world(), CONFIG, dt=0.5)
    hall.tick(Observation(0.0, (2.0, 1.0)))
    assert not going._route_unbegun() and hall._route_unbegun()
