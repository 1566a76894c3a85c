"""A trace may record every re-plan's wall time and whether it met the deadline."""

from __future__ import annotations

import pytest

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.sim.trace import Trace, TraceStep, trace_from_dict

STEPS = (TraceStep(0.0, (0.0, 0.0)), TraceStep(0.5, (0.5, 0.0)))


def test_replans_survive_the_json_round_trip() -> None:
    replans = ({"t": 0.0, "seconds": 0.03, "deadline_met": True},
               {"t": 0.5, "seconds": 0.2, "deadline_met": False})  # fmt: skip
    trace = Trace("Go.", (), "willow", 0.5, "completed", STEPS, (), replans)
    data = trace.to_json()
    assert data["replans"][1] == {"t": 0.5, "seconds": 0.2, "deadline_met": False}
    assert trace_from_dict(data).replans == replans


def test_a_trace_without_replans_has_no_such_field() -> None:
    data = Trace("Go.", (), "willow", 0.5, "completed", STEPS).to_json()
    assert "replans" not in data
    assert trace_from_dict(data).replans == ()


def test_malformed_replans_are_one_line_errors() -> None:
    data = Trace("Go.", (), "willow", 0.5, "completed", STEPS).to_json()
    data["replans"] = [{"t": 0.0, "seconds": "fast", "deadline_met": True}]
    with pytest.raises(FgnlError, match="trace replans must be a list"):
        trace_from_dict(data)
