"""The closed loop with every registered backend: beam and max_product plan over their own
paths (``graph.with_candidates``), so the controller must drive the plan itself, and a
graph a backend refuses falls back to enumerate for that re-plan."""

from functools import lru_cache

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph
from factorgraph_nl.control.controller import Controller, ControllerConfig
from factorgraph_nl.inference import registry
from factorgraph_nl.sim.closed_loop import run_closed_loop
from factorgraph_nl.sim.people import BehaviorSpec, Navigator, Person
from factorgraph_nl.sim.robot import Robot
from factorgraph_nl.sim.simulation import Simulation
from factorgraph_nl.testing import corridor_world, sdc

CANDIDATES = CandidateConfig(depth=3, max_paths=40, horizon_seconds=10, history_seconds=30)
START = (2.0, 1.0)

registry.backend_names()  # loads the built-in backends into BACKENDS
BACKEND_NAMES = sorted(registry.BACKENDS)


@lru_cache(maxsize=1)
def _world():
    return corridor_world()


def _sim(people=(), max_time=40.0):
    world = _world()
    return Simulation(Robot(START, world.roadmap.is_free), list(people), dt=0.5, max_time=max_time)


def _inside(name, xy):
    return bool(_world().places.place(name).contains(np.asarray(xy, dtype=float)))


def test_every_builtin_backend_is_covered():
    assert {"enumerate", "beam", "max_product"} <= set(BACKEND_NAMES)


@pytest.mark.parametrize("backend", BACKEND_NAMES)
def test_go_to_the_kitchen_runs_to_an_end_with_every_backend(backend):
    commands = [sdc("go", "to", "kitchen")]
    if backend == "pgmpy":
        first = build_graph(commands, _world(), history=[START], candidates=CANDIDATES)
        ok, why = registry.can_run(registry.get_backend("pgmpy"), first)
        if not ok:
            assert isinstance(why, str) and why  # a refusal says why
            pytest.skip(f"pgmpy refuses the controller's graph: {why}")
    sim = _sim()
    controller = Controller(
        commands, _world(), ControllerConfig(backend=backend, candidates=CANDIDATES), dt=sim.dt
    )
    outcome = run_closed_loop(
        controller, sim
    )  # no exception (the IndexError of issue: beam/max_product)
    assert outcome.status in {"completed", "timeout", "failed"}
    assert controller.replans
    travelled = float(np.linalg.norm(sim.robot.xy - np.asarray(START)))
    if backend == "beam":
        # the kitchen starts 14 m down the corridor: beam must drive there, not stop at once
        assert travelled > 10.0
        assert outcome.status == "completed" and _inside("kitchen", sim.robot.xy)


def _walker():
    behavior = BehaviorSpec("walk_to", goal=(18.0, 1.0), speed=0.8)
    navigator = Navigator.from_roadmap(_world().roadmap)
    return Person("person", (6.0, 1.0), behavior, navigator, goals=[np.array([18.0, 1.0])])


def test_a_graph_the_backend_refuses_is_planned_by_enumerate_and_noted(refusing_backend):
    # "follow the person": only a verb factor, which scores whole person paths, so
    # the "picky" test backend's can_run refuses every graph of this command.
    sim = _sim([_walker()], max_time=30.0)
    config = ControllerConfig(backend=refusing_backend, candidates=CANDIDATES)
    controller = Controller([sdc("follow", None, "the person")], _world(), config, dt=sim.dt)
    outcome = run_closed_loop(controller, sim)
    assert outcome.status in {"completed", "timeout"}  # not "failed": the run went on
    notes = [r.note for r in controller.replans]
    assert notes and all("picky refused" in n and "enumerate" in n for n in notes)
    assert float(np.linalg.norm(sim.robot.xy - np.asarray(START))) > 2.0  # it followed


def test_a_graph_the_backend_can_plan_has_no_note():
    config = ControllerConfig(backend="max_product", candidates=CANDIDATES)
    sim = _sim()
    controller = Controller([sdc("go", "to", "kitchen")], _world(), config, dt=sim.dt)
    run_closed_loop(controller, sim)
    assert controller.replans and all(r.note == "" for r in controller.replans)


def test_max_product_plans_a_person_verb_with_no_fallback():
    # What max_product refused before: a command whose only factor scores person paths.
    sim = _sim([_walker()], max_time=20.0)
    config = ControllerConfig(backend="max_product", candidates=CANDIDATES)
    controller = Controller([sdc("follow", None, "the person")], _world(), config, dt=sim.dt)
    run_closed_loop(controller, sim)
    assert controller.replans and all(r.note == "" for r in controller.replans)
