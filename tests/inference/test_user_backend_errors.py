"""A user's backend that fails is named, in planning and in the conformance suite."""

from __future__ import annotations

import pytest

from factorgraph_nl.errors import BackendError
from factorgraph_nl.inference.registry import UNLIMITED, run_backend
from factorgraph_nl.testing import check_backend, example_graph


class Raises:
    name = "raises"

    def plan(self, graph, *, budget=UNLIMITED):
        raise RuntimeError("user bug")


class ReturnsNothing:
    name = "nothing"

    def plan(self, graph, *, budget=UNLIMITED):
        return None


def test_a_raising_user_backend_is_a_backend_error_naming_it() -> None:
    with pytest.raises(BackendError, match=r"backend 'raises' raised 'RuntimeError: user bug'"):
        run_backend(Raises(), example_graph())


def test_a_user_backend_must_return_a_plan() -> None:
    with pytest.raises(BackendError, match=r"backend 'nothing' returned None, not a Plan"):
        run_backend(ReturnsNothing(), example_graph())


@pytest.mark.parametrize(("backend", "said"), [(Raises(), "user bug"), (ReturnsNothing(), "None")])
def test_the_conformance_suite_says_which_graph(backend, said) -> None:
    with pytest.raises(AssertionError, match=rf"conformance graph 0 .*{said}"):
        check_backend(backend, n_graphs=2)


def test_the_conformance_suite_needs_graphs() -> None:
    with pytest.raises(BackendError, match="needs graphs"):
        check_backend(ReturnsNothing(), n_graphs=0)
