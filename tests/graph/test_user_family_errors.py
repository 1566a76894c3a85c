"""A user's family that breaks its contract is a one-line GraphError naming it."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.control import build_graph
from factorgraph_nl.errors import GraphError
from factorgraph_nl.models.registry import unregister, verb
from factorgraph_nl.testing import corridor_world, sdc


@pytest.fixture
def declared():
    names = []

    def declare(function, name="approach"):
        verb(name, replace=True)(function)
        names.append(name)
        return name

    yield declare
    for name in names:
        unregister("verb", name)


def _build(name):
    # (Tables are computed when first asked for: planning asks for all of them.)
    graph = build_graph(
        [sdc(name, None, "the person")],
        corridor_world(),
        history=[2.0, 1.0],
        people={"person": [[4.2, 1.0]]},
    )
    graph.best_plan_exhaustive()
    return graph


@pytest.mark.parametrize(
    ("function", "said"),
    [
        (lambda figure, landmark: np.zeros((len(figure), 2)), "one log-score per path"),
        (lambda figure, landmark: np.zeros(3), "one log-score per path"),
        (lambda figure, landmark: None, "one log-score per path"),
        (lambda figure, landmark: 1 / 0, "raised 'ZeroDivisionError"),
    ],
)
def test_a_broken_verb_is_named(declared, function, said) -> None:
    name = declared(function)
    with pytest.raises(GraphError, match=f"family '{name}'.*{said}") as caught:
        _build(name)
    assert "\n" not in str(caught.value)


def test_an_unknown_keyword_argument_is_refused_when_declared() -> None:
    def needs(figure, landmark, *, bogus):
        return np.zeros(len(figure))

    with pytest.raises(GraphError, match=r"unknown keyword argument 'bogus'.*history_steps"):
        verb("approach")(needs)


@pytest.mark.parametrize("name", ["", "   "])
def test_a_family_needs_a_name(name) -> None:
    with pytest.raises(GraphError, match="needs a name"):
        verb(name)(lambda figure, landmark: np.zeros(len(figure)))


def test_a_well_behaved_verb_still_plans(declared) -> None:
    name = declared(lambda figure, landmark: np.zeros(len(figure)))
    plan = _build(name).best_plan_exhaustive()
    assert np.isfinite(plan.cost) and plan.factor_costs["sdc0.verb"] == 0.0
