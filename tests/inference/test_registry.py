"""The backend registry, conformance of every backend, and a third-party loopback."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.errors import BackendError
from factorgraph_nl.inference.registry import (
    BACKENDS,
    UNLIMITED,
    Budget,
    backend,
    backend_names,
    get_backend,
    unregister,
)
from factorgraph_nl.testing import check_backend, example_graph, random_graph


def test_builtins_are_registered_under_their_cli_names() -> None:
    assert backend_names()[:4] == ["enumerate", "beam", "max_product", "pgmpy"]
    for name in backend_names():
        assert get_backend(name).name == name


def test_unknown_backend_lists_the_valid_names() -> None:
    with pytest.raises(BackendError) as err:
        get_backend("bfs")
    message = str(err.value)
    assert "'bfs'" in message and "enumerate" in message and "max_product" in message


def test_budget_rejects_non_positive_limits() -> None:
    with pytest.raises(BackendError):
        Budget(max_seconds=0)


@pytest.mark.parametrize("name", backend_names())
def test_every_backend_conforms(name: str) -> None:
    report = check_backend(get_backend(name), n_graphs=20, seed=0)
    assert report.ran >= 10
    assert report.max_error <= 1e-9


def test_check_backend_catches_a_wrong_backend() -> None:
    class FirstLabels:
        name = "first-labels"

        def plan(self, graph, *, budget=None):
            return graph.plan({v: 0 for v in graph.variables})

    with pytest.raises(AssertionError, match="exhaustive optimum"):
        check_backend(FirstLabels(), n_graphs=10)


def test_check_backend_fails_a_backend_that_refuses_everything() -> None:
    class Refuser:
        name = "refuser"

        def can_run(self, graph):
            return "never"

        def plan(self, graph, *, budget=None):  # pragma: no cover - never called
            raise AssertionError

    with pytest.raises(AssertionError, match="refused every"):
        check_backend(Refuser(), n_graphs=4)


def test_third_party_loopback_registers_conforms_compares_and_unregisters() -> None:
    from factorgraph_nl._cli.compare import compare_rows

    @backend("loopback")
    class Loopback:
        name = "loopback"

        def plan(self, graph, *, budget=UNLIMITED):
            return graph.best_plan_exhaustive()

    try:
        assert "loopback" in backend_names()
        assert check_backend(get_backend("loopback"), n_graphs=6).ran == 6
        rows = compare_rows(example_graph(), ["enumerate", "loopback"], Budget())
        assert rows[0]["cost"] == pytest.approx(rows[1]["cost"], abs=1e-9)
        assert rows[1]["candidates"] is None  # it reports nothing; the table shows "-"
    finally:
        unregister("loopback")
    assert "loopback" not in BACKENDS


def test_registering_another_class_under_a_taken_name_needs_replace() -> None:
    class Other:
        name = "enumerate"

        def plan(self, graph, *, budget=None):  # pragma: no cover
            raise AssertionError

    with pytest.raises(BackendError, match="already registered"):
        backend("enumerate")(Other)
    assert type(get_backend("enumerate")).__name__ == "Enumerate"


def test_random_graph_budget_still_returns_a_full_plan() -> None:
    g = random_graph(np.random.default_rng(9), variables=4, factors=4)
    for name in ("enumerate", "beam", "max_product"):
        plan = get_backend(name).plan(g, budget=Budget(max_candidates=1))
        assert set(plan.assignment) == set(g.variables)
