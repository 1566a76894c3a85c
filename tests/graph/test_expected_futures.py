"""People's futures averaged out of the tables (factorgraph_nl.control.expected_futures)."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.candidates.comes_along import COMES_ALONG
from factorgraph_nl.control import build_graph
from factorgraph_nl.control.expected_futures import expected_futures, future_weights
from factorgraph_nl.testing import corridor_world, exact_argmin, example_graph, sdc


def test_each_table_is_the_prior_weighted_mean_over_the_kept_continuations() -> None:
    graph = example_graph()
    variable = "person_path[person]"
    prior = next(f for f in graph.factors if f.name == f"prior.{variable}")
    scores = graph.log_table(prior)
    kept = np.flatnonzero(scores >= scores.max() - 1.0)
    weights = np.exp(scores[kept]) / np.exp(scores[kept]).sum()  # by hand: a softmax
    expected = expected_futures(graph, 1.0)
    verb = next(f for f in graph.factors if f.name == "sdc0.verb")
    axis = verb.variables.index(variable)
    table = np.take(graph.log_table(verb), kept, axis=axis)
    by_hand = np.tensordot(table, weights, axes=([axis], [0]))
    np.testing.assert_allclose(np.squeeze(expected.log_table(verb), axis), by_hand)
    # The expected graph's plan cost is its factors' sum, as for any plan.
    plan = exact_argmin(expected)
    assert plan.cost == pytest.approx(sum(plan.factor_costs.values()))


def test_the_robot_cannot_pick_the_future_that_suits_it() -> None:
    # A person walking west at the robot along the corridor: "avoid" searched jointly may
    # assume the person turns up the branch; in expectation, staying put is worse.
    world = corridor_world()
    config = CandidateConfig(depth=3, max_paths=60, horizon_seconds=12, max_person_paths=6)
    graph = build_graph(
        [sdc("avoid", None, "the person")],
        world,
        history=[[6.0, 1.0], [6.0, 1.0]],
        people={"person": [[13.6, 1.0], [12.8, 1.0]]},
        candidates=config,
    )
    joint_stay = exact_argmin(_only_stay(graph)).cost
    expected_stay = exact_argmin(_only_stay(expected_futures(graph, 5.0))).cost
    assert expected_stay > joint_stay


def _only_stay(graph):
    from factorgraph_nl.control.controller import _restricted

    return _restricted(graph, [0])


def test_a_brought_person_keeps_only_the_comes_along_future() -> None:
    world = corridor_world()
    config = CandidateConfig(depth=3, max_paths=60, horizon_seconds=12, max_person_paths=6)
    graph = build_graph(
        [sdc("bring", None, "the visitor"), sdc(None, "to", "kitchen")],
        world,
        history=[2.0, 1.0],
        people={"visitor": [[10.0, 5.0]]},
        candidates=config,
    )
    kept, weights = future_weights(graph, 1.0)["person_path[visitor]"]
    labels = graph.variables["person_path[visitor]"].labels
    assert [labels[i] for i in kept] == [COMES_ALONG] and weights.tolist() == [1.0]
