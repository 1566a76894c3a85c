"""The closed loop: the paper's Algorithm 2, driven by observations of the robot and people.

Every ``replan_period`` seconds the controller grounds the active clauses in a
:class:`~factorgraph_nl.graph.grounding_graph.GroundingGraph` built on the robot's history H and
the people
seen so far, plans with the chosen backend, and then drives the plan's path with
the driver (one observation step at a time) until the next re-plan. The graph
is built anew when the set of active clauses (or of people seen) changes, and otherwise
re-instantiated with :func:`~factorgraph_nl.control.graph_building.with_observations`.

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

* **stalled** is not done: when over the last ``stall_replans`` re-plans (30 s) neither the
  best plan nor the cost of staying put got below the best this clause had reached before
  them, the clause is planned afresh (``stall_retries`` times, the committed route
  forgotten, so another route may win); when it stalls again, nothing the robot does gets
  it further, and the run ends ``failed`` with the reason.

* **reached**: a destination under a standing order ("avoid Maria | on your way to the
  copy room") is done once the robot is inside the place (relations that end inside it:
  to, into, in, at, inside). The avoid says how to get there, not when the trip ends; the
  plan, which keeps scoring the avoid over its whole horizon, would otherwise leave the
  place again as the avoided person walks towards it, and wait about until caught up.

* **met**: a ``meet`` clause is over once the robot has come within ``MEET_RADIUS``
  (Hall's personal zone, 1.2 m) of its person, inside the meeting place when the command
  names one ("meet me | in the living room"), even though the person walks on: a
  meeting is an event, and waiting for them to stop would turn it into following them.
  It is checked every observation step, so the clause ends as they meet. Until then no
  other rule ends a meet clause: a robot that waits at the meeting place for someone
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
expected cost over them, weighted by the prior (:mod:`factorgraph_nl.control.expected_futures`): the
robot does not get to pick the future that suits it. Backends that grow their own paths
(beam, max_product) then score against the most likely continuation. ``futures="joint"``
is the paper's joint search over robot and person paths (:func:`_likely_continuations`;
with ``prediction_margin=math.inf``, over all of them). A person to avoid on the way to a
place ("avoid Kim while going to the lounge") who walks down the robot's way against it is
planned against as walking on, and the robot gets candidates that step aside, wait for them
to pass and go on (:mod:`factorgraph_nl.candidates.yield_paths`).

Between re-plans the robot drives the plan it committed to: a new best plan replaces it
only when it is more than ``hysteresis`` nats better than the best continuation of the
current one (otherwise near-equal plans take turns and the robot dithers). Near ties
(within ``tolerance``) go to staying put over moving, and to going on over waiting for
someone to pass (:mod:`factorgraph_nl.control.plan_choice`).

The robot never sees the judge; these two rules, on the model's own costs, decide. An
``avoid`` clause without a destination is a standing order: at ``max_time`` it counts as
completed rather than timed out. The run fails, with a reason, when a landmark phrase
matches nothing in the scene (an unknown person or place), when a grounded landmark
cannot be reached on the roadmap, or when no plan has a finite cost.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from factorgraph_nl.candidates.pursuit import PURSUES
from factorgraph_nl.control.clause_rules import ClauseRules
from factorgraph_nl.control.conditions import ConditionRules
from factorgraph_nl.control.controller_config import (
    DESTINATION_VERBS,
    ControllerConfig,
    Outcome,
    Replan,
    RunFailureError,
    Switch,
    is_standing_order,
)
from factorgraph_nl.control.expected_futures import expected_futures
from factorgraph_nl.control.graph_building import build_graph, with_observations
from factorgraph_nl.control.observations import Action, Observation, ObservationLog
from factorgraph_nl.control.person_search import PersonSearch
from factorgraph_nl.control.personal_space import (
    LOST_SECONDS,
    VELOCITY_SECONDS,
    KeepClear,
    person_velocities,
)
from factorgraph_nl.control.plan_choice import PlanChoice
from factorgraph_nl.control.planning import solve_or_fallback
from factorgraph_nl.control.reachability import Reachability
from factorgraph_nl.control.replanning import (
    _horizon_for,
    _likely_continuations,
    _pieces,
    _restricted,
    _route,
)
from factorgraph_nl.control.route_window import window_start
from factorgraph_nl.control.unseen_people import UnseenPeople, UnseenWaiting
from factorgraph_nl.control.yield_to_oncoming import Yielder, stretched
from factorgraph_nl.errors import FgnlError
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.inference.registry import Budget
from factorgraph_nl.models.landmarks import UNMATCHED
from factorgraph_nl.models.verb_roles import collects_landmark, modelled_verb
from factorgraph_nl.sdc import SDC

__all__ = ["Controller"]


class Controller(ClauseRules, ConditionRules, PlanChoice, UnseenWaiting, Reachability):
    """Algorithm 2 on one run: observations in (:meth:`tick`), routes to drive out.

    A driver calls :meth:`tick` once per step of ``dt`` seconds with what the robot sees
    (:mod:`factorgraph_nl.sim.closed_loop` for the simulator, the ROS node on a robot).

    Parameters
    ----------
    sdcs : sequence of SDC
        The command's clauses, in order.
    world : World
    config : ControllerConfig
    dt : float
        Seconds between the observations given to :meth:`tick` (a driver's fixed step).
    command : str
        The command's text (graph titles).
    speaker : str, optional
        The person "me" refers to.
    aliases : {name: (str, ...)}, optional
        Other ways to refer to each person: how a command may describe them ("woman in
        the red shirt").
    known_people : sequence of str, optional
        People the robot was told of (the speaker included), who may be out of view when
        a clause names them: the robot waits for them rather than failing at once
        (:mod:`factorgraph_nl.control.unseen_people`).

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> from factorgraph_nl.control.observations import Observation
    >>> from factorgraph_nl.world.path_config import CandidateConfig
    >>> world = corridor_world()
    >>> config = ControllerConfig(candidates=CandidateConfig(depth=2, max_paths=20,
    ...                           horizon_seconds=8))
    >>> controller = Controller([sdc("go", "to", "kitchen")], world, config, dt=0.5)
    >>> action = controller.tick(Observation(0.0, (2.0, 1.0)))
    >>> action.active_sdc, action.route[-1].round(1).tolist() != [2.0, 1.0]
    (0, True)
    """

    def __init__(
        self,
        sdcs: Sequence[SDC],
        world: Any,
        config: ControllerConfig | None = None,
        *,
        dt: float,
        command: str = "",
        speaker: str | None = None,
        aliases: Mapping[str, tuple[str, ...]] | None = None,
        known_people: Sequence[str] = (),
    ) -> None:
        self.sdcs = tuple(sdcs)
        self.aliases = dict(aliases or {})
        self.world = world
        self.log = ObservationLog(dt)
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
        self._every = max(1, round(self.config.candidates.dt / self.log.dt))
        self._replan_steps = max(1, round(self.config.replan_period / self.log.dt))
        self._started = [0] * len(self.sdcs)  # observation step at which each clause began
        self._costs: list[tuple[float, float]] = []  # (best, stay) of this clause's plans
        self._graph: GroundingGraph | None = None
        self._key: tuple | None = None
        self._checked: set[tuple[int, str, str]] = set()
        self._pieces: tuple[str, ...] | None = None  # pathlets of the plan being driven
        self._yielder = Yielder(self.config.max_horizon)  # letting an avoided person pass
        #: The execution rule that keeps people clear between re-plans (None: drive the
        #: plan as it is).
        self.keep_clear: KeepClear | None = KeepClear(world.roadmap.is_free)
        self._unseen = UnseenPeople(tuple(known_people))  # told of, not seen yet
        self._search = PersonSearch(world, sensor_range=self.config.sensor_range)
        self._setup_conditions()  # conditions: control/conditions.py

    # ----------------------------------------------------------------- the loop
    def tick(self, observation: Observation, *, time_up: bool = False) -> Action | None:
        """Take one step's observation; re-plan when due; say what to drive until the next.

        Returns None once the run is over (:attr:`outcome` says how): every clause done, a
        failure, or ``time_up`` (the driver's time limit has been reached).

        Examples
        --------
        The first tick plans (there is no route yet); the next one drives the same route.

        >>> from factorgraph_nl.testing import corridor_world, sdc
        >>> from factorgraph_nl.control.observations import Observation
        >>> from factorgraph_nl.world.path_config import CandidateConfig
        >>> world = corridor_world()
        >>> config = ControllerConfig(candidates=CandidateConfig(depth=2, max_paths=20,
        ...                           horizon_seconds=8))
        >>> controller = Controller([sdc("go", "to", "kitchen")], world, config, dt=0.5)
        >>> first = controller.tick(Observation(0.0, (2.0, 1.0)))
        >>> second = controller.tick(Observation(0.5, (2.6, 1.0)))
        >>> len(controller.replans), second.route is first.route, controller.outcome
        (1, True, None)
        >>> controller.tick(Observation(1.0, (3.2, 1.0)), time_up=True), controller.outcome
        (None, Outcome(status='timeout', reason='clause 0 not done at max_time'))
        """
        if self.outcome is not None:
            return None
        self.log.record(observation)
        if not self.sdcs:
            self.outcome = Outcome("failed", "the command has no clauses")
            return None
        self._ground_returns()
        if self._waiting_for_condition():  # a gated clause: stand still until its event
            if time_up:
                self.outcome = Outcome("timeout", f"clause {self.active}: condition not met")
                return None
            return Action(None, self.active, None)
        if self.outcome is not None:
            return None
        due = self.log.step_count % self._replan_steps == 0 or self.route is None
        if due or self._meeting_now():
            self._replan()
            if self.outcome is not None:
                return None
        if time_up:
            last = self.sdcs[self.active]
            standing = self.active == len(self.sdcs) - 1 and is_standing_order(last)
            self.outcome = (
                Outcome("completed", "the standing order held until max_time")
                if standing
                else Outcome("timeout", f"clause {self.active} not done at max_time")
            )
            return None
        if observation.blocked and self.route is not None:
            self.route = self._detour(self.route)
        cost = self.plan.cost if self.plan is not None else None
        return Action(self._kept_clear(self.route), self.active, cost)

    def _kept_clear(self, route: np.ndarray | None) -> np.ndarray | None:
        # The execution rule (control/personal_space.py): the planned route is driven only
        # as far and as fast as keeps everyone seen now (or a moment ago) clear of the robot.
        if self.keep_clear is None:
            return route
        steps = max(1, round((VELOCITY_SECONDS + LOST_SECONDS) / self.log.dt)) + 1
        people = person_velocities(self.log.recent_tracks(steps), self.log.dt)
        return self.keep_clear.route(route, self.log.robot_xy, people, dt=self.log.dt)

    def _detour(self, route: np.ndarray) -> np.ndarray:
        # The plan's path is drawn through resampled pathlets and may clip a corner; when
        # the robot is blocked it drives the roadmap's collision-free route to the same end.
        try:
            return self.world.roadmap.route(self.log.robot_xy, route[-1])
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
        return window_start(self.sdcs, self._started, self._first())

    def _evidence(self) -> tuple[np.ndarray, dict]:
        from factorgraph_nl.candidates.prediction import observe_people, subsample

        start = self._window()
        history = subsample(self.log.robot_history(), self._every, start)
        people = observe_people(
            self.log.people_history(),
            self._every,
            start,
            speaker=self.speaker,
            aliases=self.aliases,
            nameless=self.log.unnamed,
        )
        return history, people

    def _last(self) -> int:
        # Bring is non-Markov (Sec. 7-8): until the robot has collected its person, the
        # destination clauses after it are left out and the robot plans the fetch only.
        start = self._group_start(self.active)
        if start == self.active or not collects_landmark(modelled_verb(self.sdcs[start])):
            return self.active
        return self.active if self._collected(start) else start

    def _graph_for(self, history: np.ndarray, people: dict) -> GroundingGraph:
        first, last = self._first(), self._last()
        key = (first, last, tuple(sorted(people)))
        if self._key is not None and key[:2] != self._key[:2]:
            self._costs, self._pieces = [], None  # a new phase: earlier costs do not compare
        if self._graph is not None and key == self._key:
            return with_observations(self._graph, history=history, people=people)
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # unmatched phrases are checked below
            graph = build_graph(
                self._graph_sdcs(first, last),
                self.world,
                history=history,
                people=people,
                candidates=self.config.candidates,
                command=self.command,
            )
            self._check_phrases(graph, first)
            longer = _horizon_for(graph, self.world.roadmap, self.config.max_horizon)
            if longer is not None:  # the landmark is farther than the horizon reaches
                graph = build_graph(
                    self._graph_sdcs(first, last),
                    self.world,
                    history=history,
                    people=people,
                    candidates=longer,
                    command=self.command,
                )
        self._key = key
        return graph

    def _stretched_for_pursuit(self, graph: GroundingGraph) -> GroundingGraph:
        # Against a pursuer the horizon decides what is a trap: over 20 s a dead end ahead
        # looks safe, because the pursuer reaches it later (willow_avoid: cornered at 90 s).
        # Stretched once; the graph is kept, and re-instantiated, for the rest of the phase.
        if self.config.pursuit_horizon is None:
            return graph
        longest = min(self.config.pursuit_horizon, self.config.max_horizon)
        if graph.config.horizon_seconds >= longest:
            return graph
        couplings = graph.evidence.person_couplings.values()
        if not any(coupling.label == PURSUES for coupling in couplings):
            return graph
        return stretched(graph, longest)

    def _check_phrases(self, graph: GroundingGraph, first: int) -> None:
        for factor in graph.factors:
            if factor.kind != "landmark" or factor.sdc is None:
                continue
            if float(np.max(graph.log_table(factor))) <= UNMATCHED + 1e-9:
                sdc = self.sdcs[first + factor.sdc]
                raise RunFailureError(
                    f"no place, object or person in the scene matches {sdc.landmark_text!r}"
                )

    def _replan(self) -> None:
        started = time.perf_counter()
        try:
            history, people = self._evidence()
            graph = self._graph_for(history, people)
            graph = self._stretched_for_pursuit(graph)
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
            plan, note = solve_or_fallback(graph, self.config.backend, self._budget(started))
            if not math.isfinite(plan.cost):
                raise RunFailureError("no plan has a finite cost (every path is impossible)")
            stay = self._score_candidates(_restricted(graph, [0]))
            chosen = self._commit(graph, plan, stay)
        except RunFailureError as failure:
            if not self._wait_for_unseen(str(failure)):
                self.outcome = Outcome("failed", str(failure))
            return
        except FgnlError as err:
            if not self._wait_for_unseen(str(err)):
                self.outcome = Outcome("failed", f"cannot ground the command: {err}")
            return
        self._graph, self.plan = graph, chosen
        first = self._first()
        for g in chosen.groundings:
            k = first + int(g["sdc"])
            if k in self._rewritten:
                continue  # planned by other words than its own (control/conditions.py)
            if k == self.active or k not in self.groundings:
                self.groundings[k] = g["landmark"]
        try:
            self._check_reachable(graph, plan, first)
        except RunFailureError as failure:
            self.outcome = Outcome("failed", str(failure))
            return
        self.route = _route(graph.evidence.history[-1], chosen)
        self._pieces = _pieces(chosen.assignment["robot_path"])
        seconds = time.perf_counter() - started
        deadline = self.config.deadline
        record = Replan(
            self.log.time,
            self.active,
            plan.cost,
            stay.cost,
            plan.assignment["robot_path"],
            seconds,
            tuple({**g, "sdc": first + int(g["sdc"])} for g in chosen.groundings),
            note,
            None if deadline is None else seconds <= deadline,
        )
        self.replans.append(record)
        self._advance(record, plan, graph, first)

    def _budget(self, started: float) -> Any:
        """The search's budget: the configured one, within what is left of the deadline
        when the deadline bounds the search (``anytime``).

        The search always gets at least a tenth of the deadline, so that a re-plan whose
        graph took the whole deadline to build still has a plan (late, and recorded so).
        """
        deadline, budget = self.config.deadline, self.config.budget
        if deadline is None or not self.config.anytime:
            return budget
        left = max(deadline - (time.perf_counter() - started), deadline / 10)
        if budget is not None and budget.max_seconds is not None:
            left = min(left, budget.max_seconds)
        return Budget(
            max_seconds=left, max_candidates=None if budget is None else budget.max_candidates
        )
