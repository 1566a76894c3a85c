"""Seeded, realistic perturbations of a scenario: is 100% on the corpus overfit?

``fgnl evaluate --perturb N`` runs every corpus scenario N more times, each copy changed a
little the way a second take of the same situation would differ:

- every person's walking speed (``walk_to``, ``waypoints``, ``approach_robot``, ``wander``;
  unset means the default 0.8 m/s) is scaled by U[0.85, 1.15] and capped at 1.0 m/s, so a
  followed person and a person who is brought stay slower than the robot's 1.2 m/s;
  ``follow_robot`` keeps its speed (it is the robot's);
- every ``walk_to`` / ``waypoints`` / ``approach_robot`` delay grows by U[0, 3] s (the
  simulator honours delays of ``walk_to`` and ``waypoints``; ``approach_robot`` starts at once);
- the robot's and every person's start moves to a random point within 1.5 m of where it was
  (a place start first resolves to its point, as the simulator resolves it);
- the scenario's seed is replaced by a derived one;
- a crowd of U{0..20} bystanders wanders between the map's places (``crowd:``, with a
  derived seed; a scenario's own crowd is kept), and the robot sees people through
  perception (range 10 m, σ 0.1 m, drop-outs on 5% of the steps; ``perception:``, unless the
  scenario sets its own).

The moves are kept *realistic, not adversarial* by rules that keep the scenario winnable:

- a new start is in the roadmap's free space (the robot's 0.3 m disc fits there) and connected
  to the roadmap, the straight step from the old start to it stays on floor the robot can
  reach (free cells, for a person who started nearer a wall than the robot could): no jumping
  through a wall; and it lies in exactly the same places as the old start (a start
  given as ``at: kitchen`` stays in the kitchen; one given by ``xy`` stays in, or out of, the
  places it was in or out of); it is also open floor: at least 0.6 m from the nearest
  obstacle, or as far as the old start was if that is less (a person wedged between desks
  is not a second take of "the person in the cubicles", and there a simulated follower can
  get stuck);
- each person's start distance to the robot stays within ±20% of the original (or ±1 m, if
  that is more: a person who started beside the robot may start a metre away), and a person
  who started farther than the *separation* (3 m, or the judge's meet-start or avoid distance
  if larger) from the robot still does: a meet or avoid scenario is never lost at step 0;
- no two of them (robot or people) start closer than 0.8 m (the scenario files sometimes put
  two starts in one place, which resolves to one point);
- when someone walks to a destination (``walk_to``, ``waypoints``), the time limit grows with
  the slowest such walker's slow-down and added delay (plus the time the robot needs for
  1.5 m at top speed), so the walk still fits in it; otherwise it stays (a longer limit would
  only lengthen a chase by an ``approach_robot`` person, making the copy harder, not fairer).

All the starts are drawn together; a draw that breaks a rule is drawn again (up to
``attempts`` times; after that the starts stay where they were, speeds and delays still
change). Everything comes from one numpy Generator: :func:`variant_rng` makes it from the
scenario's id, a seed and the copy's index, so the same triple gives the same copy.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from factorgraph_nl.errors import ScenarioError

__all__ = ["Perturbation", "perturb_scenario", "variant_rng"]

_KINDS_WITH_SPEED = ("walk_to", "waypoints", "approach_robot", "wander")
_KINDS_WITH_DELAY = ("walk_to", "waypoints", "approach_robot")
_KINDS_WITH_DESTINATION = ("walk_to", "waypoints")
_CANDIDATES = 32  # points drawn at once when looking for one new start


def _sensor() -> Any:
    from factorgraph_nl.sim.perception import PerceptionSpec

    return PerceptionSpec(range=10.0, noise=0.1, dropout=0.05)


_DEFAULT_SENSOR = _sensor()


@dataclass(frozen=True)
class Perturbation:
    """How much a perturbed copy may differ from its scenario (see the module docstring).

    Parameters
    ----------
    speed_scale : (float, float)
        A person's speed is multiplied by a factor drawn uniformly from this range.
    max_person_speed : float
        m/s; scaled speeds are capped here (below the robot's 1.2 m/s).
    delay_shift : (float, float)
        s added to a delay, drawn uniformly from this range.
    start_radius : float
        m; how far a start may move.
    distance_tolerance : float
        A person's start distance to the robot stays within this fraction of the original...
    distance_slack : float
        ... or within this many metres of it, if that is more (people who started side by
        side may start a little apart).
    separation : float
        m; a person who started farther than this (or the judge's meet-start / avoid distance
        if larger) from the robot still starts farther.
    min_gap : float
        m at least between any two starts, robot or person (discs do not overlap).
    min_clearance : float
        m from a new start to the nearest obstacle (or the old start's clearance, if less).
    stretch_limits : bool
        Whether ``max_time`` grows with the slow-down and the delays of people who walk to
        a destination.
    attempts : int
        Joint draws of the starts before keeping the original starts.
    crowd : (int, int)
        Bystanders added: a whole number drawn uniformly from this range, ends included
        (``(0, 0)``: none).
    perception : PerceptionSpec or None
        The sensor the copies get (None: the robot sees everyone exactly, as in the corpus).

    Examples
    --------
    >>> Perturbation().speed_scale, Perturbation().start_radius
    ((0.85, 1.15), 1.5)
    """

    speed_scale: tuple[float, float] = (0.85, 1.15)
    max_person_speed: float = 1.0
    delay_shift: tuple[float, float] = (0.0, 3.0)
    start_radius: float = 1.5
    distance_tolerance: float = 0.2
    distance_slack: float = 1.0
    separation: float = 3.0
    min_gap: float = 0.8
    min_clearance: float = 0.6
    stretch_limits: bool = True
    attempts: int = 50
    crowd: tuple[int, int] = (0, 20)
    perception: Any = _DEFAULT_SENSOR


def variant_rng(scenario_id: str, seed: int, index: int) -> np.random.Generator:
    """The Generator of copy ``index`` of scenario ``scenario_id`` under ``seed``.

    The id enters through CRC-32 (stable across processes, unlike ``hash``).

    Examples
    --------
    >>> a = variant_rng("go_library", 0, 1).random()
    >>> a == variant_rng("go_library", 0, 1).random(), a == variant_rng("go_library", 0, 2).random()
    (True, False)
    """
    if index < 0 or seed < 0:
        raise ScenarioError(
            "perturbation seed and index must be non-negative",
            value=(seed, index),
            fix="give --perturb-seed 0 or more",
        )
    return np.random.default_rng([int(seed), int(index), zlib.crc32(scenario_id.encode())])


def _membership(world: Any, point: np.ndarray) -> frozenset[str]:
    return frozenset(p.name for p in world.places.places if bool(p.contains(point)))


def _in_mask(world: Any, mask: np.ndarray, points: np.ndarray) -> np.ndarray:
    cells = world.map.world_to_cell(np.asarray(points, dtype=np.float64))
    rows, cols = mask.shape
    inside = (cells[..., 0] >= 0) & (cells[..., 0] < rows)
    inside &= (cells[..., 1] >= 0) & (cells[..., 1] < cols)
    return inside & mask[np.clip(cells[..., 0], 0, rows - 1), np.clip(cells[..., 1], 0, cols - 1)]


def _draw_start(
    world: Any, origin: np.ndarray, rng: np.random.Generator, settings: Perturbation
) -> np.ndarray:
    """A free, open, reachable point near ``origin`` in the same places (or origin itself)."""
    from factorgraph_nl.world._queries import segment_in_mask

    roadmap = world.roadmap
    angle = rng.uniform(0.0, 2.0 * np.pi, _CANDIDATES)
    distance = settings.start_radius * np.sqrt(
        rng.uniform(0.0, 1.0, _CANDIDATES)
    )  # uniform over the disc
    points = origin + np.column_stack([np.cos(angle), np.sin(angle)]) * distance[:, None]
    # The robot's disc fits (inflated free space) and the roadmap reaches the point.
    ok = np.asarray(roadmap.is_free(points), bool) & _in_mask(world, roadmap.reachable, points)
    # Open floor, not wedged between desks (where a simulated follower can get stuck).
    needed = min(settings.min_clearance, float(roadmap.clearance_at(origin)))
    ok &= np.asarray(roadmap.clearance_at(points), float) >= needed - 1e-9
    # The straight step from the old start stays on the floor the robot can reach (or, for
    # a person who started closer to a wall than the robot could, on free cells).
    step_mask = roadmap.reachable if _in_mask(world, roadmap.reachable, origin) else world.map.free
    places = _membership(world, origin)
    for point in points[ok]:
        if _membership(world, point) == places and segment_in_mask(
            world.map, step_mask, origin, point
        ):
            return point
    return origin


def _starts_ok(
    robot: np.ndarray,
    people: list[np.ndarray],
    robot0: np.ndarray,
    people0: list[np.ndarray],
    settings: Perturbation,
    floor: float,
) -> bool:
    for new, old in zip(people, people0, strict=True):
        before, after = np.linalg.norm(old - robot0), np.linalg.norm(new - robot)
        allowed = max(settings.distance_tolerance * before, settings.distance_slack)
        if abs(after - before) > allowed or after < settings.min_gap:
            return False
        if before > floor and after <= floor:
            return False
    for i in range(len(people)):
        for j in range(i):
            if np.linalg.norm(people[i] - people[j]) < settings.min_gap:
                return False
    return True


def _behavior(behavior: Any, rng: np.random.Generator, settings: Perturbation) -> tuple:
    """(new behaviour, slow-down factor >= 1, added delay) for one person."""
    from factorgraph_nl.sim.people import DEFAULT_PERSON_SPEED

    changes: dict[str, Any] = {}
    slowdown, added = 1.0, 0.0
    if behavior.kind in _KINDS_WITH_SPEED:
        base = behavior.speed if behavior.speed is not None else DEFAULT_PERSON_SPEED
        speed = min(base * rng.uniform(*settings.speed_scale), settings.max_person_speed)
        changes["speed"] = float(speed)
        slowdown = max(1.0, base / speed)
    if behavior.kind in _KINDS_WITH_DELAY:
        added = float(rng.uniform(*settings.delay_shift))
        changes["delay"] = float(behavior.delay) + added
    return replace(behavior, **changes), slowdown, added


def perturb_scenario(
    scenario: Any,
    *,
    rng: np.random.Generator,
    world: Any = None,
    settings: Perturbation | None = None,
) -> Any:
    """A perturbed copy of ``scenario`` (a new frozen Scenario; the original is unchanged).

    Parameters
    ----------
    scenario : Scenario
        The scenario to copy.
    rng : numpy.random.Generator
        The only source of randomness (see :func:`variant_rng`).
    world : World, optional
        The scenario's world (default: loaded from the scenario).
    settings : Perturbation, optional
        The ranges and rules (default: ``Perturbation()``).

    Returns
    -------
    Scenario
        Starts as ``xy`` points, new speeds, delays, seed, (with ``stretch_limits``) limits,
        a crowd and perception.

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> scenario = default_scenario("Follow the person.")
    >>> copy = perturb_scenario(scenario, rng=variant_rng("demo", 0, 0))
    >>> copy == perturb_scenario(scenario, rng=variant_rng("demo", 0, 0)), copy == scenario
    (True, False)
    >>> 0.85 * 0.8 <= copy.people[0].behavior.speed <= 1.0
    True
    >>> 0 <= copy.crowd.count <= 20, copy.perception.range
    (True, 10.0)
    """
    settings = Perturbation() if settings is None else settings
    world = scenario.load_world() if world is None else world
    robot0 = scenario.resolve(scenario.robot_at, world)
    people0 = [scenario.resolve(person.at, world) for person in scenario.people]
    judge = scenario.judge
    floor = max(settings.separation, judge.meet_start_distance, judge.avoid_distance)
    robot, people = robot0, people0
    for _ in range(settings.attempts):
        robot_try = _draw_start(world, robot0, rng, settings)
        people_try = [_draw_start(world, p, rng, settings) for p in people0]
        if _starts_ok(robot_try, people_try, robot0, people0, settings, floor):
            robot, people = robot_try, people_try
            break
    specs, slowdown, added, walkers = [], 1.0, 0.0, False
    for person, start in zip(scenario.people, people, strict=True):
        behavior, person_slowdown, person_added = _behavior(person.behavior, rng, settings)
        if behavior.kind in _KINDS_WITH_DESTINATION:
            walkers = True
            slowdown, added = max(slowdown, person_slowdown), max(added, person_added)
        specs.append(replace(person, at=_as_xy(start), behavior=behavior))
    limits = scenario.limits
    if settings.stretch_limits and walkers:
        from factorgraph_nl.sim.robot import ROBOT_TOP_SPEED

        extra = added + settings.start_radius / ROBOT_TOP_SPEED
        limits = replace(limits, max_time=round(limits.max_time * slowdown + extra, 1))
    seed = int(rng.integers(0, 2**31 - 1))
    # (drawn last, so that the rest of a copy is what it was before crowds were added)
    crowd, perception = scenario.crowd, scenario.perception
    low, high = settings.crowd
    if crowd is None and high > 0:
        from factorgraph_nl.sim.crowd import CrowdSpec

        count = int(rng.integers(low, high + 1))
        crowd = CrowdSpec(count=count, seed=int(rng.integers(0, 2**31 - 1)))
    if perception is None and settings.perception is not None:
        perception = replace(settings.perception, seed=int(rng.integers(0, 2**31 - 1)))
    return replace(
        scenario,
        robot_at=_as_xy(robot),
        people=tuple(specs),
        limits=limits,
        seed=seed,
        crowd=crowd,
        perception=perception,
    )


def _as_xy(point: np.ndarray) -> tuple[float, float]:
    return (float(point[0]), float(point[1]))
