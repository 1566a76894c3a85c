"""A robot that sees only what is in line of sight: it looks for the person it is to bring,
and a bystander in its way makes it wait, not stop short (control/person_search.py,
control/held_back.py)."""

from functools import lru_cache

import numpy as np

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control.controller import Controller, ControllerConfig
from factorgraph_nl.control.person_search import PersonSearch
from factorgraph_nl.sim.closed_loop import run_closed_loop
from factorgraph_nl.sim.people import BehaviorSpec, Navigator, Person
from factorgraph_nl.sim.perception import Perception, PerceptionSpec
from factorgraph_nl.sim.robot import Robot
from factorgraph_nl.sim.simulation import Simulation
from factorgraph_nl.testing import corridor_world, sdc

CONFIG = ControllerConfig(
    candidates=CandidateConfig(depth=3, max_paths=40, horizon_seconds=10, history_seconds=30)
)


@lru_cache(maxsize=1)
def _world():
    return corridor_world()


def _inside(name, xy):
    return bool(_world().places.place(name).contains(np.asarray(xy, dtype=float)))


def test_a_person_out_of_sight_is_looked_for_then_brought():
    # The person stands in the lounge, up the side branch, out of the sight of a robot in
    # the office with a 6 m sensor. Standing still until they turn up never ends; the
    # robot goes to look, finds them, and brings them. Their track begins with the steps
    # they were out of view: those must not stop them counting as collected.
    world = _world()
    person = Person(
        "person",
        (10.0, 5.5),
        BehaviorSpec("stay", when_reached="follow_robot"),
        Navigator.from_roadmap(world.roadmap),
    )
    sensor = Perception(PerceptionSpec(range=6.0, noise=0.0), world.visibility, dt=0.5)
    sim = Simulation(
        Robot((2.0, 1.0), world.roadmap.is_free),
        [person],
        dt=0.5,
        max_time=150,
        perception=sensor,
    )
    sdcs = [sdc("bring", None, "the person"), sdc(None, "to", "kitchen")]
    controller = Controller(sdcs, world, CONFIG, dt=sim.dt, known_people=["person"])
    outcome = run_closed_loop(controller, sim)
    steps = sim.to_trace("", [], outcome.status, map_name="corridor").steps
    first_seen = next(s.t for s in steps if "person" in (s.seen or []))
    assert first_seen > 0.0  # out of sight at first
    assert outcome.status == "completed", outcome
    assert _inside("kitchen", sim.robot.xy) and _inside("kitchen", person.xy)


def test_a_bystander_in_the_door_is_waited_for_not_taken_for_arrival():
    # "Go to the kitchen": a bystander stands in the kitchen's door for 20 s, then walks on
    # into it. Every way in crowds them, so staying is the best plan for a while; that is
    # waiting, and the clause ends inside the kitchen after they have moved.
    world = _world()
    bystander = Person(
        "bystander_1",
        (16.3, 1.0),
        BehaviorSpec("walk_to", goal=(19.5, 1.6), speed=0.8, delay=20.0),
        Navigator.from_roadmap(world.roadmap),
        goals=[np.array([19.5, 1.6])],
    )
    sim = Simulation(Robot((8.0, 1.0), world.roadmap.is_free), [bystander], dt=0.5, max_time=90)
    controller = Controller([sdc("go", "to", "kitchen")], world, CONFIG, dt=sim.dt)
    outcome = run_closed_loop(controller, sim)
    assert outcome.status == "completed", outcome
    assert _inside("kitchen", sim.robot.xy)
    assert controller.switches[-1].t > 20.0  # not before the bystander made way


def test_the_search_goes_room_by_room_nearest_first_then_has_nowhere_left():
    # Driven to each goal in turn (looking from each), the robot in the office is sent up
    # the side branch to the lounge (nearer than the kitchen), then to the kitchen, and
    # then nowhere: every place searched. Without forgetting, it never goes back.
    world = _world()
    search = PersonSearch(world, sensor_range=6.0, forget_seconds=1e9)
    here, visited = np.array([2.0, 1.0]), []
    for t in range(20):
        search.look(float(t), here)
        goal = search.next_goal(float(t), here)
        if goal is None:
            break
        visited.append(search.place_)
        here = goal
    assert goal is None
    assert visited[:2] == ["lounge", "kitchen"] and len(set(visited)) == len(visited)
    assert all(search.searched(100.0).values())


def test_what_was_seen_long_ago_is_looked_at_again():
    world = _world()
    search = PersonSearch(world, sensor_range=6.0, forget_seconds=30.0)
    search.look(0.0, np.array([2.0, 1.0]))
    assert 0 < search.unseen(10.0).sum() < len(search.unseen(10.0))  # the far end unseen
    assert search.unseen(40.0).all()  # 40 s on, all of it may hide someone again
