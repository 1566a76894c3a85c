"""Hypothesis properties of the factorisation (Eq. 2-4) and of evidence updates."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph, with_observations
from factorgraph_nl.graph.factors import TableFactor
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.graph.variables import Variable
from factorgraph_nl.models.registry import builtin_families
from factorgraph_nl.testing import (
    corridor_world,
    exact_argmin,
    exhaustive_argmin,
    random_graph,
    sdc,
)
from factorgraph_nl.world.paths import PathSet


@pytest.fixture(scope="module", autouse=True)
def _geometric_families():
    # Learned models may have replaced the built-in names; these tests pin the geometric ones.
    with builtin_families():
        yield


FAST = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
SLOW = settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
CONFIG = CandidateConfig(depth=2, max_paths=10, horizon_seconds=12.0, max_person_paths=3)
SDC_POOL = [
    sdc("go", "to", "the kitchen"),
    sdc("follow", None, "the person"),
    sdc(None, "to", "the lounge"),
    sdc("avoid", None, "the person"),
    sdc("go", "past", "the refrigerator"),
    sdc("meet", None, "the person"),
    sdc("go", "away from", "the office"),
]
# Free points of the corridor world (y in the corridor, or x in the branch).
corridor_points = st.one_of(
    st.tuples(st.floats(0.6, 19.6), st.floats(0.6, 1.6)),
    st.tuples(st.floats(9.6, 10.6), st.floats(2.0, 5.6)),
)
seeds = st.integers(0, 2**32 - 1)


def world():
    return corridor_world()


def build(sdcs, robot=(2.0, 1.0), person=((4.2, 1.0), (5.0, 1.0))) -> GroundingGraph:
    return build_graph(
        sdcs, world(), history=list(robot), people={"person": list(person)}, candidates=CONFIG
    )


def random_assignment(graph: GroundingGraph, rng: np.random.Generator) -> dict[str, int]:
    return {name: int(rng.integers(v.size)) for name, v in graph.variables.items()}


@FAST
@given(seeds)
def test_plan_cost_is_the_sum_of_its_factor_costs(seed) -> None:
    rng = np.random.default_rng(seed)
    g = random_graph(rng, variables=int(rng.integers(1, 5)), factors=int(rng.integers(1, 6)))
    plan = g.plan(random_assignment(g, rng))
    assert plan.cost == math.fsum(plan.factor_costs.values())
    assert set(plan.factor_costs) == {f.name for f in g.factors}
    best = exhaustive_argmin(g)
    assert best.cost == math.fsum(best.factor_costs.values())


@FAST
@given(seeds)
def test_exhaustive_argmin_is_the_brute_force_minimum(seed) -> None:
    rng = np.random.default_rng(seed)
    g = random_graph(rng, variables=int(rng.integers(1, 4)), factors=int(rng.integers(1, 5)))
    sizes = [range(v.size) for v in g.variables.values()]
    brute = min(g.cost(dict(zip(g.variables, a, strict=True))) for a in itertools.product(*sizes))
    # argmins sum tables in another order than fsum: equal up to rounding on near-ties
    assert exhaustive_argmin(g).cost == pytest.approx(brute, rel=1e-12, abs=1e-12)
    assert exact_argmin(g).cost == pytest.approx(brute, rel=1e-12, abs=1e-12)


@SLOW
@given(st.lists(st.sampled_from(range(len(SDC_POOL))), min_size=1, max_size=2))
def test_exact_argmin_agrees_with_exhaustive_on_grounded_graphs(picked) -> None:
    g = build([SDC_POOL[i] for i in picked])
    assert exact_argmin(g).cost == pytest.approx(exhaustive_argmin(g).cost, rel=1e-12)


@FAST
@given(seeds, st.randoms(use_true_random=False))
def test_factor_order_changes_no_cost(seed, shuffler) -> None:
    rng = np.random.default_rng(seed)
    g = random_graph(rng, variables=3, factors=int(rng.integers(2, 7)))
    factors = list(g.factors)
    shuffler.shuffle(factors)
    shuffled = GroundingGraph(g.variables, factors)
    for _ in range(5):
        assignment = random_assignment(g, rng)
        assert shuffled.cost(assignment) == g.cost(assignment)
    assert exhaustive_argmin(shuffled).cost == pytest.approx(exhaustive_argmin(g).cost, rel=1e-12)


@SLOW
@given(st.permutations(range(4)))
def test_factor_order_changes_no_cost_on_a_grounded_graph(order) -> None:
    g = build(SDC_POOL[:2])
    factors = [g.factors[i] for i in order] + list(g.factors[4:])
    shuffled = GroundingGraph(g.variables, factors, grounding=g._grounding, evidence=g._evidence)
    rng = np.random.default_rng(0)
    for _ in range(5):
        assignment = random_assignment(g, rng)
        assert shuffled.cost(assignment) == g.cost(assignment)


def _disjoint_union(a: GroundingGraph, b: GroundingGraph) -> GroundingGraph:
    def renamed(graph, prefix):
        variables = [Variable(prefix + v.name, v.kind, v.labels) for v in graph.variables.values()]
        factors = [
            TableFactor(
                prefix + f.name,
                f.kind,
                f.sdc,
                tuple(prefix + v for v in f.variables),
                table=graph.log_table(f),
            )
            for f in graph.factors
        ]
        return variables, factors

    va, fa = renamed(a, "a.")
    vb, fb = renamed(b, "b.")
    return GroundingGraph(va + vb, fa + fb)


@FAST
@given(seeds)
def test_costs_of_clauses_sharing_no_variables_add_up(seed) -> None:
    rng = np.random.default_rng(seed)
    a = random_graph(rng, variables=2, factors=2, infeasible=0.0)
    b = random_graph(rng, variables=2, factors=3, infeasible=0.0)
    union = _disjoint_union(a, b)
    ia, ib = random_assignment(a, rng), random_assignment(b, rng)
    joint = {**{"a." + k: v for k, v in ia.items()}, **{"b." + k: v for k, v in ib.items()}}
    assert union.cost(joint) == pytest.approx(a.cost(ia) + b.cost(ib), rel=1e-12, abs=1e-12)
    best = exhaustive_argmin(union).cost
    assert best == pytest.approx(exhaustive_argmin(a).cost + exhaustive_argmin(b).cost, rel=1e-12)


@SLOW
@given(st.lists(st.sampled_from(range(len(SDC_POOL))), min_size=1, max_size=2), seeds)
def test_adding_an_sdc_adds_exactly_its_factors(picked, seed) -> None:
    before = build([SDC_POOL[i] for i in picked])
    extra = SDC_POOL[seed % len(SDC_POOL)]
    after = build([*(SDC_POOL[i] for i in picked), extra])
    k = len(picked)
    old = {f.name for f in before.factors}
    new = {f.name for f in after.factors} - old
    sdc_factors = {f.name for f in after.factors if f.sdc == k}
    person_prior = {"prior.person_path[person]"} - old
    assert sdc_factors <= new <= sdc_factors | person_prior
    assert all(f.name.startswith(f"sdc{k}.") for f in after.factors if f.sdc == k)
    # The new landmark may add goal-directed robot candidates (factorgraph_nl.candidates.goals);
    # every
    # candidate of the smaller graph is still there, under the same label.
    old_paths = set(before.variables["robot_path"].labels)
    assert old_paths <= set(after.variables["robot_path"].labels)
    rng = np.random.default_rng(seed)
    for _ in range(3):
        labels = {n: after.variables[n].labels[i] for n, i in random_assignment(after, rng).items()}
        if labels["robot_path"] not in old_paths:
            labels["robot_path"] = "stay"
        shared = {n: labels[n] for n in before.variables}
        old_costs = before.factor_costs(shared)
        new_costs = after.factor_costs(labels)
        for name, cost in old_costs.items():
            # The robot's clearance from people is the one factor of the whole command: its
            # margin for a person shrinks when some clause approaches them (meet, bring), so
            # an added clause may change it. Every other factor keeps its cost exactly.
            if name.startswith("clearance."):
                continue
            assert new_costs[name] == cost


@SLOW
@given(corridor_points, corridor_points, corridor_points)
def test_an_evidence_update_equals_a_rebuild(robot, person_before, person_now) -> None:
    sdcs = [SDC_POOL[1], SDC_POOL[0]]
    graph = build(sdcs)
    graph.tables()
    history = [[2.0, 1.0], list(robot)]
    seen = [list(person_before), list(person_now)]
    updated = with_observations(graph, history=history, people={"person": seen})
    rebuilt = build_graph(
        sdcs, world(), history=history, people={"person": seen}, candidates=CONFIG
    )
    assert updated.variables == rebuilt.variables
    assert np.array_equal(updated.evidence.robot.states, rebuilt.evidence.robot.states)
    updated_tables = updated.tables()
    for name, table in rebuilt.tables().items():
        assert np.array_equal(updated_tables[name], table), name


@SLOW
@given(corridor_points, seeds)
def test_roadmap_plans_are_finite_and_walls_are_infinite(robot, seed) -> None:
    g = build([SDC_POOL[0], SDC_POOL[1]], robot=robot)
    rng = np.random.default_rng(seed)
    for _ in range(3):
        assignment = random_assignment(g, rng)
        assignment = {**assignment, **{f"segment[{0}]": g.variables["segment[0]"].size - 1}}
        assert math.isfinite(g.cost(assignment))
    # a straight line from the robot to y = 8 m leaves the building through a wall
    start = np.array(robot)
    future = start + np.linspace(0, 1, CONFIG.future_steps)[:, None] * (
        np.array([4.0, 8.0]) - start
    )
    wall = PathSet.from_states(
        g.evidence.history, future[None], dt=CONFIG.dt, depth=g.evidence.robot.depth
    )
    through = g.with_candidates(robot=wall)
    assignment = {name: 0 for name in through.variables}
    assert through.cost(assignment) == math.inf
