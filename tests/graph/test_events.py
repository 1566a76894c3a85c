"""Event variables: one per clause condition, drawn in the spec; backends that do not honour
them refuse a clause held back by a condition that has not held, enumerate stays put."""

from __future__ import annotations

import pytest

from factorgraph_nl.control import build_graph
from factorgraph_nl.graph.events import event_variables, gated_waiting
from factorgraph_nl.inference.registry import can_run, get_backend, run_backend
from factorgraph_nl.language import parse_command
from factorgraph_nl.testing import corridor_world
from factorgraph_nl.world.path_config import CandidateConfig

CANDIDATES = CandidateConfig(depth=2, max_paths=20, horizon_seconds=8)


def _graph(text, people=None):
    parsed = parse_command(text)
    return build_graph(
        parsed.sdcs,
        corridor_world(),
        history=[8.0, 1.0],
        people=people or {},
        candidates=CANDIDATES,
        command=parsed.command,
    )


def test_one_event_variable_per_condition():
    parsed = parse_command("Wait in the office until Tom arrives, then go to the kitchen.")
    (event,) = event_variables(parsed.sdcs)
    assert (event.name, event.kind, event.clause, event.person) == ("event[0]", "until", 0, "tom")
    assert not event.gates and event.observed == "not yet"
    assert event_variables(parse_command("Go to the kitchen.").sdcs) == ()


def test_the_spec_draws_the_event_and_its_condition_factor():
    spec = _graph("When Tom arrives, go to the kitchen.", {"tom": [[0.5, 1.0]]}).to_spec()
    spec.validate()
    event = spec.node("event[0]")
    assert event.kind == "event" and "not yet" in event.label
    factor = spec.node("sdc0.condition")
    assert factor.kind == "condition" and factor.label == "when"
    assert {v.id for v in spec.variables_of("sdc0.condition")} == {"event[0]", "segment[0]"}
    # when the clause is about the condition's person, the factor joins their path too
    spec = _graph("When Tom arrives, follow him.", {"tom": [[0.5, 1.0]]}).to_spec()
    ends = {v.id for v in spec.variables_of("sdc0.condition")}
    assert ends == {"event[0]", "robot_path", "person_path[tom]"}  # follow has no segment


@pytest.mark.parametrize("name", ["max_product", "beam"])
def test_backends_that_do_not_honour_events_refuse_a_held_back_clause(name):
    graph = _graph("When Tom arrives, go to the kitchen.", {"tom": [[0.5, 1.0]]})
    ok, reason = can_run(get_backend(name), graph)
    assert not ok and "event[0]" in reason and "must not start" in reason


def test_enumerate_plans_a_held_back_clause_as_staying_put():
    gated = _graph("When Tom arrives, go to the kitchen.", {"tom": [[0.5, 1.0]]})
    assert gated_waiting(gated)
    assert can_run(get_backend("enumerate"), gated) == (True, "")
    assert run_backend(get_backend("enumerate"), gated).assignment["robot_path"] == "stay"
    free = _graph("Go to the kitchen.")
    assert run_backend(get_backend("enumerate"), free).assignment["robot_path"] != "stay"


def test_an_until_clause_is_planned_by_every_backend():
    graph = _graph("Go to the kitchen until Tom arrives.", {"tom": [[0.5, 1.0]]})
    assert not gated_waiting(graph)
    assert can_run(get_backend("max_product"), graph)[0]
