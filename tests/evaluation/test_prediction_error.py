"""The prediction measurement: its arithmetic, its command line, and its bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

from factorgraph_nl.cli import main
from factorgraph_nl.evaluation.prediction_error import (
    constant_velocity,
    displacement_errors,
    format_prediction_errors,
)


def _never(*args, **kwargs):
    raise AssertionError("the measurement started although the input was bad")


def test_errors_are_distances_to_the_truth_at_each_second_ahead():
    # a walker at 1 m/s along x; a predictor that always says "stopped" is off by t metres
    walk = {"a": np.column_stack([np.arange(10.0), np.zeros(10)])}
    stopped = lambda track, steps: np.repeat(track[-1:], steps, axis=0)  # noqa: E731
    errors = displacement_errors(walk, {"stopped": stopped, "cv": constant_velocity}, noise=0.0)
    assert errors["stopped"].shape == (5, 3)
    assert np.allclose(errors["stopped"], [1.0, 2.0, 3.0])
    assert np.allclose(errors["cv"], 0.0)


def test_noise_is_seeded_and_reaches_the_predictor():
    walk = {"a": np.column_stack([np.arange(10.0), np.zeros(10)])}
    one = displacement_errors(walk, {"cv": constant_velocity}, noise=0.1, seed=4)["cv"]
    two = displacement_errors(walk, {"cv": constant_velocity}, noise=0.1, seed=4)["cv"]
    assert np.array_equal(one, two) and one.mean() > 0.01


def test_the_table_has_a_row_per_map_and_predictor():
    row = {"queries": 2, "ade": 0.25, "fde": 0.5, "by_second": [0.1, 0.15, 0.5]}
    lines = format_prediction_errors(
        {"horizon_s": 3, "maps": {"willow": {"cv": row}}, "overall": {"cv": row}}
    )
    assert any(line.split()[:2] == ["willow", "cv"] for line in lines)
    assert lines[-1].split()[-2:] == ["0.250", "0.500"]


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["predict-error", "--maps", "atlantis"], "valid choices: aws-small-house"),
        (["predict-error", "--seconds", "1"], "--seconds must be"),
        (["predict-error", "--json", "nodir/x.json"], "--json"),
        (["predict-error", "--plot", "x.jpg"], "--plot"),
        (["predict-error", "--from-json", "missing.json"], "cannot read a saved"),
    ],
)
def test_bad_input_is_one_line_before_any_work(argv, message, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr("factorgraph_nl.evaluation.prediction_error.measure_prediction", _never)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("fgnl: error: ") and "\n" not in err and "fix: " in err
    assert message in err


def test_a_saved_result_is_reported_and_plotted(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr("factorgraph_nl.evaluation.prediction_error.measure_prediction", _never)
    row = {"queries": 2, "ade": 0.25, "fde": 0.5, "by_second": [0.1, 0.15, 0.5]}
    saved = tmp_path / "p.json"
    saved.write_text(
        json.dumps({"horizon_s": 3, "maps": {"m": {"cv": row}}, "overall": {"cv": row}})
    )
    plot = tmp_path / "p.png"
    assert main(["predict-error", "--from-json", str(saved), "--plot", str(plot)]) == 0
    assert "0.500" in capsys.readouterr().out
    assert plot.stat().st_size > 1000
