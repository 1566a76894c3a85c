"""fgnl run / fgnl demo: exit statuses, the trace schema, the pictures."""

import json
from pathlib import Path

import pytest

from factorgraph_nl.cli import main
from factorgraph_nl.sim.trace import read_trace

SCENARIO = """\
schema: factorgraph_nl/scenario@1
map: willow
command: "Go to the copy room."
robot: {at: kitchen}
people:
  - name: person
    at: lobby
    behavior: {kind: stay}
limits: {max_time: 40}
seed: 0
"""


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    path = tmp_path_factory.mktemp("run") / "copy.yaml"
    path.write_text(SCENARIO)
    return path


@pytest.fixture(scope="module")
def ran(scenario, tmp_path_factory):
    out = tmp_path_factory.mktemp("out")
    status = main(
        [
            "run",
            "--scenario",
            str(scenario),
            "--trace",
            str(out / "t.json"),
            "--out",
            str(out / "run.png"),
        ]
    )
    return status, out


def test_run_writes_a_trace_that_follows_the_schema(ran):
    status, out = ran
    assert status in (0, 1)
    data = json.loads((out / "t.json").read_text())
    assert data["schema"] == "factorgraph_nl/trace@1"
    assert set(data) >= {"command", "sdcs", "map", "dt", "status", "steps", "groundings"}
    assert data["status"] in ("completed", "timeout", "failed")
    step = data["steps"][0]
    assert set(step) >= {"t", "robot", "people", "active_sdc", "plan_cost"}
    trace = read_trace(out / "t.json")  # the validating reader accepts it
    assert trace.sdcs[0]["verb"] == "go" and trace.map == "willow"
    assert {"sdc": 0, "landmark": {"kind": "place", "name": "copy room"}} in data["groundings"]


def test_run_draws_a_png(ran):
    _, out = ran
    assert (out / "run.png").read_bytes()[1:4] == b"PNG"


def test_exit_status_is_zero_when_the_judge_says_obeyed(ran):
    status, out = ran
    data = json.loads((out / "t.json").read_text())
    from factorgraph_nl.sim.judge import judge

    verdict = judge(read_trace(out / "t.json"))
    expected = 0 if verdict.ok and data["status"] == "completed" else 1
    assert status == expected


def test_bad_picture_suffix_is_bad_input(scenario, tmp_path, capsys):
    assert main(["run", "--scenario", str(scenario), "--out", str(tmp_path / "x.jpg")]) == 2
    assert "unknown picture format" in capsys.readouterr().err
    assert not (tmp_path / "x.jpg").exists()


def test_unknown_backend_is_bad_input(scenario, capsys):
    assert main(["run", "--scenario", str(scenario), "--backend", "bfs"]) == 2
    assert "unknown backend 'bfs'" in capsys.readouterr().err


def test_missing_scenario_is_bad_input(tmp_path, capsys):
    assert main(["run", "--scenario", str(tmp_path / "nope.yaml")]) == 2
    assert "scenario file not found" in capsys.readouterr().err


def test_unknown_person_is_bad_input_before_the_run(scenario, tmp_path, capsys):
    trace = tmp_path / "t.json"
    assert main(["run", "Follow Bob.", "--scenario", str(scenario), "--trace", str(trace)]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert "nothing in the world matches 'bob'" in line and "fix:" in line
    assert not trace.exists()


def test_gif_animation(scenario, tmp_path):
    out = tmp_path / "run.gif"
    main(["run", "Go to the lobby.", "--scenario", str(scenario), "--out", str(out)])
    assert Path(out).read_bytes()[:3] == b"GIF"


def test_a_command_of_only_unmodelled_verbs_is_bad_input(scenario, tmp_path, capsys):
    trace = tmp_path / "t.json"
    assert main(["run", "Dance.", "--scenario", str(scenario), "--trace", str(trace)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown verb 'dance'" in err[0] and "follow" in err[0]
    assert not trace.exists()


def test_run_numbers_clauses_from_one_throughout(scenario, capsys):
    # As fgnl parse, fgnl graph and the paper do: "SDC 1", and the stop reason and the
    # verdict name SDC 1 too (the controller's own reason says "clause 0 arrived").
    main(["run", "--scenario", str(scenario)])
    lines = capsys.readouterr().out.splitlines()
    assert any(line.strip().startswith("SDC 1:") for line in lines)
    assert not any(line.strip().startswith("SDC 0:") for line in lines)
    stopped = next(line for line in lines if line.startswith("run stopped:"))
    assert "(SDC 1 " in stopped and "clause 0" not in stopped
    assert "completed" not in stopped  # the stop is not the verdict
    verdict = lines.index(next(line for line in lines if line.startswith("verdict:")))
    assert lines[verdict + 1].strip().startswith("SDC 1 ")


def test_run_says_when_the_chosen_backend_was_replaced(scenario, capsys, refusing_backend):
    # A person-path verb: the "picky" backend refuses every re-plan, enumerate plans them.
    main(["run", "Go to the person.", "--scenario", str(scenario), "--backend", refusing_backend])
    out = capsys.readouterr().out
    main(["run", "Go to the copy room.", "--scenario", str(scenario), "--backend", "picky"])
    plain = capsys.readouterr().out
    main(["run", "Go to the person.", "--scenario", str(scenario), "--backend", "max_product"])
    planned = capsys.readouterr().out
    note = next((line for line in out.splitlines() if line.startswith("note:")), "")
    replans = int(out.split("re-plans ")[1].split(",")[0])
    assert note.startswith(f"note: {replans} of {replans} re-plans: picky refused")
    assert "planned with enumerate" in note
    assert "note:" not in plain  # "go to the copy room" decomposes: picky planned it
    assert "note:" not in planned  # max_product plans every graph
