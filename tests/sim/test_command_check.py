"""Whole-command checks before a run: clauses the planner cannot plan or the judge judge."""

from __future__ import annotations

import pytest

from factorgraph_nl.control.plannable import check_plannable
from factorgraph_nl.errors import UnknownNameError
from factorgraph_nl.language import parse_command
from factorgraph_nl.sim.run import check_judgeable


def _check(text: str) -> None:
    parsed = parse_command(text)
    check_plannable(parsed.command, parsed.sdcs)
    check_judgeable(parsed.command, parsed.sdcs)


@pytest.mark.parametrize(
    "text",
    ["Go to the kitchen.", "Follow the nurse to the lounge.", "go 2 the kitchen"],
)
def test_plannable_and_judgeable_commands_pass(text: str) -> None:
    _check(text)


def test_an_unplannable_verb_names_the_clause_and_the_verbs() -> None:
    with pytest.raises(UnknownNameError) as caught:
        _check("Go to the kitchen, then dance")
    message = str(caught.value)
    assert "clause 1 ('dance')" in message and "'dance'" in message
    assert "follow" in message and "fix:" in message and "\n" not in message


def test_an_unplannable_relation_is_refused() -> None:
    with pytest.raises(UnknownNameError, match=r"clause 0 \('Go right'\) has a relation"):
        _check("Go right.")


def test_return_and_stop_are_refused_exactly_when_the_judge_has_no_rule_for_them() -> None:
    from factorgraph_nl.sim.run import _judge_rules

    registry = _judge_rules()
    if registry is not None and {"return", "stop"} <= registry[1]:
        _check("Go to the copy room and then return.")  # judged by its own rule
        _check("Stop.")
        return
    with pytest.raises(UnknownNameError, match="names no place to go to"):
        _check("Go to the copy room and then return.")
    with pytest.raises(UnknownNameError, match="verb the judge cannot judge 'stop'"):
        _check("Stop.")
