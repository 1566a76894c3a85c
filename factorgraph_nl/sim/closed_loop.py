"""The simulator drives the controller: observe, tick, step, until the run is over.

The controller (:class:`~factorgraph_nl.control.controller.Controller`) knows no
simulator: each step it gets what the robot observes and says what to drive. This loop is
its simulated robot; a ROS node is the same loop on a real one.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

__all__ = ["run_closed_loop"]


def run_closed_loop(
    controller: Any, sim: Any, progress: Callable[[float], None] | None = None
) -> Any:
    """Step ``sim`` under ``controller`` until every clause is done, ``max_time``, or a failure.

    ``progress`` is called with the simulated time after every step. Returns the
    controller's :class:`~factorgraph_nl.control.controller_config.Outcome`.

    Examples
    --------
    A 2 s limit stops the robot well short of the kitchen; a command without clauses
    fails at once.

    >>> from factorgraph_nl.control import Controller, ControllerConfig
    >>> from factorgraph_nl.sim.robot import Robot
    >>> from factorgraph_nl.sim.simulation import Simulation
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> from factorgraph_nl.world.path_config import CandidateConfig
    >>> world = corridor_world()
    >>> sim = Simulation(Robot((2.0, 1.0), world.roadmap.is_free), dt=0.5, max_time=2)
    >>> config = ControllerConfig(candidates=CandidateConfig(depth=2, max_paths=20,
    ...                           horizon_seconds=8))
    >>> times = []
    >>> controller = Controller([sdc("go", "to", "kitchen")], world, config, dt=sim.dt)
    >>> run_closed_loop(controller, sim, times.append)
    Outcome(status='timeout', reason='clause 0 not done at max_time')
    >>> times, bool(sim.robot.xy[0] > 2.0)
    ([0.5, 1.0, 1.5, 2.0, 2.0], True)
    >>> run_closed_loop(Controller([], world, config, dt=sim.dt), sim)
    Outcome(status='failed', reason='the command has no clauses')
    """
    while controller.outcome is None:
        action = controller.tick(sim.observe(), time_up=sim.timed_out)
        if action is not None:
            sim.step(
                robot_route=action.route, active_sdc=action.active_sdc, plan_cost=action.plan_cost
            )
        if progress is not None and controller.sdcs:
            progress(sim.time)
    return controller.outcome
