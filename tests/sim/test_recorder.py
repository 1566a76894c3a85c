"""The demonstration recorder, driven by synthetic key events on Agg (no display)."""

from __future__ import annotations

import json

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from matplotlib.backend_bases import KeyEvent

from factorgraph_nl.cli import main
from factorgraph_nl.errors import FgnlError
from factorgraph_nl.models.demonstrations.recorded import read_demonstrations
from factorgraph_nl.sim.recorder import DemonstrationRecorder
from factorgraph_nl.sim.scenario import default_scenario


def _send(figure, kind, key):
    name = f"key_{kind}_event"
    figure.canvas.callbacks.process(name, KeyEvent(name, figure.canvas, key))


@pytest.fixture()
def recorder():
    return DemonstrationRecorder(default_scenario("Retreat from the person."), "retreat")


def test_arrow_keys_drive_the_robot_and_release_stops_it(recorder):
    figure = recorder.figure()
    start = recorder.simulation.robot.xy.copy()
    _send(figure, "press", "left")
    for _ in range(10):
        recorder.tick()
    _send(figure, "release", "left")
    after_left = recorder.simulation.robot.xy.copy()
    for _ in range(5):
        recorder.tick()
    assert after_left[0] < start[0] - 0.5  # went left (unless a wall stopped it)
    np.testing.assert_allclose(recorder.simulation.robot.xy, after_left)  # no key: stands


def test_space_pauses_and_enter_ends(recorder):
    figure = recorder.figure()
    _send(figure, "press", " ")
    assert not recorder.tick()
    _send(figure, "press", " ")
    assert recorder.tick()
    _send(figure, "press", "enter")
    assert recorder.ended and not recorder.tick()


def test_saved_file_is_a_trace_with_verb_and_person_that_training_reads(recorder, tmp_path):
    figure = recorder.figure()
    _send(figure, "press", "d")
    for _ in range(40):
        recorder.tick()
    path = recorder.save(tmp_path)
    data = json.loads(path.read_text())
    assert data["verb"] == "retreat" and data["person"] == "person"
    assert data["command"] == "Retreat from the person." and len(data["steps"]) == 41
    assert {"t", "robot", "people"} <= set(data["steps"][0])
    examples = read_demonstrations(tmp_path)
    assert examples[0].kind == "retreat" and examples[0].family == "recorded"
    assert examples[0].figure.shape == (41, 2)
    assert any(e.kind.startswith("retreat~") for e in examples)


def test_several_people_need_a_person():
    scenario = default_scenario()
    doubled = type(scenario)(
        **{**scenario.__dict__, "people": (*scenario.people, _renamed(scenario.people[0]))}
    )
    with pytest.raises(FgnlError, match="--person"):
        DemonstrationRecorder(doubled, "follow")


def _renamed(spec):
    return type(spec)(**{**spec.__dict__, "name": "other"})


def test_cli_plays_a_key_script(tmp_path, capsys):
    out = tmp_path / "demos"
    argv = ["demonstrate", "willow_default", "--verb", "retreat", "--out", str(out)]
    assert main([*argv, "--keys", "a:20 -:5"]) == 0
    assert (out / "retreat-1.json").is_file()
    assert main([*argv, "--keys", "q:3"]) == 2
    assert "--keys" in capsys.readouterr().err


def test_cli_without_a_display_says_to_use_keys(tmp_path, capsys):
    argv = ["demonstrate", "willow_default", "--verb", "go", "--out", str(tmp_path)]
    assert main(argv) == 2  # Agg: no window can open
    assert "--keys" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())
