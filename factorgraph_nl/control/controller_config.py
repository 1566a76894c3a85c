"""The controller's settings and records: its configuration, re-plans, switches, outcomes.

Kept apart from :mod:`factorgraph_nl.control.controller`, which holds the loop, and
:mod:`factorgraph_nl.control.clause_rules`, which decides when a clause is done.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from factorgraph_nl.control.planning import DEFAULT_BACKEND
from factorgraph_nl.errors import FgnlError
from factorgraph_nl.sdc import SDC
from factorgraph_nl.world.path_config import CandidateConfig

__all__ = [
    "CONTROLLER_CANDIDATES",
    "DESTINATION_VERBS",
    "FUTURES",
    "LEADING_VERBS",
    "ControllerConfig",
    "Outcome",
    "Replan",
    "RunFailureError",
    "Switch",
    "is_standing_order",
]

#: Verbs whose event is the person's own motion: their clause is not done until the person
#: has moved ``lead_distance`` since it began (nobody has been followed yet). A verb that
#: collects its landmark (bring) waits for the collecting instead (``Controller._still``).
LEADING_VERBS = frozenset({"follow"})

#: How people's futures enter a plan: averaged out of the tables (expected cost,
#: :mod:`factorgraph_nl.control.expected_futures`) or searched jointly with the robot's path.
FUTURES = ("expected", "joint")

#: Verbs whose destination clause is part of the event: it is active from the start
#: ("bring the visitor | to the lounge"; "avoid Maria | on your way to the copy room" is a
#: way of going there, not a wait for Maria to leave first; "meet me | in the living room"
#: says where the meeting happens, not where to go after it).
DESTINATION_VERBS = frozenset({"bring", "avoid", "meet"})

#: The candidate budget of the controller's graphs: 1 s states, a 20 s horizon.
CONTROLLER_CANDIDATES = CandidateConfig(
    depth=6, max_paths=250, horizon_seconds=20.0, history_seconds=60.0, max_person_paths=8
)


@dataclass(frozen=True)
class ControllerConfig:
    """How the controller re-plans and decides that a clause is done (module docstring).

    Examples
    --------
    >>> ControllerConfig().replan_period, ControllerConfig().inflection_k
    (1.0, 3)
    >>> ControllerConfig().deadline
    0.1

    ``deadline`` is the wall time (s) a re-plan should take: every re-plan records whether
    it met it (:attr:`Replan.deadline_met`). With ``anytime=True`` the deadline also bounds
    the search: it gets what is left of the deadline once the graph is built, and the
    backend (every one is anytime) returns the best plan it has found by then. That makes
    the plans depend on the machine's speed and load, so it is off by default (runs,
    evaluations and tests give the same result on any machine).
    """

    replan_period: float = 1.0
    deadline: float | None = 0.1
    anytime: bool = False
    inflection_k: int = 3
    inflection_rise: float = 0.5
    backend: str = DEFAULT_BACKEND
    candidates: CandidateConfig = field(default_factory=lambda: CONTROLLER_CANDIDATES)
    earlier_sdcs: int = 3
    tolerance: float = 0.1
    stay_margin: float = 1.0
    settle_margin: float = 2.5
    arrive_replans: int = 2
    still_seconds: float = 3.0
    still_distance: float = 0.3
    lead_distance: float = 2.0
    prediction_margin: float = 0.5
    hysteresis: float = 1.0
    futures: str = "expected"
    max_horizon: float = 60.0
    #: Seconds planned ahead once someone the robot keeps away from walks after it (None:
    #: the usual horizon). A dead end 20 s ahead is a trap only a pursuer arriving later
    #: springs; 40 s kept willow_avoid clear, but made avoid_aws_try_bob dither into Bob's
    #: way, so it is off by default (docs/closed_loop.md).
    pursuit_horizon: float | None = None
    stall_replans: int = 30
    #: How far (m) the robot's people sensor sees: where to look for someone it was told
    #: of but has not seen (control/person_search.py). A property of the robot, not the run.
    sensor_range: float = 10.0
    #: A clause that stalls is planned afresh this many times before the run fails.
    stall_retries: int = 1
    budget: Any = None

    def __post_init__(self) -> None:
        for name in ("replan_period", "deadline"):
            value = getattr(self, name)
            if value is None and name == "deadline":
                continue
            if not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
                raise FgnlError(
                    f"{name} must be a positive number of seconds",
                    value=value,
                    fix=f"give {name} > 0"
                    + (", or None for no deadline" if name == "deadline" else ""),
                )
        if self.futures not in FUTURES:
            raise FgnlError(
                "unknown way to plan against people's futures",
                value=self.futures,
                choices=list(FUTURES),
                fix="use 'expected' (average them out) or 'joint' (the paper's joint search)",
            )


@dataclass(frozen=True)
class Replan:
    """One planning step: when, which clause, the plan's cost and how long it took.

    Examples
    --------
    >>> Replan(1.0, 0, 3.5, 3.9, "stay", 0.01).stay_cost
    3.9

    ``note`` says when the chosen backend refused the graph and the fallback planned.
    """

    t: float
    active_sdc: int
    cost: float
    stay_cost: float
    robot_path: str
    seconds: float
    groundings: tuple[dict[str, Any], ...] = ()
    note: str = ""
    #: Whether the re-plan ended within the controller's deadline (None: no deadline).
    deadline_met: bool | None = None


@dataclass(frozen=True)
class Switch:
    """The moment a clause was judged done by the model, and by which rule.

    Examples
    --------
    >>> Switch(12.0, 0, "inflection").sdc
    0
    """

    t: float
    sdc: int
    reason: str
    xy: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class Outcome:
    """How a controlled run ended: status ``completed``, ``timeout`` or ``failed``, and why.

    Examples
    --------
    >>> Outcome("failed", "no place, object or person matches 'bob'").status
    'failed'
    """

    status: str
    reason: str = ""


def is_standing_order(sdc: SDC) -> bool:
    """An ``avoid`` clause with no destination: it holds until the run ends.

    Examples
    --------
    >>> from factorgraph_nl.testing import sdc
    >>> is_standing_order(sdc("avoid", None, "the person")), is_standing_order(sdc("go", "to", "a"))
    (True, False)
    """
    return (sdc.verb_name or "") == "avoid" and sdc.relation_name is None


class RunFailureError(Exception):
    """Why a run cannot go on (becomes status ``failed``).

    Examples
    --------
    >>> str(RunFailureError("no plan has a finite cost"))
    'no plan has a finite cost'
    """
