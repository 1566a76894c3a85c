"""The issue's everyday commands at the command line: refused before the run, with reasons."""

from __future__ import annotations

from pathlib import Path

import pytest

from factorgraph_nl.cli import main
from factorgraph_nl.sim.scenario import builtin_scenario_path

WILLOW_GO = Path(builtin_scenario_path("willow_go"))


def _refused(command: str, capsys, tmp_path) -> str:
    trace = tmp_path / "t.json"
    assert main(["run", command, "--scenario", str(WILLOW_GO), "--trace", str(trace)]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert "fix:" in line
    assert not trace.exists()  # refused before simulating
    return line


def test_a_misspelt_place_gets_a_did_you_mean(capsys, tmp_path) -> None:
    line = _refused("go to the kitchn", capsys, tmp_path)
    assert "did you mean 'kitchen'?" in line
    assert "coffee machine" in line  # objects are among the valid choices


def test_a_misspelt_object_word_gets_a_did_you_mean(capsys, tmp_path) -> None:
    assert "did you mean 'fridge'?" in _refused("go to the fridg", capsys, tmp_path)


@pytest.mark.parametrize(
    ("command", "expected"),
    [
        (
            "Spin around the kitchen.",
            "clause 1 ('Spin around the kitchen') has a verb the planner cannot plan 'spin'",
        ),
        ("Go right.", "has a relation the planner cannot plan 'right'"),
    ],
)
def test_unplannable_clauses_are_refused_before_the_run(command, expected, capsys, tmp_path):
    assert expected in _refused(command, capsys, tmp_path)


def test_a_turn_at_a_place_the_map_does_not_have_is_refused(capsys, tmp_path):
    line = _refused("At the dry erase board turn left.", capsys, tmp_path)
    assert "turns at a landmark that is no place of the map 'the dry erase board'" in line
    assert "copy room" in line  # the map's places are the valid choices
