"""The trace file a closed-loop run writes (docs/formats.md, schema ``factorgraph_nl/trace@1``).

A trace is everything the judge needs to decide whether a run obeyed its command: the
command and its SDCs (as ``fgnl parse --json`` prints them), the map, the fixed simulation
step, one entry per simulation step with the robot's and every person's position, and the
landmark groundings the planner chose.

A step may also hold ``seen``: the names of the people the robot saw at that step (written
when the scenario has ``perception:``; older traces have none, and still load).

A person who has vanished (a scenario's ``vanish_at``) is left out of ``people`` at the
steps after it vanished; :meth:`Trace.person_xy` gives NaN there. Extra keys in the file are
kept out of the dataclasses but never rejected, so later versions may add optional fields.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.fileio.outputs import atomic_output

__all__ = [
    "GROUNDING_KINDS",
    "SCHEMA",
    "STATUSES",
    "Grounding",
    "PlannedRoute",
    "Trace",
    "TraceError",
    "TraceStep",
    "read_trace",
    "trace_from_dict",
    "write_trace",
]

#: The schema tag every trace file starts with.
SCHEMA = "factorgraph_nl/trace@1"
#: How a run can end.
STATUSES: tuple[str, ...] = ("completed", "timeout", "failed")
#: What a landmark can be grounded to.
GROUNDING_KINDS: tuple[str, ...] = ("place", "object", "person")
_SDC_KEYS = ("figure", "verb", "relation", "landmark")


def _sdc_fields(sdc: Any) -> dict[str, Any]:
    # The four fields, and the optional condition ("until Tom arrives") when there is one.
    fields = {key: sdc.get(key) for key in _SDC_KEYS}
    if sdc.get("condition"):
        fields["condition"] = sdc["condition"]
    return fields


class TraceError(FgnlError):
    """A trace file that breaks the ``factorgraph_nl/trace@1`` schema.

    Examples
    --------
    >>> print(TraceError("unknown schema", value="trace@0", choices=[SCHEMA],
    ...                  fix="rewrite it", source="run.json"))
    unknown schema 'trace@0' (in run.json); valid choices: factorgraph_nl/trace@1; fix: rewrite it
    >>> try:
    ...     read_trace("/nonexistent/run.json")
    ... except TraceError as err:
    ...     print(err)
    trace file not found '/nonexistent/run.json'; fix: check the path
    """


@dataclass(frozen=True)
class TraceStep:
    """One simulation step: time, robot position, people's positions, active SDC, plan cost,
    and (with perception on) the names of the people the robot saw.

    Examples
    --------
    >>> step = TraceStep(0.5, (1.0, 2.0), {"person": (3.0, 2.0)}, active_sdc=0)
    >>> step.to_json()["people"]
    {'person': [3.0, 2.0]}
    """

    t: float
    robot: tuple[float, float]
    people: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    active_sdc: int = 0
    plan_cost: float | None = None
    seen: tuple[str, ...] | None = None

    def to_json(self) -> dict[str, Any]:
        """The step as the JSON object of the trace format (docs/formats.md).

        A non-finite plan cost (no plan) is written as ``None``, since JSON has no infinity;
        ``seen`` is written only when it is known.

        Examples
        --------
        >>> TraceStep(1.0, (2, 3), {"bob": (1, 1)}, active_sdc=1, plan_cost=-3.25).to_json()
        {'t': 1.0, 'robot': [2.0, 3.0], 'people': {'bob': [1.0, 1.0]}, 'active_sdc': 1,
         'plan_cost': -3.25}
        >>> TraceStep(1.0, (2.0, 3.0), plan_cost=float("inf")).to_json()["plan_cost"] is None
        True
        """
        cost = self.plan_cost
        out: dict[str, Any] = {
            "t": float(self.t),
            "robot": [float(self.robot[0]), float(self.robot[1])],
            "people": {name: [float(x), float(y)] for name, (x, y) in self.people.items()},
            "active_sdc": int(self.active_sdc),
            "plan_cost": None if cost is None or not math.isfinite(cost) else float(cost),
        }
        if self.seen is not None:
            out["seen"] = list(self.seen)
        return out


@dataclass(frozen=True)
class Grounding:
    """What the landmark of SDC number ``sdc`` was grounded to: a place, object or person.

    Examples
    --------
    >>> Grounding(0, "place", "kitchen").to_json()
    {'sdc': 0, 'landmark': {'kind': 'place', 'name': 'kitchen'}}
    """

    sdc: int
    kind: str
    name: str

    def to_json(self) -> dict[str, Any]:
        """The grounding as the JSON object of the trace format (docs/formats.md).

        Examples
        --------
        >>> Grounding(1, "person", "bob").to_json()
        {'sdc': 1, 'landmark': {'kind': 'person', 'name': 'bob'}}
        """
        return {"sdc": int(self.sdc), "landmark": {"kind": self.kind, "name": self.name}}


@dataclass(frozen=True, eq=False)
class PlannedRoute:
    """A route the robot was given at time ``t``: one re-plan's path (or a detour).

    Kept with a :class:`Trace` in memory (for ``fgnl run --bag``), not in the trace file.

    Examples
    --------
    >>> PlannedRoute(1.0, np.array([[0.0, 0.0], [1.0, 0.0]])).xy.shape
    (2, 2)
    """

    t: float
    xy: np.ndarray


@dataclass(frozen=True)
class Trace:
    """A whole run; see the module docstring for the file format.

    Examples
    --------
    >>> steps = [TraceStep(0.1 * i, (0.1 * i, 0.0), {"bob": (5.0, 0.0)}) for i in range(3)]
    >>> trace = Trace("Go to the kitchen.", ({"figure": "you", "verb": "go",
    ...               "relation": "to", "landmark": "the kitchen"},), "willow", 0.1,
    ...               "completed", tuple(steps), (Grounding(0, "place", "kitchen"),))
    >>> trace.robot_xy()[-1].tolist()
    [0.2, 0.0]
    >>> trace.person_names()
    ['bob']
    """

    command: str
    sdcs: tuple[Mapping[str, str | None], ...]
    map: str
    dt: float
    status: str
    steps: tuple[TraceStep, ...]
    groundings: tuple[Grounding, ...] = ()
    #: Each re-plan (optional): ``{"t", "seconds", "deadline_met"}``, its simulated time,
    #: its wall time and whether it ended within the controller's deadline.
    replans: tuple[Mapping[str, Any], ...] = ()
    #: The routes the robot was given, in order (in memory only: not written to the file).
    plans: tuple[PlannedRoute, ...] = field(default=(), compare=False, repr=False)

    def times(self) -> np.ndarray:
        """The step times, shape (T,).

        Examples
        --------
        >>> steps = (TraceStep(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}), TraceStep(0.5, (0.5, 0.0)))
        >>> trace = Trace("Go.", (), "willow", 0.5, "completed", steps)
        >>> trace.times().tolist()
        [0.0, 0.5]
        """
        return np.array([step.t for step in self.steps], dtype=float)

    def robot_xy(self) -> np.ndarray:
        """The robot's positions, shape (T, 2).

        Examples
        --------
        >>> steps = (TraceStep(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}), TraceStep(0.5, (0.5, 0.0)))
        >>> trace = Trace("Go.", (), "willow", 0.5, "completed", steps)
        >>> trace.robot_xy().shape
        (2, 2)
        """
        return np.array([step.robot for step in self.steps], dtype=float).reshape(-1, 2)

    def person_names(self) -> list[str]:
        """Every person named at some step, sorted.

        Examples
        --------
        >>> steps = (TraceStep(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}), TraceStep(0.5, (0.5, 0.0)))
        >>> trace = Trace("Go.", (), "willow", 0.5, "completed", steps)
        >>> trace.person_names()
        ['bob']
        """
        return sorted({name for step in self.steps for name in step.people})

    def person_xy(self, name: str) -> np.ndarray:
        """A person's positions, shape (T, 2); NaN at steps where they are absent.

        Examples
        --------
        >>> steps = (TraceStep(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}), TraceStep(0.5, (0.5, 0.0)))
        >>> trace = Trace("Go.", (), "willow", 0.5, "completed", steps)
        >>> trace.person_xy("bob").tolist()
        [[1.0, 1.0], [nan, nan]]
        """
        track = np.full((len(self.steps), 2), np.nan)
        for i, step in enumerate(self.steps):
            if name in step.people:
                track[i] = step.people[name]
        return track

    def people_xy(self) -> dict[str, np.ndarray]:
        """Every person's track (see :meth:`person_xy`).

        Examples
        --------
        >>> steps = (TraceStep(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}), TraceStep(0.5, (0.5, 0.0)))
        >>> trace = Trace("Go.", (), "willow", 0.5, "completed", steps)
        >>> list(trace.people_xy())
        ['bob']
        """
        return {name: self.person_xy(name) for name in self.person_names()}

    def to_json(self) -> dict[str, Any]:
        """The whole trace as the JSON object of the trace format (docs/formats.md).

        Examples
        --------
        >>> steps = (TraceStep(0.0, (0.0, 0.0), {"bob": (1.0, 1.0)}), TraceStep(0.5, (0.5, 0.0)))
        >>> trace = Trace("Go.", (), "willow", 0.5, "completed", steps)
        >>> trace.to_json()["schema"]
        'factorgraph_nl/trace@1'
        """
        return {
            "schema": SCHEMA,
            "command": self.command,
            "sdcs": [_sdc_fields(sdc) for sdc in self.sdcs],
            "map": self.map,
            "dt": float(self.dt),
            "status": self.status,
            "steps": [step.to_json() for step in self.steps],
            "groundings": [g.to_json() for g in self.groundings],
            **({"replans": [dict(r) for r in self.replans]} if self.replans else {}),
        }


def write_trace(path: str | Path, trace: Trace) -> None:
    """Write ``trace`` as JSON to ``path`` atomically (never a half-written file).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "run.json"
    >>> trace = Trace("Go.", (), "willow", 0.1, "completed", (TraceStep(0.0, (1.0, 1.0)),))
    >>> write_trace(out, trace)
    >>> read_trace(out) == trace
    True
    """
    _check(trace.to_json(), str(path))  # refuse to write what could not be read back
    text = json.dumps(trace.to_json(), indent=None, separators=(",", ":"))
    with atomic_output(path) as tmp:
        tmp.write_text(text + "\n", encoding="utf-8")


def read_trace(path: str | Path) -> Trace:
    """Read and validate a trace file; raise :class:`TraceError` (one line) when it is bad.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> bad = pathlib.Path(tempfile.mkdtemp()) / "bad.json"
    >>> _ = bad.write_text('{"schema": "factorgraph_nl/trace@9"}')
    >>> try:
    ...     read_trace(bad)
    ... except TraceError as err:
    ...     print(str(err).split(";")[0])
    unknown trace schema 'factorgraph_nl/trace@9' (in .../bad.json)
    """
    source = str(path)
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise TraceError("trace file not found", value=source, fix="check the path") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise TraceError(
            "trace file is not valid JSON",
            value=str(err),
            source=source,
            fix="write it with factorgraph_nl.sim.trace.write_trace",
        ) from None
    return trace_from_dict(data, source=source)


def trace_from_dict(data: Any, *, source: str = "<trace>") -> Trace:
    """Validate a decoded trace JSON object and build a :class:`Trace`.

    Examples
    --------
    >>> trace_from_dict({"schema": SCHEMA, "command": "Go.", "sdcs": [], "map": "willow",
    ...                  "dt": 0.1, "status": "completed", "groundings": [],
    ...                  "steps": [{"t": 0, "robot": [1, 2], "people": {},
    ...                             "active_sdc": 0, "plan_cost": None}]}).robot_xy().tolist()
    [[1.0, 2.0]]
    """
    _check(data, source)
    steps = tuple(
        TraceStep(
            t=float(s["t"]),
            robot=(float(s["robot"][0]), float(s["robot"][1])),
            people={n: (float(xy[0]), float(xy[1])) for n, xy in s.get("people", {}).items()},
            active_sdc=int(s.get("active_sdc", 0)),
            plan_cost=None if s.get("plan_cost") is None else float(s["plan_cost"]),
            seen=None if s.get("seen") is None else tuple(s["seen"]),
        )
        for s in data["steps"]
    )
    groundings = tuple(
        Grounding(int(g["sdc"]), g["landmark"]["kind"], g["landmark"]["name"])
        for g in data.get("groundings", [])
    )
    sdcs = tuple(_sdc_fields(sdc) for sdc in data["sdcs"])
    replans = tuple(
        {"t": float(r["t"]), "seconds": float(r["seconds"]), "deadline_met": r["deadline_met"]}
        for r in data.get("replans", [])
    )
    return Trace(
        command=data["command"],
        sdcs=sdcs,
        map=data["map"],
        dt=float(data["dt"]),
        status=data["status"],
        steps=steps,
        groundings=groundings,
        replans=replans,
    )


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _is_xy(value: Any) -> bool:
    return isinstance(value, Sequence) and len(value) == 2 and all(_is_number(v) for v in value)


def _check(data: Any, source: str) -> None:
    fix = "write traces with factorgraph_nl.sim.trace.write_trace"

    def fail(what: str, value: object = None, choices: Sequence[str] | None = None) -> None:
        raise TraceError(what, value=value, choices=choices, source=source, fix=fix)

    if not isinstance(data, dict):
        fail("trace is not a JSON object", type(data).__name__)
    if data.get("schema") != SCHEMA:
        fail("unknown trace schema", data.get("schema"), [SCHEMA])
    for key in ("command", "sdcs", "map", "dt", "status", "steps"):
        if key not in data:
            fail("trace lacks the field", key)
    if not isinstance(data["command"], str) or not isinstance(data["map"], str):
        fail("trace command and map must be strings")
    if not _is_number(data["dt"]) or data["dt"] <= 0:
        fail("trace dt must be a positive number", data["dt"])
    if data["status"] not in STATUSES:
        fail("unknown trace status", data["status"], STATUSES)
    if not isinstance(data["sdcs"], list) or not all(isinstance(s, dict) for s in data["sdcs"]):
        fail("trace sdcs must be a list of objects")
    for k, sdc in enumerate(data["sdcs"]):
        for key in _SDC_KEYS:
            if sdc.get(key) is not None and not isinstance(sdc[key], str):
                fail(f"sdc {k} field {key} must be a string or null", sdc[key])
    steps = data["steps"]
    if not isinstance(steps, list) or not steps:
        fail("trace steps must be a non-empty list")
    previous = -math.inf
    for i, step in enumerate(steps):
        if not isinstance(step, dict):
            fail(f"step {i} is not an object")
        if not _is_number(step.get("t")) or step["t"] < previous:
            fail(f"step {i} time is missing or goes backwards", step.get("t"))
        previous = step["t"]
        if not _is_xy(step.get("robot")):
            fail(f"step {i} robot must be [x, y]", step.get("robot"))
        people = step.get("people", {})
        if not isinstance(people, dict) or not all(_is_xy(xy) for xy in people.values()):
            fail(f"step {i} people must map names to [x, y]", people)
        active = step.get("active_sdc", 0)
        if not isinstance(active, int) or isinstance(active, bool) or active < 0:
            fail(f"step {i} active_sdc must be a non-negative integer", active)
        cost = step.get("plan_cost")
        if cost is not None and not _is_number(cost):
            fail(f"step {i} plan_cost must be a number or null", cost)
        seen = step.get("seen")
        if seen is not None and (
            not isinstance(seen, list) or not all(isinstance(n, str) for n in seen)
        ):
            fail(f"step {i} seen must be a list of names or null", seen)
    replans = data.get("replans", [])
    if not isinstance(replans, list) or not all(
        isinstance(r, dict)
        and _is_number(r.get("t"))
        and _is_number(r.get("seconds"))
        and isinstance(r.get("deadline_met"), bool)
        for r in replans
    ):
        fail("trace replans must be a list of {t, seconds, deadline_met}")
    groundings = data.get("groundings", [])
    if not isinstance(groundings, list):
        fail("trace groundings must be a list")
    for g in groundings:
        landmark = g.get("landmark") if isinstance(g, dict) else None
        if not isinstance(landmark, dict) or not isinstance(g.get("sdc"), int):
            fail("grounding must be {sdc: int, landmark: {kind, name}}", g)
        if landmark.get("kind") not in GROUNDING_KINDS:
            fail("unknown grounding kind", landmark.get("kind"), GROUNDING_KINDS)
        if not isinstance(landmark.get("name"), str):
            fail("grounding name must be a string", landmark.get("name"))
