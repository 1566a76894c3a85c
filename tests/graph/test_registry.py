"""The family registry: decorators, lookups, errors and keyword context."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.errors import GraphError, UnknownNameError
from factorgraph_nl.models import registry
from factorgraph_nl.models.registry import lookup, names, register, unregister, verb


def test_builtin_names_are_registered() -> None:
    assert {"go", "follow", "meet", "avoid", "bring", "wait"} <= set(names("verb"))
    expected = {"to", "towards", "from", "away from", "past", "through", "into", "out of"}
    expected |= {"in", "at", "near", "by", "along", "across", "around", "down"}
    assert expected <= set(names("relation"))
    assert set(names("landmark")) >= {"place", "object", "person"}
    assert set(names("figure")) >= {"robot", "person"}


def test_unknown_name_lists_the_registered_ones() -> None:
    with pytest.raises(UnknownNameError) as err:
        lookup("verb", "dance")
    message = str(err.value)
    assert "'dance'" in message and "follow" in message and "@verb" in message
    assert "\n" not in message


def test_decorator_registers_and_context_is_filtered() -> None:
    seen = {}

    @verb("test-hover")
    def hover(figure, landmark, *, dt):
        seen["dt"] = dt
        return np.zeros(len(figure))

    try:
        family = lookup("verb", "Test-Hover")  # names are case-folded
        out = family(np.zeros((3, 2, 2)), None, dt=0.5, history_steps=1, world=None)
        assert out.tolist() == [0.0, 0.0, 0.0]
        assert seen == {"dt": 0.5}
        assert family.context == frozenset({"dt"})
    finally:
        unregister("verb", "test-hover")
    assert "test-hover" not in names("verb")


def test_kwargs_function_receives_every_context_name() -> None:
    got = {}

    def anything(figure, landmark, **context):
        got.update(context)
        return np.zeros(len(figure))

    family = register("verb", "test-anything", anything)
    try:
        family(np.zeros((1, 1, 2)), None, dt=1.0, history_steps=1, world="w", visibility=None)
        assert set(got) == {"dt", "history_steps", "world", "visibility"}
    finally:
        unregister("verb", "test-anything")


def test_a_different_function_needs_replace() -> None:
    def other(figure, landmark):
        return np.zeros(len(figure))

    with pytest.raises(GraphError, match="replace=True"):
        register("verb", "follow", other)
    original = lookup("verb", "follow")
    try:
        register("verb", "follow", other, replace=True)
        assert lookup("verb", "follow").function is other
    finally:
        registry._REGISTRIES["verb"]["follow"] = original


def test_re_registering_the_same_function_is_allowed() -> None:
    family = lookup("verb", "go")
    again = register("verb", "go", family.function)
    assert again.function is family.function


def test_aliases_point_to_the_same_family() -> None:
    assert lookup("relation", "at").function is lookup("relation", "in").function
    assert lookup("relation", "toward").function is lookup("relation", "towards").function
