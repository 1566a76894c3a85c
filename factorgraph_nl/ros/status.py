"""The JSON status the node publishes and a bag records, and the next goal along a plan.

Examples
--------
>>> import json
>>> json.loads(status_json(t=1.0, status="running", command="Go.", sdcs=[]))["status"]
'running'
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

__all__ = ["STATUS_SCHEMA", "goal_along", "status_json"]

#: The tag of every status message.
STATUS_SCHEMA = "factorgraph_nl/ros-status@1"


def status_json(
    *,
    t: float,
    status: str,
    command: str = "",
    sdcs: Sequence[Mapping[str, Any]] = (),
    groundings: Mapping[int, Mapping[str, str]] | None = None,
    active_sdc: int | None = None,
    reason: str = "",
    error: str = "",
    verdict: str = "",
) -> str:
    """One status as JSON text.

    ``status`` is ``idle`` (no command yet), ``waiting`` (for the map or the robot's pose),
    ``running``, ``completed``, ``timeout``, ``failed`` or ``rejected`` (a bad command:
    ``error`` holds the one-line message). ``groundings`` maps an SDC's index to its
    landmark ``{"kind", "name"}``; ``verdict`` is the judge's summary, when there is one.

    Examples
    --------
    >>> text = status_json(t=0.5, status="rejected", error="nothing matches 'the zoo'")
    >>> json.loads(text)["error"]
    "nothing matches 'the zoo'"
    """
    body: dict[str, Any] = {
        "schema": STATUS_SCHEMA,
        "t": round(float(t), 3),
        "status": status,
        "command": command,
        "sdcs": [dict(s) for s in sdcs],
        "groundings": [
            {"sdc": int(k), "landmark": dict(v)} for k, v in sorted((groundings or {}).items())
        ],
        "active_sdc": active_sdc,
    }
    for key, value in (("reason", reason), ("error", error), ("verdict", verdict)):
        if value:
            body[key] = value
    return json.dumps(body, separators=(",", ":"))


def goal_along(route: np.ndarray, lookahead: float) -> tuple[float, float, float]:
    """The point ``lookahead`` metres along ``route`` (or its end) and the heading there.

    The goal leads the robot along the plan, never off it: a navigator that drives straight
    to the plan's far end would cut corners and run ahead of a person it follows.

    Examples
    --------
    >>> goal_along(np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]]), 3.0)
    (2.0, 1.0, 1.5708)
    >>> goal_along(np.array([[0.0, 0.0], [1.0, 0.0]]), 5.0)
    (1.0, 0.0, 0.0)
    """
    route = np.asarray(route, dtype=float).reshape(-1, 2)
    if len(route) == 1:
        return (float(route[0, 0]), float(route[0, 1]), 0.0)
    steps = np.diff(route, axis=0)
    lengths = np.hypot(steps[:, 0], steps[:, 1])
    left = max(0.0, float(lookahead))
    heading = 0.0
    for start, step, length in zip(route[:-1], steps, lengths, strict=True):
        if length <= 1e-9:
            continue
        heading = math.atan2(step[1], step[0])
        if left <= length:
            xy = start + step * (left / length)
            return (round(float(xy[0]), 6), round(float(xy[1]), 6), round(heading, 4))
        left -= length
    return (float(route[-1, 0]), float(route[-1, 1]), round(heading, 4))
