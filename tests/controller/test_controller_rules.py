"""Alg. 2 on a small synthetic corridor: switching, stopping, failing, determinism."""

from functools import lru_cache

import numpy as np

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control.controller import Controller, ControllerConfig
from factorgraph_nl.control.replanning import MEET_RADIUS
from factorgraph_nl.sim.closed_loop import run_closed_loop
from factorgraph_nl.sim.people import BehaviorSpec, Navigator, Person
from factorgraph_nl.sim.perception import Perception, PerceptionSpec
from factorgraph_nl.sim.robot import Robot
from factorgraph_nl.sim.simulation import Simulation
from factorgraph_nl.testing import corridor_world, sdc

CONFIG = ControllerConfig(
    candidates=CandidateConfig(depth=3, max_paths=40, horizon_seconds=10, history_seconds=30)
)
BRING_TO_KITCHEN = [sdc("bring", None, "the person"), sdc(None, "to", "kitchen")]


@lru_cache(maxsize=1)
def _world():
    return corridor_world()


def _sim(max_time=60.0, people=(), start=(2.0, 1.0), perception=None):
    world = _world()
    robot = Robot(start, world.roadmap.is_free)
    return Simulation(robot, list(people), dt=0.5, max_time=max_time, perception=perception)


def _walker(goal, delay=0.0, vanish_at=None, start=(6.0, 1.0), name="person"):
    world = _world()
    behavior = BehaviorSpec("walk_to", goal=goal, speed=0.8, delay=delay)
    return Person(
        name,
        start,
        behavior,
        Navigator.from_roadmap(world.roadmap),
        goals=[np.asarray(goal, dtype=float)],
        vanish_at=vanish_at,
    )


def _to_be_brought(xy):
    """Someone who stands at ``xy`` and follows the robot once it reaches them."""
    behavior = BehaviorSpec("stay", when_reached="follow_robot")
    return Person("person", xy, behavior, Navigator.from_roadmap(_world().roadmap))


def _inside(name, xy):
    return bool(_world().places.place(name).contains(np.asarray(xy, dtype=float)))


def test_two_clause_command_switches_after_the_first_landmark_is_reached():
    sim = _sim()
    sdcs = [sdc("go", "to", "kitchen"), sdc("go", "to", "lounge")]
    controller = Controller(sdcs, _world(), CONFIG, dt=sim.dt)
    outcome = run_closed_loop(controller, sim)
    assert outcome.status == "completed"
    first, last = controller.switches
    robot = sim.robot_history()
    times = sim.times()
    entered = times[np.flatnonzero([_inside("kitchen", p) for p in robot])[0]]
    # the switch to clause 1 comes once the robot is in the kitchen, not before
    assert first.sdc == 0 and first.t >= entered
    assert _inside("kitchen", first.xy)
    # and the run ends in the lounge, the second clause's landmark
    assert last.sdc == 1 and _inside("lounge", sim.robot.xy)
    active = [step.active_sdc for step in sim.to_trace("", [], "completed", map_name="c").steps]
    assert active == sorted(active)  # clauses are taken in order, never revisited


def test_a_clause_about_a_walking_person_is_not_done_while_they_walk():
    person = _walker(goal=(19.0, 1.0), delay=0.0, start=(5.0, 1.0))
    sim = _sim(max_time=60.0, people=[person])
    controller = Controller([sdc("follow", None, "the person")], _world(), CONFIG, dt=sim.dt)
    outcome = run_closed_loop(controller, sim)
    track = sim.person_history("person")
    stopped = np.flatnonzero(np.linalg.norm(np.diff(track, axis=0), axis=1) > 1e-9)[-1]
    assert outcome.status in {"completed", "timeout"}
    if outcome.status == "completed":
        assert controller.switches[-1].t >= sim.times()[stopped + 1]


def test_an_unknown_person_fails_with_a_reason():
    sim = _sim()
    outcome = run_closed_loop(
        Controller([sdc("follow", None, "bob")], _world(), CONFIG, dt=sim.dt), sim
    )
    assert outcome.status == "failed"
    assert "'bob'" in outcome.reason
    assert sim.time == 0.0  # failed before moving


def test_a_person_who_vanishes_ends_with_a_status():
    person = _walker(goal=(10.0, 5.0), vanish_at=4.0)
    sim = _sim(max_time=40.0, people=[person])
    outcome = run_closed_loop(
        Controller([sdc("meet", None, "the person")], _world(), CONFIG, dt=sim.dt), sim
    )
    assert outcome.status in {"completed", "timeout", "failed"}
    assert sim.time <= 40.0


def test_max_time_gives_timeout():
    sim = _sim(max_time=3.0)
    outcome = run_closed_loop(
        Controller([sdc("go", "to", "kitchen")], _world(), CONFIG, dt=sim.dt), sim
    )
    assert outcome.status == "timeout"
    assert sim.time == 3.0


def test_replans_happen_every_period():
    sim = _sim(max_time=5.0)
    controller = Controller([sdc("go", "to", "kitchen")], _world(), CONFIG, dt=sim.dt)
    run_closed_loop(controller, sim)
    assert [r.t for r in controller.replans] == [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]


def test_runs_are_deterministic():
    def once():
        person = _walker(goal=(10.0, 5.0), delay=1.0)
        sim = _sim(max_time=20.0, people=[person])
        run_closed_loop(
            Controller([sdc("follow", None, "the person")], _world(), CONFIG, dt=sim.dt), sim
        )
        return sim.robot_history(), sim.person_history("person")

    (robot_a, person_a), (robot_b, person_b) = once(), once()
    assert np.array_equal(robot_a, robot_b) and np.array_equal(person_a, person_b)


def test_a_clause_that_stops_improving_is_stalled():
    controller = Controller.__new__(Controller)  # only the cost bookkeeping is exercised
    controller.config = ControllerConfig(stall_replans=3)
    # (best plan, stay) per re-plan: the best so far is (2.0, 6.0), reached before the window.
    controller._costs = [(5.0, 9.0), (2.0, 6.0), (3.0, 7.0), (2.5, 6.5), (4.0, 8.0)]
    assert controller._stalled()
    controller._costs[-1] = (1.5, 8.0)  # the best plan improves: not stalled
    assert not controller._stalled()
    controller._costs[-1] = (4.0, 5.0)  # the history improves (closing in): not stalled
    assert not controller._stalled()
    controller._costs = controller._costs[:3]  # fewer plans than the window: never
    assert not controller._stalled()


def test_a_person_standing_in_the_corridor_ends_with_a_status():
    # The corridor is 2 m wide; the person stands in its middle, between robot and kitchen.
    world = _world()
    person = Person(
        "person",
        (10.0, 1.1),
        BehaviorSpec("stay"),
        Navigator.from_roadmap(world.roadmap),
    )
    sim = _sim(max_time=30.0, people=[person])
    controller = Controller([sdc("go", "to", "kitchen")], world, CONFIG, dt=sim.dt)
    outcome = run_closed_loop(controller, sim)
    assert outcome.status in {"completed", "timeout", "failed"}
    assert sim.time <= 30.0
    assert np.allclose(sim.person_history("person")[-1], (10.0, 1.1))  # nobody moved them


def test_a_meeting_is_done_when_it_happens_though_the_person_walks_on():
    # The person walks into the office, where the robot waits, and out again: "meet the
    # person in the office" is over when they stand together there, not when they stop.
    world = _world()
    behavior = BehaviorSpec("waypoints", via=((1.0, 1.0), (15.0, 1.0)), speed=0.8)
    person = Person(
        "person",
        (8.0, 1.0),
        behavior,
        Navigator.from_roadmap(world.roadmap),
        goals=[np.array([1.0, 1.0]), np.array([15.0, 1.0])],
    )
    sim = _sim(max_time=60.0, people=[person], start=(2.0, 1.0))
    sdcs = [sdc("meet", None, "the person"), sdc(None, "in", "office")]
    controller = Controller(sdcs, world, CONFIG, dt=sim.dt)
    outcome = run_closed_loop(controller, sim)
    assert outcome.status == "completed"
    (switch,) = controller.switches
    assert switch.reason == "met" and _inside("office", switch.xy)
    step = int(np.argmin(np.abs(sim.times() - switch.t)))
    track = sim.person_history("person")
    gap = np.linalg.norm(track[: step + 1] - sim.robot_history()[: step + 1], axis=1)
    assert gap.min() <= MEET_RADIUS  # they did stand together before the switch
    # and the person was still walking (0.8 m/s; the run ends at the switch, its last clause)
    assert np.linalg.norm(track[step] - track[step - 2]) > 0.5


def test_waiting_at_the_meeting_place_is_not_a_meeting():
    # "Meet the person in the office": the robot starts there and the person sets off from
    # the kitchen only after 10 s. Staying put is the best plan from the start, but the
    # clause is over only once they stand together, and it ends on that step.
    world = _world()
    person = _walker((1.0, 1.0), delay=10.0, start=(18.0, 1.0))
    sim = _sim(max_time=60.0, people=[person], start=(2.0, 1.0))
    controller = Controller(
        [sdc("meet", None, "the person"), sdc(None, "in", "office")], world, CONFIG, dt=sim.dt
    )
    outcome = run_closed_loop(controller, sim)
    assert outcome.status == "completed"
    (switch,) = controller.switches
    assert switch.reason == "met" and switch.t > 10.0
    gap = np.linalg.norm(sim.person_history("person") - sim.robot_history(), axis=1)
    assert gap[-1] <= MEET_RADIUS < gap[:-1].min()  # the run ends on the step they meet


def test_a_follower_goes_where_the_person_went():
    # The person walks east along the corridor and turns north up the branch to the lounge;
    # the robot, behind, must take the same turn and keep to their footsteps.
    person = _walker(goal=(10.0, 5.5), start=(4.0, 1.0))
    sim = _sim(max_time=60.0, people=[person], start=(1.5, 1.0))
    controller = Controller([sdc("follow", None, "the person")], _world(), CONFIG, dt=sim.dt)
    run_closed_loop(controller, sim)
    robot, track = sim.robot_history(), sim.person_history("person")
    on_way = robot[:, 0] >= track[0, 0]  # from where the person started
    off_track = [np.linalg.norm(track - p, axis=1).min() for p in robot[on_way]]
    assert max(off_track) <= 1.0  # never more than a metre from where the person walked
    assert robot[-1][1] > 3.0  # up the branch, behind them
    assert np.linalg.norm(robot[-1] - track[-1]) <= 3.0


def test_a_person_collected_next_to_the_destination_has_been_brought():
    # "Bring the person to the kitchen": they already stand in it, and follow the robot
    # once reached, so they hardly walk. Having been collected is what counts, not how
    # far they walked: the clause ends once both stand in the kitchen.
    person = _to_be_brought((18.0, 1.0))
    sim = _sim(max_time=90.0, people=[person], start=(8.0, 1.0))
    controller = Controller(BRING_TO_KITCHEN, _world(), CONFIG, dt=sim.dt)
    outcome = run_closed_loop(controller, sim)
    assert outcome.status == "completed"
    assert controller.switches[-1].reason != "stalled"
    walked = np.linalg.norm(np.diff(sim.person_history("person"), axis=0), axis=1).sum()
    assert walked < CONFIG.lead_distance  # the old rule would have waited for 2 m
    assert _inside("kitchen", sim.robot.xy) and _inside("kitchen", person.xy)


def test_a_person_out_of_sight_is_looked_for_then_brought():
    # The person stands in the lounge, up the side branch, out of the sight of a robot in
    # the office with a 6 m sensor. Standing still until they turn up never ends; the
    # robot goes to look (control/person_search.py), finds them, and brings them. Their
    # track begins with the steps they were out of view: those must not stop them counting
    # as collected.
    world = _world()
    person = _to_be_brought((10.0, 5.5))
    sensor = Perception(PerceptionSpec(range=6.0, noise=0.0), world.visibility, dt=0.5)
    sim = _sim(max_time=150.0, people=[person], perception=sensor)
    controller = Controller(BRING_TO_KITCHEN, world, CONFIG, dt=sim.dt, known_people=["person"])
    outcome = run_closed_loop(controller, sim)
    steps = sim.to_trace("", [], outcome.status, map_name="corridor").steps
    first_seen = next(s.t for s in steps if "person" in (s.seen or []))
    assert first_seen > 0.0  # out of sight at first
    assert outcome.status == "completed", outcome
    assert _inside("kitchen", sim.robot.xy) and _inside("kitchen", person.xy)


def test_a_bystander_in_the_door_is_waited_for_not_taken_for_arrival():
    # "Go to the kitchen": a bystander stands in the kitchen's door for 20 s, then walks on
    # into it. Every way in crowds them, so staying is the best plan for a while; that is
    # waiting (control/held_back.py), and the clause ends inside the kitchen after they
    # have moved.
    bystander = _walker((19.5, 1.6), delay=20.0, start=(16.3, 1.0), name="bystander_1")
    sim = _sim(max_time=90.0, people=[bystander], start=(8.0, 1.0))
    controller = Controller([sdc("go", "to", "kitchen")], _world(), CONFIG, dt=sim.dt)
    outcome = run_closed_loop(controller, sim)
    assert outcome.status == "completed", outcome
    assert _inside("kitchen", sim.robot.xy)
    assert controller.switches[-1].t > 20.0  # not before the bystander made way
