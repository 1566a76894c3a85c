"""GroundingGraph on the synthetic corridor world: structure, tables, costs, evidence."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph, with_observations
from factorgraph_nl.errors import GraphError, UnknownNameError
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.graph.structure import GroundingWarning, UnmodelledWarning
from factorgraph_nl.models.registry import builtin_families, lookup
from factorgraph_nl.testing import corridor_world, exhaustive_argmin, sdc
from factorgraph_nl.world.entities import PersonObservation
from factorgraph_nl.world.paths import PathSet


@pytest.fixture(scope="module", autouse=True)
def _geometric_families():
    # Learned models may have replaced the built-in names; these tests pin the geometric ones.
    with builtin_families():
        yield


CONFIG = CandidateConfig(depth=3, max_paths=30, horizon_seconds=20.0, max_person_paths=5)
ROBOT = [2.0, 1.0]
PERSON = {"person": [[4.2, 1.0], [5.0, 1.0]]}
FOLLOW_TO_KITCHEN = [sdc("follow", None, "the person"), sdc(None, "to", "the kitchen")]


@pytest.fixture(scope="module")
def world():
    return corridor_world()


@pytest.fixture(scope="module")
def follow_graph(world) -> GroundingGraph:
    return build_graph(FOLLOW_TO_KITCHEN, world, history=ROBOT, people=PERSON, candidates=CONFIG)


def build(world, sdcs, **kwargs) -> GroundingGraph:
    kwargs.setdefault("history", ROBOT)
    kwargs.setdefault("candidates", CONFIG)
    return build_graph(sdcs, world, **kwargs)


def test_structure_follows_eq_4(follow_graph) -> None:
    g = follow_graph
    assert [f.name for f in g.factors] == [
        "sdc0.figure",
        "sdc0.verb",
        "sdc0.landmark",
        "sdc1.figure",
        "sdc1.relation",
        "sdc1.landmark",
        "clearance.robot_path",
        "prior.robot_path",
        "prior.person_path[person]",
    ]
    verb = g.factors[1]
    assert verb.variables == ("figure[0]", "landmark[0]", "robot_path", "person_path[person]")
    assert g.variables["landmark[0]"].labels == ("person",)
    assert g.variables["landmark[1]"].labels == ("kitchen",)
    assert g.variables["figure[0]"].labels == ("you",)
    assert g.variables["segment[1]"].labels[-1] == "whole"
    assert len(g.variables["segment[1]"].labels) == CONFIG.depth + 2
    assert "segment[0]" not in g.variables  # no relation in SDC 0
    kinds = {v.name: v.kind for v in g.variables.values()}
    assert kinds["robot_path"] == kinds["person_path[person]"] == "state"
    assert kinds["landmark[1]"] == kinds["segment[1]"] == "correspondence"


def test_verb_table_is_the_family_on_each_path_pair(follow_graph) -> None:
    g = follow_graph
    table = g.log_table(g.factors[1])
    robot, person = g.paths("robot_path"), g.paths("person_path[person]")
    follow = lookup("verb", "follow")
    for n in (0, 3, len(robot) - 1):
        for m in range(len(person)):
            expected = follow(robot.states[n : n + 1], person.states[m : m + 1], history_steps=1)
            assert table[0, 0, n, m] == pytest.approx(expected[0], abs=1e-12)


def test_relation_table_is_the_family_on_each_piece(follow_graph, world) -> None:
    g = follow_graph
    relation = next(f for f in g.factors if f.kind == "relation")
    table = g.log_table(relation)
    robot = g.paths("robot_path")
    region = g.entities["kitchen"].region
    to = lookup("relation", "to")
    for n in range(len(robot)):
        for s in range(robot.segments.shape[1]):
            expected = to(robot.segments[n, s][None], region)[0]
            expected = expected if robot.segment_valid[n, s] else -np.inf
            assert table[0, 0, s, n] == pytest.approx(expected)


def test_cost_is_the_exact_sum_of_factor_costs(follow_graph) -> None:
    g = follow_graph
    rng = np.random.default_rng(0)
    for _ in range(20):
        assignment = {name: int(rng.integers(v.size)) for name, v in g.variables.items()}
        costs = g.factor_costs(assignment)
        for factor in g.factors:
            entry = g.log_table(factor)[tuple(assignment[v] for v in factor.variables)]
            assert costs[factor.name] == -entry
        assert g.cost(assignment) == math.fsum(costs.values())
        plan = g.plan(assignment)
        assert plan.cost == math.fsum(plan.factor_costs.values())


def test_best_plan_goes_to_the_kitchen(world) -> None:
    g = build(world, [sdc("go", "to", "the kitchen")])
    plan = exhaustive_argmin(g)
    assert world.places.place("kitchen").contains(plan.robot_states[-1])
    assert plan.assignment["landmark[0]"] == "kitchen"
    assert plan.groundings == ({"sdc": 0, "landmark": {"kind": "place", "name": "kitchen"}},)
    lounge = exhaustive_argmin(build(world, [sdc("go", "to", "the lounge")]))
    assert world.places.place("lounge").contains(lounge.robot_states[-1])


def test_best_follow_plan_stays_near_the_person(follow_graph) -> None:
    plan = exhaustive_argmin(follow_graph)
    gap = np.linalg.norm(plan.robot_states - plan.people_states["person"], axis=-1)
    assert gap[-1] <= 3.0
    assert np.isfinite(plan.cost)


def test_explain_lists_every_factor(follow_graph) -> None:
    plan = exhaustive_argmin(follow_graph)
    text = plan.explain()
    for factor in follow_graph.factors:
        assert factor.label in text
    assert "SDC 0" in text and "SDC 1" in text and text.splitlines()[-1].startswith("total")
    assert f"{plan.cost:.3f}" in text.splitlines()[-1]


def test_with_evidence_equals_rebuild(world, follow_graph) -> None:
    history = [[2.0, 1.0], [3.0, 1.0]]
    people = {"person": [[5.0, 1.0], [5.8, 1.0]]}
    follow_graph.tables()  # warm the cache: the update must not reuse stale tables
    updated = with_observations(follow_graph, history=history, people=people)
    rebuilt = build(world, FOLLOW_TO_KITCHEN, history=history, people=people)
    assert [f.name for f in updated.factors] == [f.name for f in rebuilt.factors]
    assert updated.variables == rebuilt.variables
    for name, table in rebuilt.tables().items():
        assert np.array_equal(updated.tables()[name], table), name


def test_unknown_verb_alone_is_an_error_else_neutral_with_a_warning(world) -> None:
    # nothing but an unmodelled verb: nothing left to ground, the one-line error
    with pytest.raises(UnknownNameError, match=r"unknown verb 'dance'.*follow"):
        build(world, [sdc("dance", None, None)])
    # with a landmark (or a relation) the rest of the clause still grounds
    with pytest.warns(UnmodelledWarning, match="verb 'dance' is not modelled"):
        g = build(world, [sdc("dance", None, "the kitchen")])
    assert not any(f.kind == "verb" for f in g.factors)
    assert any("modelled verbs: avoid, bring" in w for w in g.warnings)
    with pytest.warns(UnmodelledWarning, match="relation 'beneath' is not modelled"):
        g = build(world, [sdc("go", "beneath", "the kitchen")])
    assert [f.kind for f in g.factors if f.sdc == 0] == ["figure", "verb", "landmark"]


def test_unmatched_landmark_warns_and_grounds_with_low_probability(world) -> None:
    with pytest.warns(GroundingWarning, match="the moon"):
        g = build(world, [sdc("go", "to", "the moon")])
    assert any("the moon" in w for w in g.warnings)
    assert g.variables["landmark[0]"].size == 4  # everything, each equally unlikely
    landmark = next(f for f in g.factors if f.name == "sdc0.landmark")
    assert np.all(g.log_table(landmark) == math.log(1e-4))


def test_speaker_and_pronouns_ground_to_people(world) -> None:
    people = [
        PersonObservation("ann", np.array([[6.0, 1.0]]), speaker=True),
        PersonObservation("bob", np.array([[12.0, 1.0]]), aliases=("visitor",)),
    ]
    g = build(
        world,
        [sdc("meet", None, "me"), sdc("follow", None, "him", refers_to="the visitor")],
        people=people,
    )
    assert g.variables["landmark[0]"].labels == ("ann",)
    assert g.variables["landmark[1]"].labels == ("bob",)
    plan = exhaustive_argmin(g)
    assert plan.groundings[1]["landmark"] == {"kind": "person", "name": "bob"}


def test_a_path_through_a_wall_costs_infinity(world, follow_graph) -> None:
    g = build(world, [sdc("go", "to", "the lounge")])
    history = g.evidence.history
    through_wall = np.stack([np.linspace(2.0, 2.0, 10), np.linspace(1.0, 5.0, 10)], axis=-1)
    along = np.stack([np.linspace(2.0, 9.0, 10), np.full(10, 1.0)], axis=-1)
    mine = PathSet.from_states(history, np.stack([through_wall, along]), dt=1.0, depth=4)
    custom = g.with_candidates(robot=mine)
    base = {"figure[0]": 0, "landmark[0]": 0, "segment[0]": 4}
    assert custom.cost({**base, "robot_path": 0}) == math.inf
    assert math.isfinite(custom.cost({**base, "robot_path": 1}))


def test_assignment_errors_name_the_problem(follow_graph) -> None:
    with pytest.raises(GraphError, match="misses variables"):
        follow_graph.cost({"robot_path": 0})
    full = {name: 0 for name in follow_graph.variables}
    with pytest.raises(GraphError, match="unknown label of robot_path 'nowhere'"):
        follow_graph.cost({**full, "robot_path": "nowhere"})


def test_summary_and_repr(follow_graph) -> None:
    text = follow_graph.summary()
    assert "robot_path" in text and 'verb "follow"' in text
    assert repr(follow_graph).startswith("<GroundingGraph 9 factors")


def test_to_spec_mirrors_the_graph(follow_graph) -> None:
    spec = follow_graph.to_spec().validate()
    factors = {n.id: n for n in spec.factors}
    variables = {n.id: n for n in spec.variables}
    assert set(factors) == {f.name for f in follow_graph.factors}
    assert set(variables) == set(follow_graph.variables)
    edges = {(e.factor, e.variable) for e in spec.edges}
    assert edges == {(f.name, v) for f in follow_graph.factors for v in f.variables}
    assert factors["sdc0.verb"].label == "follow" and factors["sdc0.verb"].sdc == 0
    assert factors["sdc1.landmark"].label == "the kitchen"
    assert factors["prior.person_path[person]"].label == "prior (person)"
    assert variables["robot_path"].kind == "state" and variables["landmark[1]"].sdc == 1


def test_people_not_referred_to_are_left_out(world) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        g = build(world, [sdc("go", "to", "the kitchen")], people=PERSON)
    assert "person_path[person]" not in g.variables
    assert g.variables["landmark[0]"].labels == ("kitchen",)


def test_subgraph_keeps_some_sdcs_and_their_costs(follow_graph) -> None:
    first = follow_graph.subgraph([0])
    assert [f.name for f in first.factors] == [
        "sdc0.figure",
        "sdc0.verb",
        "sdc0.landmark",
        "clearance.robot_path",
        "prior.robot_path",
        "prior.person_path[person]",
    ]
    assert "segment[1]" not in first.variables
    second = follow_graph.subgraph([1])
    assert "person_path[person]" not in second.variables  # "to the kitchen" needs no person
    assignment = {name: 0 for name in follow_graph.variables}
    full = follow_graph.factor_costs(assignment)
    for part in (first, second):
        costs = part.factor_costs({n: assignment[n] for n in part.variables})
        assert all(full[name] == cost for name, cost in costs.items())


def test_an_explicit_person_figure_uses_their_path(world) -> None:
    g = build(world, [sdc("go", "to", "the kitchen", figure="the person")], people=PERSON)
    assert g.variables["figure[0]"].labels == ("person",)
    relation = next(f for f in g.factors if f.kind == "relation")
    assert "person_path[person]" in relation.variables
    table = g.log_table(relation)  # figure, landmark, segment, robot_path, person_path
    person = g.paths("person_path[person]")
    region = g.entities["kitchen"].region
    to = lookup("relation", "to")
    expected = to(person.segments[:, -1], region)
    for s in range(table.shape[2]):  # every segment label means the person's whole path
        assert np.allclose(table[0, 0, s, 0, :], expected)
    assert np.isfinite(exhaustive_argmin(g).cost)


@pytest.mark.parametrize(
    ("history", "people", "match"),
    [
        ([[1.0, 2.0, 3.0]], PERSON, "history must be"),
        ([float("nan"), 1.0], PERSON, "history must be"),
        ([2.0, 1.0], {"person": [1.0, 2.0, 3.0]}, "observed positions must be"),
    ],
)
def test_bad_evidence_is_a_one_line_graph_error(world, history, people, match) -> None:
    with pytest.raises(GraphError, match=match) as err:
        build(world, FOLLOW_TO_KITCHEN, history=history, people=people)
    assert "\n" not in str(err.value)


def test_with_evidence_needs_the_same_people(follow_graph) -> None:
    with pytest.raises(GraphError, match="no observation of"):
        with_observations(follow_graph, people={"someone else": [[3.0, 1.0]]})
