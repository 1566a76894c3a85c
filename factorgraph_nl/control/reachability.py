"""Can the robot get to what its plan grounded? Checked once per clause and landmark.

:class:`Reachability` is the half of :class:`~factorgraph_nl.control.controller.Controller`
that fails a run, with the reason, when a plan grounds a landmark the roadmap cannot reach
from the robot.
"""

from __future__ import annotations

from typing import Any

from factorgraph_nl.control.controller_config import RunFailureError
from factorgraph_nl.errors import FgnlError

__all__ = ["Reachability"]


class Reachability:
    """The reachability check of a controller (a mixin: it uses the controller's state).

    Examples
    --------
    >>> from factorgraph_nl.control.controller import Controller
    >>> issubclass(Controller, Reachability)
    True
    """

    def _check_reachable(self, graph: Any, plan: Any, first: int) -> None:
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
                roadmap.route(self.log.robot_xy, goal)
            except FgnlError:
                raise RunFailureError(
                    f"{entity.kind} {entity.name!r} (for {graph.sdcs[k].landmark_text!r}) "
                    "cannot be reached from the robot"
                ) from None
