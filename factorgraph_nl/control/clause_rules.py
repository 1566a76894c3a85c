"""When a clause is done: the switching rules of Alg. 2 on the model's own costs.

:class:`ClauseRules` is the half of :class:`~factorgraph_nl.control.controller.Controller`
that decides, after each re-plan, whether the active clause is done (inflection, settled,
arrived, stalled, met: the controller module's docstring says each) and moves on. The robot
never sees the judge; these rules, on the model's costs and the observations, decide.
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np

from factorgraph_nl.candidates.comes_along import CATCH_RADIUS
from factorgraph_nl.candidates.prediction import moved_within
from factorgraph_nl.candidates.routes import HEADING_RUN
from factorgraph_nl.control.controller_config import LEADING_VERBS, Outcome, Replan, Switch
from factorgraph_nl.control.held_back import held_back
from factorgraph_nl.control.replanning import met_in_history
from factorgraph_nl.graph.structure import MEETING_PLACE_RELATIONS
from factorgraph_nl.language.routes import route_of, route_steps
from factorgraph_nl.models.registry import in_families
from factorgraph_nl.models.verb_roles import collects_landmark, evades_landmark, modelled_verb
from factorgraph_nl.world.personal_space import SOCIAL_CLOSE

__all__ = ["ClauseRules"]


class ClauseRules:
    """The done-rules of a controller (a mixin: it uses the controller's state).

    Examples
    --------
    >>> from factorgraph_nl.control.controller import Controller
    >>> issubclass(Controller, ClauseRules)
    True
    """

    def _collected(self, k: int) -> bool:
        """Whether the person clause ``k`` collects has come within reach since it began."""
        grounded = self.groundings.get(k)
        names = [grounded["name"]] if grounded and grounded["kind"] == "person" else []
        robot = self.log.robot_history()[self._started[k] :]
        for name in names:
            if name not in self.log.people:
                continue
            track = self.log.person_history(name)[self._started[k] :]
            n = min(len(track), len(robot))
            # Rows where the person was out of view are NaN and never count as reached; a
            # minimum over the whole track would be NaN once a single row is.
            if bool(np.any(np.linalg.norm(track[:n] - robot[:n], axis=-1) <= CATCH_RADIUS)):
                return True
        return False

    def _meeting(self) -> tuple[str, list[Any]] | None:
        # The person and the meeting places of the active clause when it is a ``meet``
        # the met rule can check; None when the other rules decide.
        start = self._group_start(self.active)
        if not in_families("verb", modelled_verb(self.sdcs[start]), {"meet"}):
            return None
        person = self.groundings.get(start)
        if not person or person["kind"] != "person" or person["name"] not in self.log.people:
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
            self.log.robot_history()[since:], self.log.person_history(name)[since:], places
        )

    def _meeting_now(self) -> bool:
        # Checked every step, so the clause ends as they meet, not up to a re-plan later
        # when the person may have walked on out of reach.
        meeting = self._meeting()
        if meeting is None:
            return False
        name, places = meeting
        if not self.log.sees(name):
            return False
        return met_in_history(self.log.robot_xy[None], self.log.person_xy(name)[None], places)

    def _awaited_person(self) -> tuple[str, int] | None:
        # Whom the active clause waits for, and since which step: "wait for Alice" (its own
        # landmark), or "wait there | for Alice" (the verbless "for" clause right after it).
        k = self._group_start(self.active)
        if not in_families("verb", modelled_verb(self.sdcs[k]), {"wait"}):
            return None
        last = self.active
        while last + 1 < len(self.sdcs) and self.sdcs[last + 1].verb is None:
            last += 1
        if self.active != last:
            return None  # "wait for P | at L": first get to L; the wait is its last clause
        for j in (k, k + 1):
            if j >= len(self.sdcs) or (j > k and self.sdcs[j].verb is not None):
                return None
            if j > k and (self.sdcs[j].relation_name or "") != "for":
                return None
            who = self.groundings.get(j)
            if who and who["kind"] == "person":
                return who["name"], self._started[k]
        return None

    def _awaited(self) -> bool | None:
        # Waiting for someone is done when they have come: within the personal zone of the
        # robot, or within social-close distance once they stop coming nearer. However long
        # that takes, the wait is not stalled. None: not a wait for someone.
        awaited = self._awaited_person()
        if awaited is None:
            return None
        name, since = awaited
        if name not in self.log.people or not self.log.sees(name):
            return False
        track = self.log.person_history(name)[since:]
        robot = self.log.robot_history()[since:]
        n = min(len(track), len(robot))
        if not n:
            return False
        gaps = np.linalg.norm(track[:n] - robot[:n], axis=-1)
        if np.nanmin(gaps) <= CATCH_RADIUS:
            return True
        steps = max(2, round(self.config.still_seconds / self.log.dt) + 1)
        stopped = moved_within(track, steps) <= self.config.still_distance
        return bool(gaps[-1] <= SOCIAL_CLOSE and stopped)

    def _route_unbegun(self) -> bool:
        # A route direction (a turn, a door, the hall) asks for motion: before the robot has
        # gone a heading's run since the clause began, it is not done. When no plan finds
        # the door, the costs of going and of staying agree, which would read as arrived.
        # As the planner reads the command: "down the hall | to the elevators" is a going
        # to the elevators, no route direction.
        step = route_steps(self.sdcs)[self.active]
        if step is None or step.kind == "turn place":
            return False
        since = self.log.robot_history()[self._started[self.active] :]
        if not len(since):
            return True
        return float(np.linalg.norm(since - since[0], axis=-1).max()) < HEADING_RUN

    def _inside_to_leave(self) -> bool:
        # "Through the lobby", "out of the kitchen": not done while the robot is still
        # inside the place (where the plans' costs may differ from stopping by little).
        sdc = self.sdcs[self.active]
        if not in_families("relation", sdc.relation_name, {"through", "out of"}):
            return False
        return self._inside_its_place()

    def _inside_its_place(self) -> bool:
        """Whether the robot is inside the place the active clause's landmark is grounded
        to (False when it is grounded to no place)."""
        where = self.groundings.get(self.active)
        if not where or where["kind"] != "place":
            return False
        place = self.world.places.place(where["name"])
        return bool(np.asarray(place.contains(self.log.robot_xy[None]), dtype=bool)[0])

    def _reached_under_standing_order(self) -> bool:
        # "Avoid Maria on your way to the copy room": the avoid says how to get there, not
        # when the trip ends. Once inside the place, the trip is over, though the avoided
        # person walks on (towards the place, perhaps: then the best plan would leave it
        # again, and the robot would wait about until they caught it up).
        start = self._group_start(self.active)
        if not any(evades_landmark(modelled_verb(self.sdcs[k])) for k in range(start, self.active)):
            return False
        last = self.sdcs[self.active]
        if last.verb is not None or (last.relation_name or "") not in MEETING_PLACE_RELATIONS:
            return False  # ("towards L", "past L": not a place to end inside)
        return self._inside_its_place()

    def _still(self, plan: Any, graph: Any) -> bool:
        # Every clause in the graph counts: "follow the person | to the lounge" is one task,
        # and it is not over while the person walks on to their spot in the lounge.
        steps = max(2, round(self.config.still_seconds / self.log.dt) + 1)
        first = self._first()
        for k, sdc in enumerate(graph.sdcs):
            # "Take the second door": a route, though "take" can bring someone.
            collects = collects_landmark(modelled_verb(sdc)) and route_of(sdc) is None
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
                if name not in self.log.people or not self.log.sees(name):
                    continue
                track = self.log.person_history(name)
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

    def _on_stall(self) -> None:
        # A clause that stalls is not done: plan it afresh once (any route, the committed
        # one forgotten); when it stalls again its goal cannot be reached and the run fails.
        tries = getattr(self, "_stall_tries", None)
        if tries is None:
            tries = self._stall_tries = {}
        k = self.active
        if tries.get(k, 0) < self.config.stall_retries:
            tries[k] = tries.get(k, 0) + 1
            self._costs, self._pieces, self.route = [], None, None
            return
        self.outcome = Outcome(
            "failed",
            f"clause {k} stalled: after {tries.get(k, 0) + 1} tries no plan gets it closer "
            "to what it asks",
        )

    def _advance(self, record: Replan, plan: Any, graph: Any, first: int) -> None:
        config = self.config
        self._costs.append((record.cost, record.stay_cost))
        if self._until_pending():
            return  # "wait until Tom arrives": the event ends it (control/conditions.py)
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
        if self._awaited() is False:
            return  # "wait for Alice" before she has come
        if self._route_unbegun() or self._inside_to_leave():
            # "take the second door", "through the lobby": however still the plans look
            if stalled:
                self._on_stall()  # no plan gets it going: plan afresh once, then fail
            return
        reached = self._reached_under_standing_order()
        arrived = arrived or reached
        if not ((converged and (rising or flat)) or arrived or stalled or met):
            return
        if not (met or reached) and not self._still(plan, graph):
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
        if reason == "stalled":
            self._on_stall()
            return
        allowed = {
            "arrived": config.stay_margin,
            "settled": config.settle_margin,
            "inflection": config.tolerance,
        }
        if not (met or reached) and held_back(
            graph, self._score_candidates, margin=allowed[reason], gap=gap
        ):
            # Waiting for a bystander to clear the way is not done (held_back.py); a wait
            # that gets nowhere is still a stall.
            if stalled:
                self._on_stall()
            return
        xy = (float(self.log.robot_xy[0]), float(self.log.robot_xy[1]))
        self.switches.append(Switch(self.log.time, self.active, reason, xy))
        if self.active == len(self.sdcs) - 1:
            self.outcome = Outcome("completed", f"clause {self.active} {reason}")
            return
        start = self.active + 1
        self.active = self._group_end(start)
        for k in range(start, self.active + 1):
            self._started[k] = self.log.step_count
        self._costs, self._pieces = [], None
        self._replan()  # act on the new clause at once
