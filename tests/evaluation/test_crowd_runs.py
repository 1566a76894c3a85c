"""``fgnl evaluate --crowd N``: every scenario once with N bystanders and perception on."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from factorgraph_nl.cli import main
from factorgraph_nl.sim.crowd import CROWD_PREFIX

TINY = Path(__file__).parent / "tiny_corpus"


def test_cli_crowd_runs_each_scenario_with_bystanders_and_perception(tmp_path, capsys):
    status = main(
        ["evaluate", "--corpus", str(TINY), "--crowd", "4", "--jobs", "1",
         "--out", str(tmp_path / "crowd.csv"), "--runs", str(tmp_path)]
    )  # fmt: skip
    text = capsys.readouterr().out
    assert status == 0
    frame = pd.read_csv(tmp_path / "crowd.csv")
    assert sorted(frame["scenario"]) == ["tiny_compound", "tiny_go_dining", "tiny_meet_guest"]
    assert f"crowd 4: {int(frame['success'].sum())}/3 obeyed, with perception on" in text
    for name in ("tiny_compound", "tiny_go_dining", "tiny_meet_guest"):
        steps = json.loads((tmp_path / f"{name}.crowd4.json").read_text())["steps"]
        names = {n for step in steps for n in step["people"]}
        assert {f"{CROWD_PREFIX}{k}" for k in range(1, 5)} <= names
        assert all(isinstance(step["seen"], list) for step in steps)


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["--crowd", "-3"], "--crowd must be a number of bystanders"),
        (["--crowd", "2", "--perturb", "1"], "fix: give one of them"),
        (["--crowd", "2", "--figures", "."], "fix: drop --figures"),
    ],
)
def test_cli_bad_crowd_input_exits_2_with_one_line(argv, needle, capsys):
    assert main(["evaluate", "--corpus", str(TINY), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and "\n" not in err
