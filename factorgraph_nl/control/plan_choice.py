"""Which plan the controller drives: the best, unless a near tie says otherwise.

:class:`PlanChoice` is the half of :class:`~factorgraph_nl.control.controller.Controller`
that, after each re-plan, picks the plan to execute: staying put wins a near tie against
moving, going on wins one against waiting for someone to pass, and the plan being driven is
kept while its continuation is within ``hysteresis`` of the best (no dithering).
"""

from __future__ import annotations

from typing import Any

from factorgraph_nl.candidates.yield_paths import YIELD_PREFIX
from factorgraph_nl.control.planning import FALLBACK_BACKEND, solve_or_fallback
from factorgraph_nl.control.replanning import _continues, _pieces, _restricted
from factorgraph_nl.graph.grounding_graph import GroundingGraph

__all__ = ["PlanChoice"]


class PlanChoice:
    """The plan-choosing rules of a controller (a mixin: it uses the controller's state).

    Examples
    --------
    >>> from factorgraph_nl.control.controller import Controller
    >>> issubclass(Controller, PlanChoice)
    True
    """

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
        best = self._without_needless_wait(graph, best)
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

    def _without_needless_wait(self, graph: GroundingGraph, best: Any) -> Any:
        # A wait for someone to pass that is no better than going on (within
        # ``tolerance``) only loses time: the way on wins the near tie, as staying put wins
        # one against moving.
        if not str(best.assignment["robot_path"]).startswith(YIELD_PREFIX):
            return best
        labels = graph.evidence.robot.labels
        going = [i for i, label in enumerate(labels) if not label.startswith(YIELD_PREFIX)]
        if not going:
            return best
        on = self._score_candidates(_restricted(graph, going))
        return on if on.cost <= best.cost + self.config.tolerance else best
