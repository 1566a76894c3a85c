"""The grounding graph on the real Willow Garage map with the parser's SDCs."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.models.registry import builtin_families
from factorgraph_nl.testing import exhaustive_argmin, sdc


@pytest.fixture(scope="module", autouse=True)
def _geometric_families():
    # Learned models may have replaced the built-in names; these tests pin the geometric ones.
    with builtin_families():
        yield


COMMAND = "Follow the person to the kitchen, then go to the restroom."


@pytest.fixture(scope="module")
def world():
    from factorgraph_nl.world import load_world

    return load_world("willow")


@pytest.fixture(scope="module")
def graph(world) -> GroundingGraph:
    # The SDCs the parser gives for COMMAND (written out, so this test is about the graph).
    sdcs = [sdc("follow", None, "the person"), sdc(None, "to", "the kitchen")]
    sdcs.append(sdc("go", "to", "the restroom"))
    robot = world.roadmap.free_point_in(world.places.place("lounge"))
    person = world.roadmap.free_point_in(world.places.place("elevators"))
    config = CandidateConfig(depth=4, max_paths=40, horizon_seconds=30, max_person_paths=4)
    return build_graph(
        sdcs, world, history=robot, people={"person": [person]}, candidates=config, command=COMMAND
    )


def test_landmarks_ground_to_the_right_places(graph) -> None:
    assert graph.title == COMMAND
    kitchen = next(v for v in graph.variables.values() if v.labels[0] == "kitchen")
    assert kitchen.kind == "correspondence"
    restroom = [v for v in graph.variables.values() if "men's restroom" in v.labels]
    assert restroom and {"men's restroom", "women's restroom"} <= set(restroom[0].labels)
    assert graph.variables["landmark[0]"].labels == ("person",)
    assert not graph.warnings


def test_every_candidate_is_feasible_and_the_optimum_is_finite(graph) -> None:
    prior = graph.log_table(next(f for f in graph.factors if f.name == "prior.robot_path"))
    assert np.isfinite(prior).all()  # roadmap paths never cross a wall
    plan = exhaustive_argmin(graph)
    assert np.isfinite(plan.cost)
    assert plan.robot_states.shape == (graph.config.future_steps, 2)


def test_spec_draws_three_clauses(graph) -> None:
    spec = graph.to_spec().validate()
    assert spec.sdc_indices == (0, 1, 2)
    assert spec.sdc_words(0) == "(you) follow the person"
