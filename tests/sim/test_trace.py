"""The trace file: exact JSON layout (docs/formats.md), round trip, one-line validation errors."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from _sim_helpers import sdc, world_places

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.sim.judge import judge
from factorgraph_nl.sim.trace import (
    SCHEMA,
    Grounding,
    Trace,
    TraceError,
    TraceStep,
    read_trace,
    write_trace,
)


def make_trace() -> Trace:
    steps = [
        TraceStep(0.5 * i, (1.0 * i, 0.0), {"visitor": (20.0, 0.0)} if i < 3 else {}, 0, 2.5)
        for i in range(12)
    ]
    return Trace(
        command="Go to the kitchen.",
        sdcs=(sdc("go", "to", "the kitchen"),),
        map="willow",
        dt=0.5,
        status="completed",
        steps=tuple(steps),
        groundings=(Grounding(0, "place", "kitchen"),),
    )


def test_json_layout_is_exactly_the_design(tmp_path: Path) -> None:
    out = tmp_path / "run.json"
    write_trace(out, make_trace())
    data = json.loads(out.read_text())
    assert list(data) == [
        "schema", "command", "sdcs", "map", "dt", "status", "steps", "groundings",
    ]  # fmt: skip
    assert data["schema"] == SCHEMA == "factorgraph_nl/trace@1"
    assert data["sdcs"] == [
        {"figure": "you", "verb": "go", "relation": "to", "landmark": "the kitchen"}
    ]
    assert data["steps"][0] == {
        "t": 0.0,
        "robot": [0.0, 0.0],
        "people": {"visitor": [20.0, 0.0]},
        "active_sdc": 0,
        "plan_cost": 2.5,
    }
    assert data["steps"][5]["people"] == {}  # vanished: left out
    assert data["groundings"] == [{"sdc": 0, "landmark": {"kind": "place", "name": "kitchen"}}]


def test_round_trip_and_arrays(tmp_path: Path) -> None:
    out = tmp_path / "run.json"
    trace = make_trace()
    write_trace(out, trace)
    back = read_trace(out)
    assert back == trace
    track = back.person_xy("visitor")
    assert track[:3].tolist() == [[20.0, 0.0]] * 3 and np.isnan(track[3:]).all()
    assert back.robot_xy()[-1].tolist() == [11.0, 0.0]


def test_judge_works_on_a_trace_file_alone(tmp_path: Path) -> None:
    out = tmp_path / "run.json"
    write_trace(out, make_trace())
    verdict = judge(read_trace(out), places=world_places())
    assert verdict.ok and verdict.clauses[0].satisfied_step == 10  # x = 10 at step 10


def _bad(tmp_path: Path, mutate) -> str:
    data = make_trace().to_json()
    mutate(data)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(TraceError) as err:
        read_trace(path)
    message = str(err.value)
    assert "\n" not in message and "bad.json" in message
    return message


def test_validation_errors_are_one_line_and_name_the_problem(tmp_path: Path) -> None:
    assert "'factorgraph_nl/trace@2'" in _bad(
        tmp_path, lambda d: d.update(schema="factorgraph_nl/trace@2")
    )
    assert "lacks the field 'steps'" in _bad(tmp_path, lambda d: d.pop("steps"))
    assert "unknown trace status 'done'" in _bad(tmp_path, lambda d: d.update(status="done"))
    assert "completed, failed, timeout" in _bad(tmp_path, lambda d: d.update(status="done"))
    assert "step 2 robot" in _bad(tmp_path, lambda d: d["steps"][2].update(robot=[1.0]))
    assert "step 4 time" in _bad(tmp_path, lambda d: d["steps"][4].update(t=-1.0))
    assert "dt" in _bad(tmp_path, lambda d: d.update(dt=0))
    assert "grounding kind 'thing'" in _bad(
        tmp_path, lambda d: d["groundings"][0]["landmark"].update(kind="thing")
    )
    assert "people" in _bad(tmp_path, lambda d: d["steps"][0].update(people={"a": "x"}))


def test_not_json_and_missing_file(tmp_path: Path) -> None:
    path = tmp_path / "x.json"
    path.write_text("{not json")
    with pytest.raises(TraceError, match="not valid JSON"):
        read_trace(path)
    with pytest.raises(TraceError, match="not found"):
        read_trace(tmp_path / "missing.json")
    assert issubclass(TraceError, FgnlError)


def test_write_refuses_an_invalid_trace_and_leaves_no_file(tmp_path: Path) -> None:
    bad = Trace("x", (), "willow", 0.1, "exploded", (TraceStep(0.0, (0.0, 0.0)),))
    with pytest.raises(TraceError):
        write_trace(tmp_path / "out.json", bad)
    assert list(tmp_path.iterdir()) == []
