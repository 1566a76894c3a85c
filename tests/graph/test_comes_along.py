"""The "comes along" continuation of a person to be brought (bring is non-Markov, Sec. 7-8)."""

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.candidates.comes_along import (
    CATCH_RADIUS,
    COMES_ALONG,
    FOLLOW_GAP,
    comes_along_states,
    follows_robot,
)
from factorgraph_nl.control import build_graph
from factorgraph_nl.graph.couplings import robot_dependent_column
from factorgraph_nl.testing import corridor_world, exact_argmin, sdc

LOUNGE_VISITOR = np.array([10.0, 5.0])


@pytest.fixture(scope="module")
def bring_graph():
    config = CandidateConfig(depth=6, max_paths=250, horizon_seconds=30, max_person_paths=6)
    return build_graph(
        [sdc("bring", None, "the visitor"), sdc(None, "to", "kitchen")],
        corridor_world(),
        history=[2.0, 1.0],
        people={"visitor": [LOUNGE_VISITOR]},
        candidates=config,
    )


def test_person_waits_until_reached_then_follows_behind():
    # Robot walks east at 1 m/s along y = 0; the person waits at x = 4.
    robot = np.stack([np.arange(10.0), np.zeros(10)], axis=-1)[None]
    own = np.full((10, 2), [4.0, 0.0])
    states = comes_along_states(robot, own, history_steps=1, dt=1.0, speed=1.0)[0]
    first_near = int(np.argmax(np.linalg.norm(robot[0] - own, axis=-1) <= CATCH_RADIUS))
    assert first_near == 3
    np.testing.assert_allclose(states[: first_near + 1], own[: first_near + 1])
    # Afterwards at most 1 m per step, and never closer than the gap to the robot.
    steps = np.linalg.norm(np.diff(states, axis=0), axis=-1)
    assert steps.max() <= 1.0 + 1e-9
    # The robot drives through the waiting person at t = 4; from then on the gap holds.
    gaps = np.linalg.norm(robot[0] - states, axis=-1)
    assert gaps[5:].min() >= FOLLOW_GAP - 1e-9
    # By hand: x = 4 until t = 5, then 1 m/s towards the robot's previous state (t - 1).
    np.testing.assert_allclose(states[:, 0], [4, 4, 4, 4, 4, 4, 5, 6, 7, 8])


def test_person_never_reached_keeps_own_continuation():
    robot = np.stack([np.zeros(6), np.zeros(6)], axis=-1)[None]
    own = np.stack([np.linspace(5, 8, 6), np.zeros(6)], axis=-1)
    states = comes_along_states(robot, own, history_steps=2, dt=1.0, speed=1.2)
    np.testing.assert_allclose(states[0], own)


def test_only_the_brought_person_gets_the_candidate(bring_graph):
    assert bring_graph.variables["person_path[visitor]"].labels[-1] == COMES_ALONG
    follow = build_graph(
        [sdc("follow", None, "the visitor")],
        corridor_world(),
        history=[2.0, 1.0],
        people={"visitor": [LOUNGE_VISITOR]},
        candidates=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8),
    )
    assert COMES_ALONG not in follow.variables["person_path[visitor]"].labels
    assert robot_dependent_column(follow, "person_path[visitor]") is None


def test_bring_plan_fetches_the_person_then_goes_to_the_destination(bring_graph):
    from factorgraph_nl.control.expected_futures import expected_futures

    # The controller's semantics: the brought person's future is the comes-along one.
    planning = expected_futures(bring_graph)
    assert planning.variables["person_path[visitor]"].labels == (COMES_ALONG,)
    plan = exact_argmin(planning)
    robot, person = plan.robot_states, plan.people_states["visitor"]
    to_visitor = np.linalg.norm(robot - LOUNGE_VISITOR, axis=-1)
    reached = int(np.argmax(to_visitor <= CATCH_RADIUS))
    assert to_visitor[reached] <= CATCH_RADIUS  # the robot reaches the visitor first ...
    assert robot[-1, 0] >= 16.0  # ... and ends in the kitchen (x 16-20 m) ...
    assert robot[:reached, 0].max() < 16.0  # ... only after fetching them
    assert person[-1, 0] >= 16.0 - FOLLOW_GAP - 0.5  # the visitor came along


def test_comes_along_column_is_paired_row_wise(bring_graph):
    g = bring_graph
    verb = next(f for f in g.factors if f.name == "sdc0.verb")
    table = g.log_table(verb)  # figure, landmark, robot_path, person_path
    column, states = robot_dependent_column(g, "person_path[visitor]")
    from factorgraph_nl.models.registry import lookup

    bring = lookup("verb", "bring")
    rows = [0, 5, len(states) - 1]
    expected = bring(g.paths("robot_path").states[rows], states[rows], **g.family_context)
    np.testing.assert_allclose(table[0, 0, rows, column], expected)


def test_destination_of_bring_is_scored_on_the_brought_person_too(bring_graph):
    from factorgraph_nl.models.registry import lookup
    from factorgraph_nl.world.paths import whole_pieces

    g = bring_graph
    relation = next(f for f in g.factors if f.name == "sdc1.relation")
    assert relation.variables == (
        "figure[1]",
        "landmark[1]",
        "segment[1]",
        "landmark[0]",
        "robot_path",
        "person_path[visitor]",
    )
    table = g.log_table(relation)
    to = lookup("relation", "to")
    kitchen = g.entities[g.variables["landmark[1]"].labels[0]]
    visitor = g.variables["landmark[0]"].labels.index("visitor")
    column, along = robot_dependent_column(g, "person_path[visitor]")
    robot = g.paths("robot_path")
    whole = robot.segments.shape[1] - 1
    rows = [1, 7, len(robot) - 1]
    robot_to = to(robot.segments[rows, whole], kitchen.region, **g.family_context)
    person_to = to(
        whole_pieces(along[rows], robot.segments.shape[2]), kitchen.region, **g.family_context
    )
    np.testing.assert_allclose(table[0, 0, whole, visitor, rows, column], robot_to + person_to)
    # Their own continuation ("stay") is scored too: a robot cannot deliver by assuming
    # the person stays behind.
    stay = g.paths("person_path[visitor]").states[:1]
    person_stays = to(
        whole_pieces(stay, robot.segments.shape[2]), kitchen.region, **g.family_context
    )
    np.testing.assert_allclose(table[0, 0, whole, visitor, rows, 0], robot_to + person_stays)


def _track(xs, y=1.0):
    xs = np.asarray(xs, dtype=float)
    return np.stack([xs, np.broadcast_to(y, xs.shape)], axis=1)


def test_someone_walking_where_the_robot_went_is_following_only_while_it_is_ahead():
    # Every 0.5 s: the robot drives 1.2 m/s east for 7 s, then comes back west 0.8 m to the
    # side; a person 2 m behind walks east at 1 m/s on its track, on past it after the turn.
    out, back = _track(2.0 + 0.6 * np.arange(15)), _track(10.4 - 0.6 * np.arange(1, 7), y=1.8)
    robot = np.vstack([out, back])
    person = _track(0.5 * np.arange(len(robot)))
    assert follows_robot(robot[:14], person[:14], dt=0.5)  # leading: they walk after it
    assert not follows_robot(robot, person, dt=0.5)  # it came back: it is behind them now
    # and the robot walking after someone is not being followed by them
    assert not follows_robot(person[:14], robot[:14], dt=0.5)
