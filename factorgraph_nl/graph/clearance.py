"""Personal space in the plan: the robot's path keeps clear of everyone it observes.

One factor on ``robot_path`` scores every candidate against every person the robot sees,
named by the command or not, moving as predicted
(:class:`~factorgraph_nl.world.personal_space.PersonalSpace`, given as data in the
graph's evidence). Between two planned states both movers go in a straight line, so the
distance is the closest they come during each step, not only at its ends. Per planned
step of ``dt`` seconds:

- **contact** (closer than :data:`~factorgraph_nl.world.personal_space.CONTACT_DISTANCE`,
  the robot's radius plus a person's body): :data:`CONTACT_COST` nats, more than any
  command's factors can win back, so a plan through a person loses to any plan around
  them. It is a very large finite cost, not ``-inf``: when a person is predicted to walk
  into every path, the plan still exists and the controller's execution rule
  (:mod:`factorgraph_nl.control.personal_space`) keeps the robot clear. Someone already
  closer than contact now counts only where the path brings the robot closer still.
- **crowding** (inside the person's soft margin, Hall's personal zone for a bystander):
  :data:`CROWDING_COST` nats per second at contact, falling quadratically to 0 at the
  margin.

A walking bystander met where the walls leave room to step aside is passed, not walked into
(:func:`clearance_costs`' ``room``): both forecasts run down the middle of a corridor, but
people give way to one another. The command's own people (followed, brought, met,
avoided) keep the plain rule.

A person with several likely futures (one per branch of the way ahead) has one personal
space per future, each weighted by how likely it is: the plan pays the expected cost.
People whose predicted steps stay a margin away from everywhere a candidate can be
during those steps are skipped without scoring the candidates one by one (their cost is
0 exactly).

Examples
--------
>>> import numpy as np
>>> from factorgraph_nl.world.personal_space import PersonalSpace
>>> robot = np.array([[[0.0, 0.0], [2.0, 0.0], [4.0, 0.0]],     # through the bystander
...                   [[0.0, 0.0], [2.0, 1.5], [4.0, 0.0]]])    # around them
>>> costs = clearance_costs(robot, {"kim": PersonalSpace(np.tile([2.0, 0.0], (3, 1)))}, dt=1.0)
>>> bool(costs[0] >= CONTACT_COST > costs[1] >= 0.0)
True
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.graph.couplings import robot_dependent_column
from factorgraph_nl.graph.factors import Factor
from factorgraph_nl.world.personal_space import (
    CONTACT_DISTANCE,
    PERSON_BODY_RADIUS,
    PERSONAL_CLOSE,
    ROBOT_RADIUS,
    PersonalSpace,
)

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph

__all__ = [
    "CONTACT_COST",
    "CROWDING_COST",
    "PASSING",
    "ClearanceFactor",
    "clearance_costs",
    "command_people_spaces",
    "passing_room",
]

#: Nats per planned step in contact with someone: far above the range of every other
#: factor (a verb or relation scores a few nats), so no command outweighs touching.
CONTACT_COST = 100.0
#: m: how far apart a robot and a walker pass where there is room (Hall's personal zone,
#: its close phase): a meeting with room for that is planned as a pass, not as contact.
PASSING = PERSONAL_CLOSE
#: m/s: a person moving faster than this during a step is walking, and steps aside.
WALKING = 0.2
#: Cosine of the angle between the robot's and a walker's steps above which the robot is
#: overtaking them (within 60 degrees of the same way).
OVERTAKING = 0.5
#: Nats per second spent at contact distance inside someone's margin (quadratic to 0 at
#: the margin's edge): about what a verb pays for a clearly worse example, so the plan
#: gives way where it can and crowds where the command needs it to.
CROWDING_COST = 2.0


def _closest_during_steps(robot: np.ndarray, person: np.ndarray) -> np.ndarray:
    """(N, F - 1) closest distance during each step, both (N, F, 2) moving straight at
    constant speed."""
    relative = robot - person
    start, change = relative[:, :-1], np.diff(relative, axis=1)
    moved = np.einsum("ntd,ntd->nt", change, change)
    along = -np.einsum("ntd,ntd->nt", start, change) / np.where(moved > 0, moved, 1.0)
    along = np.clip(np.where(moved > 0, along, 0.0), 0.0, 1.0)
    return np.linalg.norm(start + along[..., None] * change, axis=-1)


def _aligned(states: np.ndarray, steps: int) -> np.ndarray:
    """``states`` (F, 2) or (N, F, 2) cut or padded (standing at the last) to ``steps``."""
    states = np.asarray(states, dtype=float)
    if states.ndim == 2:
        states = states.reshape(-1, 2)
    if states.shape[-2] >= steps:
        return states[..., :steps, :]
    pad = np.repeat(states[..., -1:, :], steps - states.shape[-2], axis=-2)
    return np.concatenate([states, pad], axis=-2)


def clearance_costs(
    robot: np.ndarray,
    spaces: Mapping[str, PersonalSpace],
    *,
    dt: float,
    room: Callable[[np.ndarray], np.ndarray] | None = None,
) -> np.ndarray:
    """The contact and crowding cost (nats, >= 0) of each robot future (N, F, 2).

    ``robot[:, 0]`` is the robot's current state; each person's ``states`` start at the
    same step, (F, 2), or (N, F, 2) for someone whose motion depends on the robot's (one
    row per robot future: a person who comes along behind it).

    ``room`` gives the distance (m) from points (..., 2) to the nearest wall. With it, a
    person met where there is room to step aside is passed, not walked into: both
    predictions run down the middle of the corridor, but people passing one another give
    way (as the simulated ones do, :mod:`factorgraph_nl.sim.local_motion`). Such a meeting
    counts as coming :data:`PASSING` apart, or as far apart as the walls allow
    (:func:`passing_room`), whichever is less. Someone standing (slower than
    :data:`WALKING`) is not passed: they do not step aside, and the robot's route runs
    through them. Nor is a walker the robot would overtake (going within 60 degrees of its
    way): they do not see it coming.

    Examples
    --------
    >>> from factorgraph_nl.world.personal_space import PersonalSpace
    >>> still = np.zeros((1, 3, 2))
    >>> walker = PersonalSpace(np.array([[3.0, 0.0], [1.5, 0.0], [0.0, 0.0]]))
    >>> bool(clearance_costs(still, {"a": walker}, dt=1.0)[0] >= CONTACT_COST)  # walked into
    True
    >>> clearance_costs(still, {"a": PersonalSpace(np.full((3, 2), 9.0))}, dt=1.0).tolist()
    [0.0]
    """
    robot = np.asarray(robot, dtype=float)
    n, steps = robot.shape[:2]
    total = np.zeros(n)
    if steps < 2:
        return total
    # Where any candidate can be during each step (the box round both ends of every
    # candidate's step): a person whose own step stays a margin from it costs nothing.
    low = np.minimum(robot[:, :-1], robot[:, 1:]).min(axis=0)  # (F - 1, 2)
    high = np.maximum(robot[:, :-1], robot[:, 1:]).max(axis=0)
    for space in spaces.values():
        person = _aligned(space.states, steps)
        if not np.isfinite(person).all():
            continue
        margin = max(float(space.soft_margin), CONTACT_DISTANCE + 1e-6)
        if person.ndim == 2 and _apart(low, high, person) >= margin:
            continue
        person = np.broadcast_to(person, robot.shape)
        during = _closest_during_steps(robot, person)  # (N, F - 1)
        if room is not None:
            during = _passed(robot, person, during, room, margin, dt)
        now = np.linalg.norm(robot[:, 0] - person[:, 0], axis=-1)  # (N,)
        # Someone already within contact: only coming closer still is contact.
        limit = np.minimum(CONTACT_DISTANCE, now - 1e-6)[:, None]
        cost = CONTACT_COST * (during < limit).sum(axis=1)
        depth = (margin - np.clip(during, CONTACT_DISTANCE, margin)) / (margin - CONTACT_DISTANCE)
        cost = cost + CROWDING_COST * dt * (depth**2).sum(axis=1)
        total += float(space.weight) * cost
    return total


def passing_room(room: Callable[[np.ndarray], np.ndarray], where: np.ndarray) -> np.ndarray:
    """How far apart (m, centre to centre) a robot and a walker can pass at ``where``
    (..., 2), the walls ``room`` (distance to the nearest one) away: both step aside, to
    the walls at most, so twice the room less the robot's radius and the person's body.

    Examples
    --------
    The middle of a 2.2 m corridor (1.1 m from either wall): 1.75 m apart.

    >>> corridor = lambda xy: np.full(np.shape(xy)[:-1], 1.1)
    >>> passing_room(corridor, np.zeros((1, 2))).round(2)
    array([1.75])
    """
    return 2.0 * np.asarray(room(where), dtype=float) - ROBOT_RADIUS - PERSON_BODY_RADIUS


def _passed(robot, person, during, room, margin: float, dt: float) -> np.ndarray:
    """``during`` with meetings a walker and the robot have room to pass in counted as
    :data:`PASSING` apart (or what the walls allow)."""
    rows, cols = np.nonzero(during < min(PASSING, margin))
    if not len(rows):
        return during
    # only the close steps are looked at: most of (N, F - 1) is far from everyone
    step = person[rows, cols + 1] - person[rows, cols]
    ahead = robot[rows, cols + 1] - robot[rows, cols]
    pace, drive = np.linalg.norm(step, axis=-1), np.linalg.norm(ahead, axis=-1)
    # Someone walking the robot's way is overtaken, and does not see it coming: no pass.
    kept = (pace > WALKING * dt) & (np.einsum("kd,kd->k", ahead, step) <= OVERTAKING * drive * pace)
    if not kept.any():
        return during
    rows, cols = rows[kept], cols[kept]
    middle = 0.25 * (
        robot[rows, cols] + robot[rows, cols + 1] + person[rows, cols] + person[rows, cols + 1]
    )
    out = during.copy()
    out[rows, cols] = np.maximum(out[rows, cols], np.minimum(passing_room(room, middle), PASSING))
    return out


def command_people_spaces(
    graph: GroundingGraph, spaces: Mapping[str, PersonalSpace]
) -> tuple[dict[str, PersonalSpace], dict[str, PersonalSpace]]:
    """``spaces`` split into the command's own people's (those with a ``person_path``
    variable) and everyone else's. A bystander's other likely futures are keyed
    ``name#k`` (:func:`~factorgraph_nl.candidates.personal_spaces.personal_spaces`).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> mine, others = command_people_spaces(g, {"by#2": None, **{
    ...     name: None for name in g.evidence.person_paths}})
    >>> sorted(mine) == sorted(g.evidence.person_paths), list(others)
    (True, ['by#2'])
    """
    own = set(graph.evidence.person_paths)
    mine = {key: space for key, space in spaces.items() if key.split("#")[0] in own}
    return mine, {key: space for key, space in spaces.items() if key not in mine}


def _apart(low: np.ndarray, high: np.ndarray, person: np.ndarray) -> float:
    """The least distance, over the steps, between the robot's box and the person's step."""
    near = np.minimum(person[:-1], person[1:])
    far = np.maximum(person[:-1], person[1:])
    gap = np.maximum(0.0, np.maximum(near - high, low - far))  # (F - 1, 2) per axis
    return float(np.hypot(gap[:, 0], gap[:, 1]).min())


@dataclass(frozen=True)
class ClearanceFactor(Factor):
    """The robot's path against everyone observed: minus :func:`clearance_costs`.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> clearance = next(f for f in g.factors if f.name == "clearance.robot_path")
    >>> clearance.kind, g.log_table(clearance).shape == (len(g.evidence.robot),)
    ('prior', True)
    """

    def compute(self, graph: GroundingGraph) -> np.ndarray:
        paths = graph.paths(self.variables[0])
        spaces = dict(getattr(graph.evidence, "personal_spaces", {}) or {})
        for name, space in spaces.items():
            # Someone who comes along behind the robot moves with each robot path: against
            # their independent forecast, every stop in front of a person being brought
            # would count as being walked into. (A pursuer keeps the forecast: someone taken
            # for one may only be walking down the corridor towards the robot.)
            variable = f"person_path[{name}]"
            coupling = graph.evidence.person_couplings.get(variable)
            if not getattr(coupling, "replaces_forecast", False):
                continue
            coupled = robot_dependent_column(graph, variable)
            if coupled is not None:
                states = coupled[1][:, paths.history_steps - 1 :]
                spaces[name] = PersonalSpace(states, space.soft_margin, space.weight)
        future = paths.states[:, paths.history_steps - 1 :]
        # Bystanders step aside for a robot they meet (a pass, not contact); the command's
        # own people keep the plain rule: a follower does not pass the person it follows.
        world = graph.world
        room = world.roadmap.clearance_at if world is not None else None
        mine, others = command_people_spaces(graph, spaces)
        costs = clearance_costs(future, mine, dt=paths.dt)
        return 0.0 - costs - clearance_costs(future, others, dt=paths.dt, room=room)
