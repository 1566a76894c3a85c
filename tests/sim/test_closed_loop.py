"""The substrate end to end on Willow: shipped scenarios, a scripted controller, trace, judge.

The controller here is a stand-in for the real one (Alg. 2, built elsewhere): every second it
asks the roadmap for a route to where it wants to be. The runs check that the pieces fit:
the scenario's people behave, the robot drives, the trace round-trips, and the judge says
"obeyed" for sensible driving and "not obeyed" for the wrong driving.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from factorgraph_nl.sim.judge import judge
from factorgraph_nl.sim.scenario import builtin_scenario_path, load_scenario
from factorgraph_nl.sim.simulation import Simulation
from factorgraph_nl.sim.trace import Grounding, read_trace, write_trace


def sdc(verb, relation=None, landmark=None):
    return {"figure": "you", "verb": verb, "relation": relation, "landmark": landmark}


@pytest.fixture(scope="module")
def world():
    return load_scenario(builtin_scenario_path("willow_default")).load_world()


def drive(sim: Simulation, world, target, done, max_steps: int = 2400) -> None:
    """Re-plan every second towards ``target(sim)`` until ``done(sim)`` or time runs out."""
    route = None
    while not sim.timed_out and sim.step_count < max_steps and not done(sim):
        if sim.step_count % 10 == 0:
            goal = target(sim)
            route = None if goal is None else world.roadmap.route(sim.robot.xy, goal)
        sim.step(robot_route=route)


def test_follow_the_person_to_the_kitchen(world, tmp_path: Path) -> None:
    scenario = load_scenario(builtin_scenario_path("willow_default"))
    # The shipped start (the north hallway) is on the person's way, in a corridor too narrow
    # to pass the robot; this naive follower (drive where the person is) would block them
    # there for ever. It starts behind them, by the elevators, instead.
    scenario = replace(scenario, robot_at=(25.55, 54.35))
    sim = Simulation.from_scenario(scenario, world)
    person = sim.people["person"]
    kitchen = world.places.place("kitchen")
    floor = world.map.cell_to_world(np.argwhere(world.roadmap.free_mask))
    floor = floor[kitchen.contains(floor)]

    def behind(s):  # walk after the person, a little behind; once they stop, into the kitchen
        if person.done:  # beside them (they stand where they were going)
            return floor[np.argmin(np.abs(np.linalg.norm(floor - person.xy, axis=1) - 1.2))]
        return person.xy if np.linalg.norm(person.xy - s.robot.xy) > 1.2 else None

    drive(sim, world, behind, lambda s: person.done and bool(kitchen.contains(s.robot.xy)))
    sdcs = [sdc("follow", None, "the person"), sdc(None, "to", "the kitchen")]
    trace = sim.to_trace(
        scenario.command,
        sdcs,
        "completed",
        map_name="willow",
        groundings=[Grounding(0, "person", "person"), Grounding(1, "place", "kitchen")],
    )
    out = tmp_path / "follow.json"
    write_trace(out, trace)
    verdict = judge(read_trace(out))  # places from the trace's map
    assert verdict.ok, verdict.summary
    assert world.roadmap.is_free(trace.robot_xy()).all()
    # staying put is not following
    idle = Simulation.from_scenario(scenario, world)
    drive(idle, world, lambda s: None, lambda s: idle.people["person"].done)
    assert not judge(idle.to_trace("", sdcs, "timeout", map_name="willow")).ok


def test_bring_the_visitor_to_the_conference_room(world) -> None:
    scenario = load_scenario(builtin_scenario_path("willow_bring_visitor"))
    sim = Simulation.from_scenario(scenario, world)
    visitor = sim.people["visitor"]
    room = world.places.place("conference room")
    goal = world.roadmap.free_point_in(room)
    drive(
        sim,
        world,
        lambda s: goal if visitor.kind == "follow_robot" else visitor.xy,
        lambda s: bool(room.contains(s.robot.xy)) and bool(room.contains(visitor.xy)),
    )
    assert visitor.kind == "follow_robot"  # it was reached and came along
    sdcs = [sdc("bring", None, "the visitor"), sdc(None, "to", "the conference room")]
    assert judge(sim.to_trace("", sdcs, "completed", map_name="willow"), places=world).ok
    # going to the room alone leaves the visitor behind
    alone = Simulation.from_scenario(scenario, world)
    drive(alone, world, lambda s: goal, lambda s: bool(room.contains(s.robot.xy)))
    verdict = judge(alone.to_trace("", sdcs, "completed", map_name="willow"), places=world)
    assert not verdict.ok and "never came within" in verdict.clauses[0].reason


def test_avoid_the_approaching_person(world) -> None:
    scenario = load_scenario(builtin_scenario_path("willow_avoid"))
    sim = Simulation.from_scenario(scenario, world)
    drive(sim, world, lambda s: None, lambda s: False, max_steps=600)  # robot stands still
    gaps = np.linalg.norm(sim.robot_history() - sim.person_history("person"), axis=1)
    assert gaps[0] > 3.0 and abs(gaps[-1] - 1.0) < 0.1  # it came up to 1 m and stopped
    verdict = judge(
        sim.to_trace("", [sdc("avoid", None, "the person")], "timeout", map_name="willow")
    )
    assert not verdict.ok and "came within" in verdict.clauses[0].reason


def test_meet_me_uses_the_speaker_and_is_deterministic(world) -> None:
    scenario = load_scenario(builtin_scenario_path("willow_meet_me"))
    elevators = world.places.place("elevators")

    def run() -> Simulation:
        sim = Simulation.from_scenario(scenario, world)
        bob = sim.people["bob"]
        drive(
            sim,
            world,
            lambda s: bob.xy,
            lambda s: (
                bob.done
                and bool(elevators.contains(s.robot.xy))
                and np.linalg.norm(s.robot.xy - bob.xy) < 1.4
            ),
        )
        return sim

    first, second = run(), run()
    assert np.array_equal(first.person_history("nurse"), second.person_history("nurse"))
    sdcs = [sdc("meet", None, "me"), sdc(None, "at", "the elevators")]
    trace = first.to_trace(scenario.command, sdcs, "completed", map_name="willow")
    assert scenario.speaker == "bob"
    assert judge(trace, speaker=scenario.speaker).ok
    # "me" is bob, not the nurse: without knowing the speaker the landmark is ambiguous
    assert not judge(trace).ok
