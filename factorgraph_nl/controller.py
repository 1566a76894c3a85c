"""The closed loop: the paper's Algorithm 2 over a :class:`~factorgraph_nl.sim.Simulation`.

Every ``replan_period`` simulated seconds the controller grounds the active clauses in a
:class:`~factorgraph_nl.graph.GroundingGraph` built on the robot's history H and the people
seen so far, plans with the chosen backend, and then drives the plan's path with
``Robot.achieve_state`` (one simulation step at a time) until the next re-plan. The graph
is built anew when the set of active clauses (or of people seen) changes, and otherwise
re-instantiated with :meth:`GroundingGraph.with_evidence`.

Which clauses are active (``c`` of Alg. 2): clause ``c`` and, when it has no verb of its
own (a destination clause continuing the one before: "follow the person | to the
lounge"), up to ``earlier_sdcs`` clauses before it, scored on the part of the history
since they began (the paper's "consider both the current SDC and the previous SDCs"). A
clause with its own verb starts a new task: the finished ones before it are not scored
again (a "to the kitchen" already done would otherwise pull the robot back there).

Clause ``c`` is done, and the controller moves on (or, after the last clause, stops with
status ``completed``), when

* **inflection**: the costs of the ``inflection_k`` most recent plans of this clause rise
  monotonically (each higher than the one before, by ``inflection_rise`` nats in all) and
  the best future now looks no better than the history (staying costs no more than the
  best plan): "the best future plan looks less like 'to the kitchen' than the history"
  (Sec. 6, Fig. 5); or
* **settled**: over the ``inflection_k`` most recent plans the best plan's cost has stopped
  falling (no re-plan lowered it by more than ``tolerance`` nats) and staying costs at most
  ``settle_margin`` nats more than it; or
* **arrived**: for ``arrive_replans`` re-plans in a row, staying put costs at most
  ``stay_margin`` nats more than the best plan: no future path is a much better example of
  the clause than what has been done (Fig. 5's "all future paths are worse").

* **stalled**: over the last ``stall_replans`` re-plans (30 s) neither the best plan nor
  the cost of staying put got below the best this clause had reached before them: nothing
  the robot does gets it further (a conjunct that can no longer hold, "meet me | in the
  living room" once the speaker has walked on), so the run moves on rather than circling.

* **met**: a ``meet`` clause is over once the robot has come within ``MEET_RADIUS``
  (1.4 m) of its person, inside the meeting place when the command names one ("meet me |
  in the living room"), even though the person walks on: a meeting is an event, and
  waiting for them to stop would turn it into following them. It is checked every
  simulation step, so the clause ends as they meet. Until then no other rule but
  **stalled** ends a meet clause: a robot that waits at the meeting place for someone
  still on their way has not met them, however settled its plan looks.

The first two rules also ask that the history has converged: the cost of *staying put from now
on* (the clause scored on what the robot has already done) changed by at most
``tolerance`` between those plans. While it still falls the robot is closing in; while it
rises the robot is in the middle of something the plan will make good later. Without it
the rules fire on the noise of the best plan. All the rules but **met** wait for the people the
clause is about to stand still (a followed person who is walking has not arrived), a
``follow`` clause (:data:`LEADING_VERBS`) waits until its person has moved at least
``lead_distance`` since the clause began (following someone who has not moved yet is not
done: it has not started), and a ``bring`` clause (a verb that collects its landmark)
until the robot has collected its person (come within ``CATCH_RADIUS`` since the clause
began), however far they have walked since: a person collected a step from the
destination has walked little, and has been brought.

People's futures are the graph's candidate continuations over the roadmap, scored by the
person prior; only those within ``prediction_margin`` nats of the most likely one are
planned against. With ``futures="expected"`` (the default) every plan is scored by its
expected cost over them, weighted by the prior (:mod:`factorgraph_nl.expected_futures`): the
robot does not get to pick the future that suits it. Backends that grow their own paths
(beam, max_product) then score against the most likely continuation. ``futures="joint"``
is the paper's joint search over robot and person paths (:func:`_likely_continuations`;
with ``prediction_margin=math.inf``, over all of them). A person to avoid on the way to a
place ("avoid Kim while going to the lounge") who walks down the robot's way against it is
planned against as walking on, and the robot gets candidates that step aside, wait for them
to pass and go on (:mod:`factorgraph_nl.yielding`).

Between re-plans the robot drives the plan it committed to: a new best plan replaces it
only when it is more than ``hysteresis`` nats better than the best continuation of the
current one (otherwise near-equal plans take turns and the robot dithers).

The robot never sees the judge; these two rules, on the model's own costs, decide. An
``avoid`` clause without a destination is a standing order: at ``max_time`` it counts as
completed rather than timed out. The run fails, with a reason, when a landmark phrase
matches nothing in the scene (an unknown person or place), when a grounded landmark
cannot be reached on the roadmap, or when no plan has a finite cost.
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from factorgraph_nl._replanning import (
    _continues,
    _horizon_for,
    _likely_continuations,
    _pieces,
    _restricted,
    _route,
    met_in_history,
)
from factorgraph_nl.candidates import CandidateConfig
from factorgraph_nl.comes_along import CATCH_RADIUS, collects_landmark
from factorgraph_nl.errors import FgnlError
from factorgraph_nl.expected_futures import expected_futures
from factorgraph_nl.graph import GroundingGraph
from factorgraph_nl.grounding import MEETING_PLACE_RELATIONS, _verb_name
from factorgraph_nl.models.landmarks import UNMATCHED
from factorgraph_nl.models.registry import in_families
from factorgraph_nl.planning import DEFAULT_BACKEND, FALLBACK_BACKEND, solve_or_fallback
from factorgraph_nl.prediction import moved_within, observe_people
from factorgraph_nl.sdc import SDC
from factorgraph_nl.yielder import Yielder, stretched

#: Verbs whose event is the person's own motion: their clause is not done until the person
#: has moved ``lead_distance`` since it began (nobody has been followed yet). A verb that
#: collects its landmark (bring) waits for the collecting instead (``Controller._still``).
LEADING_VERBS = frozenset({"follow"})

#: How people's futures enter a plan: averaged out of the tables (expected cost,
#: :mod:`factorgraph_nl.expected_futures`) or searched jointly with the robot's path.
FUTURES = ("expected", "joint")

#: Verbs whose destination clause is part of the event: it is active from the start
#: ("bring the visitor | to the lounge"; "avoid Maria | on your way to the copy room" is a
#: way of going there, not a wait for Maria to leave first; "meet me | in the living room"
#: says where the meeting happens, not where to go after it).
DESTINATION_VERBS = frozenset({"bring", "avoid", "meet"})

__all__ = [
    "DESTINATION_VERBS",
    "FUTURES",
    "LEADING_VERBS",
    "Controller",
    "ControllerConfig",
    "Outcome",
    "Replan",
    "Switch",
]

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
    """

    replan_period: float = 1.0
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
    stall_replans: int = 30
    budget: Any = None

    def __post_init__(self) -> None:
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


def _is_standing_order(sdc: SDC) -> bool:
    return (sdc.verb_name or "") == "avoid" and sdc.relation_name is None


class Controller:
    """Algorithm 2 on one simulation.

    Parameters
    ----------
    sdcs : sequence of SDC
        The command's clauses, in order.
    world : World
    sim : Simulation
        Stepped by :meth:`run` (or :meth:`tick`).
    config : ControllerConfig
    command : str
        The command's text (graph titles).
    speaker : str, optional
        The person "me" refers to.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> from factorgraph_nl.sim.simulation import Simulation
    >>> from factorgraph_nl.sim.robot import Robot
    >>> world = corridor_world()
    >>> sim = Simulation(Robot((2.0, 1.0), world.roadmap.is_free), dt=0.5, max_time=40)
    >>> config = ControllerConfig(candidates=CandidateConfig(depth=2, max_paths=20,
    ...                           horizon_seconds=8))
    >>> outcome = Controller([sdc("go", "to", "kitchen")], world, sim, config).run()
    >>> outcome.status, bool(world.places.place("kitchen").contains(sim.robot.xy))
    ('completed', True)
    """

    def __init__(
        self,
        sdcs: Sequence[SDC],
        world: Any,
        sim: Any,
        config: ControllerConfig | None = None,
        *,
        command: str = "",
        speaker: str | None = None,
    ) -> None:
        self.sdcs = tuple(sdcs)
        self.world = world
        self.sim = sim
        self.config = config or ControllerConfig()
        self.command = command
        self.speaker = speaker
        self.active = self._group_end(0)
        self.replans: list[Replan] = []
        self.switches: list[Switch] = []
        self.groundings: dict[int, dict[str, Any]] = {}
        self.outcome: Outcome | None = None
        self.route: np.ndarray | None = None
        self.plan: Any = None
        self._every = max(1, round(self.config.candidates.dt / sim.dt))
        self._replan_steps = max(1, round(self.config.replan_period / sim.dt))
        self._started = [0] * len(self.sdcs)  # simulation step at which each clause began
        self._costs: list[tuple[float, float]] = []  # (best, stay) of this clause's plans
        self._graph: GroundingGraph | None = None
        self._key: tuple | None = None
        self._checked: set[tuple[int, str, str]] = set()
        self._pieces: tuple[str, ...] | None = None  # pathlets of the plan being driven
        self._yielder = Yielder(self.config.max_horizon)  # letting an avoided person pass

    # ----------------------------------------------------------------- the loop
    def run(self, progress: Callable[[float], None] | None = None) -> Outcome:
        """Re-plan and step until every clause is done, ``max_time``, or a failure.

        ``progress`` is called with the simulated time after every step.

        Examples
        --------
        A 2 s limit stops the robot well short of the kitchen; a command without clauses
        fails at once.

        >>> from factorgraph_nl.testing import corridor_world, sdc
        >>> from factorgraph_nl.sim.simulation import Simulation
        >>> from factorgraph_nl.sim.robot import Robot
        >>> world = corridor_world()
        >>> sim = Simulation(Robot((2.0, 1.0), world.roadmap.is_free), dt=0.5, max_time=2)
        >>> config = ControllerConfig(candidates=CandidateConfig(depth=2, max_paths=20,
        ...                           horizon_seconds=8))
        >>> times = []
        >>> Controller([sdc("go", "to", "kitchen")], world, sim, config).run(times.append)
        Outcome(status='timeout', reason='clause 0 not done at max_time')
        >>> times, bool(sim.robot.xy[0] > 2.0)
        ([0.5, 1.0, 1.5, 2.0, 2.0], True)
        >>> Controller([], world, sim, config).run()
        Outcome(status='failed', reason='the command has no clauses')
        """
        if not self.sdcs:
            self.outcome = Outcome("failed", "the command has no clauses")
        while self.outcome is None:
            self.tick()
            if progress is not None:
                progress(self.sim.time)
        return self.outcome

    def tick(self) -> None:
        """One simulation step, re-planning first when a re-plan is due.

        Examples
        --------
        The first tick plans (there is no route yet) and steps; the next one only steps.

        >>> from factorgraph_nl.testing import corridor_world, sdc
        >>> from factorgraph_nl.sim.simulation import Simulation
        >>> from factorgraph_nl.sim.robot import Robot
        >>> world = corridor_world()
        >>> sim = Simulation(Robot((2.0, 1.0), world.roadmap.is_free), dt=0.5, max_time=40)
        >>> config = ControllerConfig(candidates=CandidateConfig(depth=2, max_paths=20,
        ...                           horizon_seconds=8))
        >>> controller = Controller([sdc("go", "to", "kitchen")], world, sim, config)
        >>> controller.tick()
        >>> sim.time, len(controller.replans), controller.route is not None
        (0.5, 1, True)
        >>> controller.tick()
        >>> sim.time, len(controller.replans), controller.outcome
        (1.0, 1, None)
        """
        sim = self.sim
        due = sim.step_count % self._replan_steps == 0 or self.route is None
        if due or self._meeting_now():
            self._replan()
            if self.outcome is not None:
                return
        if sim.timed_out:
            last = self.sdcs[self.active]
            standing = self.active == len(self.sdcs) - 1 and _is_standing_order(last)
            self.outcome = (
                Outcome("completed", "the standing order held until max_time")
                if standing
                else Outcome("timeout", f"clause {self.active} not done at max_time")
            )
            return
        if sim.last_move is not None and sim.last_move.blocked and self.route is not None:
            self.route = self._detour(self.route)
        cost = self.plan.cost if self.plan is not None else None
        sim.step(robot_route=self.route, active_sdc=self.active, plan_cost=cost)

    def _detour(self, route: np.ndarray) -> np.ndarray:
        # The plan's path is drawn through resampled pathlets and may clip a corner; when
        # the robot is blocked it drives the roadmap's collision-free route to the same end.
        try:
            return self.world.roadmap.route(self.sim.robot.xy, route[-1])
        except FgnlError:
            return route

    # ----------------------------------------------------------------- planning
    def _first(self) -> int:
        # A clause without a verb continues the one before ("follow the person | to the
        # lounge"): that one stays in the graph, scored on the history since it began. A
        # clause with its own verb starts a new task; the finished ones are left out.
        first = self.active
        while (
            first > 0
            and self.active - first < self.config.earlier_sdcs
            and self.sdcs[first].verb is None
        ):
            first -= 1
        return first

    def _group_end(self, k: int) -> int:
        # For a verb whose destination is part of the event (DESTINATION_VERBS), the
        # verb-less clauses after it ("bring the visitor | to the conference room") start
        # together with it, as one task. Other verbs are complete events by themselves.
        if not self.sdcs or (self.sdcs[k].verb_name or "") not in DESTINATION_VERBS:
            return k
        while (
            k + 1 < len(self.sdcs)
            and self.sdcs[k + 1].verb is None
            and k + 1 - self._group_start(k) < self.config.earlier_sdcs + 1
        ):
            k += 1
        return k

    def _group_start(self, k: int) -> int:
        while k > 0 and self.sdcs[k].verb is None:
            k -= 1
        return k

    def _window(self) -> int:
        return self._started[self._first()]

    def _evidence(self) -> tuple[np.ndarray, dict]:
        from factorgraph_nl.prediction import subsample

        start = self._window()
        history = subsample(self.sim.robot_history(), self._every, start)
        people = observe_people(self.sim.people_history(), self._every, start, speaker=self.speaker)
        return history, people

    def _last(self) -> int:
        # Bring is non-Markov (Sec. 7-8): until the robot has collected its person, the
        # destination clauses after it are left out and the robot plans the fetch only.
        start = self._group_start(self.active)
        if start == self.active or not collects_landmark(_verb_name(self.sdcs[start])):
            return self.active
        return self.active if self._collected(start) else start

    def _collected(self, k: int) -> bool:
        """Whether the person clause ``k`` collects has come within reach since it began."""
        grounded = self.groundings.get(k)
        names = [grounded["name"]] if grounded and grounded["kind"] == "person" else []
        robot = self.sim.robot_history()[self._started[k] :]
        for name in names:
            if name not in self.sim.people:
                continue
            track = self.sim.person_history(name)[self._started[k] :]
            n = min(len(track), len(robot))
            if n and np.min(np.linalg.norm(track[:n] - robot[:n], axis=-1)) <= CATCH_RADIUS:
                return True
        return False

    def _graph_for(self, history: np.ndarray, people: dict) -> GroundingGraph:
        first, last = self._first(), self._last()
        key = (first, last, tuple(sorted(people)))
        if self._key is not None and key[:2] != self._key[:2]:
            self._costs, self._pieces = [], None  # a new phase: earlier costs do not compare
        if self._graph is not None and key == self._key:
            return self._graph.with_evidence(history=history, people=people)
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # unmatched phrases are checked below
            graph = GroundingGraph.build(
                self.sdcs[first : last + 1],
                self.world,
                history=history,
                people=people,
                candidates=self.config.candidates,
                command=self.command,
            )
            self._check_phrases(graph, first)
            longer = _horizon_for(graph, self.world.roadmap, self.config.max_horizon)
            if longer is not None:  # the landmark is farther than the horizon reaches
                graph = GroundingGraph.build(
                    self.sdcs[first : last + 1],
                    self.world,
                    history=history,
                    people=people,
                    candidates=longer,
                    command=self.command,
                )
        self._key = key
        return graph

    def _check_phrases(self, graph: GroundingGraph, first: int) -> None:
        for factor in graph.factors:
            if factor.kind != "landmark" or factor.sdc is None:
                continue
            if float(np.max(graph.log_table(factor))) <= UNMATCHED + 1e-9:
                sdc = self.sdcs[first + factor.sdc]
                raise _FailureError(
                    f"no place, object or person in the scene matches {sdc.landmark_text!r}"
                )

    def _replan(self) -> None:
        started = time.perf_counter()
        try:
            history, people = self._evidence()
            graph = self._graph_for(history, people)
            phase = {"key": (self._first(), self._last()), "driving": self._pieces or ()}
            graph = self._yielder.augment(graph, **phase)
            if self._yielder.wanted and self._yielder.wanted > graph.config.horizon_seconds:
                # A wait for someone to pass ends beyond the horizon: plan over a longer one
                # (kept for the rest of the phase, as a longer way to the landmark is).
                graph = self._yielder.augment(stretched(graph, self._yielder.wanted), **phase)
            if self.config.futures == "expected":
                graph = expected_futures(graph, self.config.prediction_margin)
            else:
                graph = _likely_continuations(graph, self.config.prediction_margin)
            plan, note = solve_or_fallback(graph, self.config.backend, self.config.budget)
            if not math.isfinite(plan.cost):
                raise _FailureError("no plan has a finite cost (every path is impossible)")
            stay = self._score_candidates(_restricted(graph, [0]))
            chosen = self._commit(graph, plan, stay)
        except _FailureError as failure:
            self.outcome = Outcome("failed", str(failure))
            return
        except FgnlError as err:
            self.outcome = Outcome("failed", f"cannot ground the command: {err}")
            return
        self._graph, self.plan = graph, chosen
        first = self._first()
        for g in chosen.groundings:
            k = first + int(g["sdc"])
            if k == self.active or k not in self.groundings:
                self.groundings[k] = g["landmark"]
        try:
            self._check_reachable(graph, plan, first)
        except _FailureError as failure:
            self.outcome = Outcome("failed", str(failure))
            return
        self.route = _route(graph.evidence.history[-1], chosen)
        self._pieces = _pieces(chosen.assignment["robot_path"])
        record = Replan(
            self.sim.time,
            self.active,
            plan.cost,
            stay.cost,
            plan.assignment["robot_path"],
            time.perf_counter() - started,
            tuple({**g, "sdc": first + int(g["sdc"])} for g in chosen.groundings),
            note,
        )
        self.replans.append(record)
        self._advance(record, plan, graph, first)

    def _score_candidates(self, graph: GroundingGraph) -> Any:
        # The best of the graph's own candidates. Beam and max_product grow paths of their
        # own, so asked for the cost of "stay" they would return their best plan instead.
        backend = self.config.backend
        if backend not in ("exact", "enumerate", "pgmpy"):
            backend = FALLBACK_BACKEND
        return solve_or_fallback(graph, backend, self.config.budget)[0]

    def _commit(self, graph: GroundingGraph, best: Any, stay: Any) -> Any:
        """The plan to execute: the previous one continued, unless the best beats it.

        Re-planning every second from a new position, near-equal plans (every path whose
        piece ends in the kitchen scores alike) would take turns and the robot would dither.
        The continuations of the previous plan's pathlets are planned on their own; the
        best of them is kept while it costs at most ``hysteresis`` nats more than the best.
        Staying put wins every near tie (within ``tolerance``): when no motion is a better
        example of the command than stopping, moving on only invents new work (a brought
        person keeps walking after a robot that keeps driving).
        """
        if stay.cost <= best.cost + self.config.tolerance:
            return stay
        # Plans are compared by label: a backend that grows its own paths (beam,
        # max_product) returns a plan whose indices refer to its own candidates.
        if self.config.hysteresis <= 0 or self._pieces is None:
            return best
        if _continues(self._pieces, _pieces(best.assignment["robot_path"])):
            return best
        labels = graph.evidence.robot.labels
        keep = [i for i, label in enumerate(labels) if _continues(self._pieces, _pieces(label))]
        if not keep:
            return best
        continued = self._score_candidates(_restricted(graph, keep))
        if continued.cost <= best.cost + self.config.hysteresis:
            return continued
        return best

    def _check_reachable(self, graph: GroundingGraph, plan: Any, first: int) -> None:
        roadmap = self.world.roadmap
        for k in range(len(graph.sdcs)):
            label = plan.assignment.get(f"landmark[{k}]")
            if label is None:
                continue
            entity = graph.entities[label]
            key = (first + k, entity.kind, entity.name)
            if key in self._checked:
                continue
            self._checked.add(key)
            if entity.kind == "person":
                goal = graph.evidence.people[entity.name].position
            elif entity.kind == "place":
                goal = roadmap.free_point_in(self.world.places.place(entity.name))
            else:
                goal = entity.region.centroid
            try:
                roadmap.route(self.sim.robot.xy, goal)
            except FgnlError:
                raise _FailureError(
                    f"{entity.kind} {entity.name!r} (for {graph.sdcs[k].landmark_text!r}) "
                    "cannot be reached from the robot"
                ) from None

    def _meeting(self) -> tuple[str, list[Any]] | None:
        # The person and the meeting places of the active clause when it is a ``meet``
        # the met rule can check; None when the other rules decide.
        start = self._group_start(self.active)
        if not in_families("verb", _verb_name(self.sdcs[start]), {"meet"}):
            return None
        person = self.groundings.get(start)
        if not person or person["kind"] != "person" or person["name"] not in self.sim.people:
            return None
        places = []
        for k in range(start + 1, self.active + 1):
            where = self.groundings.get(k)
            relation = self.sdcs[k].relation_name or ""
            if relation not in MEETING_PLACE_RELATIONS or not where or where["kind"] != "place":
                return None  # a condition this rule cannot check: the other rules decide
            places.append(self.world.places.place(where["name"]))
        return person["name"], places

    def _met(self) -> bool | None:
        # A meeting is an event: once the robot has stood next to its person (inside the
        # meeting place, when the command names one) it has happened, though the person
        # walks on. Waiting for them to stop would turn "meet me" into "follow me".
        # None: not a meeting this rule can check.
        meeting = self._meeting()
        if meeting is None:
            return None
        name, places = meeting
        since = self._started[self._group_start(self.active)]
        return met_in_history(
            self.sim.robot_history()[since:], self.sim.person_history(name)[since:], places
        )

    def _meeting_now(self) -> bool:
        # Checked every step, so the clause ends as they meet, not up to a re-plan later
        # when the person may have walked on out of reach.
        meeting = self._meeting()
        if meeting is None:
            return False
        name, places = meeting
        person = self.sim.people[name]
        if not person.present:
            return False
        return met_in_history(self.sim.robot.xy[None], person.xy[None], places)

    def _still(self, plan: Any, graph: GroundingGraph) -> bool:
        # Every clause in the graph counts: "follow the person | to the lounge" is one task,
        # and it is not over while the person walks on to their spot in the lounge.
        steps = max(2, round(self.config.still_seconds / self.sim.dt) + 1)
        first = self._first()
        for k, sdc in enumerate(graph.sdcs):
            collects = collects_landmark(_verb_name(sdc))
            if collects and not self._collected(first + k):
                return False  # nobody has been brought yet
            # A brought person may have been collected a step from the destination: having
            # been reached is what counts for them, not how far they have walked since.
            leads = (sdc.verb_name or "") in LEADING_VERBS
            for role in ("landmark", "figure"):
                label = plan.assignment.get(f"{role}[{k}]")
                if label is None or graph.entities[label].kind != "person":
                    continue
                name = graph.entities[label].name
                if name not in self.sim.people or not self.sim.people[name].present:
                    continue
                track = self.sim.person_history(name)
                if moved_within(track, steps) > self.config.still_distance:
                    return False
                since = track[self._started[first + k] :]
                if leads and moved_within(since, len(since)) < self.config.lead_distance:
                    return False  # nobody has been followed (or brought) yet
        return True

    def _stalled(self) -> bool:
        # Neither the best plan nor the history improved on what this clause had already
        # reached before the last `stall_replans` plans: nothing the robot does gets it further.
        window, tolerance = self.config.stall_replans, self.config.tolerance
        if window <= 0 or len(self._costs) <= window:
            return False
        earlier, recent = self._costs[:-window], self._costs[-window:]
        return (
            min(c for c, _ in recent) >= min(c for c, _ in earlier) - tolerance
            and min(s for _, s in recent) >= min(s for _, s in earlier) - tolerance
        )

    def _advance(self, record: Replan, plan: Any, graph: GroundingGraph, first: int) -> None:
        config = self.config
        self._costs.append((record.cost, record.stay_cost))
        k = max(2, config.inflection_k)
        best = [c for c, _ in self._costs[-k:]]
        stay = [s for _, s in self._costs[-k:]]
        converged = len(self._costs) >= k and all(
            abs(b - a) <= config.tolerance for a, b in itertools.pairwise(stay)
        )
        rising = all(b > a for a, b in itertools.pairwise(best))
        rising = rising and best[-1] - best[0] >= config.inflection_rise
        flat = all(b >= a - config.tolerance for a, b in itertools.pairwise(best))
        recent = self._costs[-config.arrive_replans :]
        arrived = len(recent) >= config.arrive_replans and all(
            s <= c + config.stay_margin for c, s in recent
        )
        gap = stay[-1] - best[-1]  # how much better the best future is than stopping now
        rising = rising and gap <= config.tolerance
        flat = flat and gap <= config.settle_margin
        stalled = self._stalled()
        met = self._met()
        if met is False and not stalled:
            return  # a meeting that has not happened is not done, however still it looks
        if not ((converged and (rising or flat)) or arrived or stalled or met):
            return
        if not met and not self._still(plan, graph):
            return
        reason = (
            "met"
            if met
            else "arrived"
            if arrived
            else "inflection"
            if rising
            else "settled"
            if flat
            else "stalled"
        )
        xy = (float(self.sim.robot.xy[0]), float(self.sim.robot.xy[1]))
        self.switches.append(Switch(self.sim.time, self.active, reason, xy))
        if self.active == len(self.sdcs) - 1:
            self.outcome = Outcome("completed", f"clause {self.active} {reason}")
            return
        start = self.active + 1
        self.active = self._group_end(start)
        for k in range(start, self.active + 1):
            self._started[k] = self.sim.step_count
        self._costs, self._pieces = [], None
        self._replan()  # act on the new clause at once


class _FailureError(Exception):
    """Why a run cannot go on (becomes status ``failed``)."""
