"""What every inference backend returns: the states, Φ, the total and per-factor costs."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

import numpy as np

from factorgraph_nl.graph.couplings import robot_dependent_row

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph

__all__ = ["Plan"]


@dataclass(frozen=True, eq=False)
class Plan:
    """A full assignment of a grounding graph and what it costs.

    Parameters
    ----------
    robot_states : array (F, 2)
        The robot's planned states after the current one.
    people_states : {name: array (F, 2)}
        Each referred-to person's predicted states.
    assignment : {variable: label}
        Φ and the chosen candidate paths, by label.
    cost : float
        ``math.fsum`` of ``factor_costs`` (``inf`` if infeasible).
    factor_costs : {factor name: float}
        Minus each factor's log-potential.
    indices : {variable: int}
        The same assignment as indices into each variable's labels.
    groundings : tuple of dict
        Per SDC with a landmark: ``{"sdc": k, "landmark": {"kind", "name"}}`` (the trace's form).
    backend : str
        Which backend produced the plan.
    explanation : tuple of tuple
        Per factor: (clause, field, factor label, grounding, cost), for :meth:`explain`.
    robot_pieces : tuple of array (K, 2)
        The robot path's pathlet pieces, resampled densely, in order: the route to drive.
        They come from the graph the backend planned on, which for ``beam`` and
        ``max_product`` is not the graph they were given (they grow their own paths).

    Examples
    --------
    >>> from factorgraph_nl.testing import random_graph
    >>> g = random_graph(np.random.default_rng(0), variables=2, factors=2)
    >>> p = g.plan({name: 0 for name in g.variables})
    >>> p.cost == math.fsum(p.factor_costs.values())
    True
    """

    robot_states: np.ndarray
    people_states: Mapping[str, np.ndarray]
    assignment: Mapping[str, str]
    cost: float
    factor_costs: Mapping[str, float]
    indices: Mapping[str, int] = field(default_factory=dict)
    groundings: tuple[dict[str, Any], ...] = ()
    backend: str = ""
    explanation: tuple[tuple[str, str, str, str, float], ...] = ()
    robot_pieces: tuple[np.ndarray, ...] = ()

    @classmethod
    def from_graph(
        cls, graph: GroundingGraph, indices: Mapping[str, int], *, backend: str = ""
    ) -> Plan:
        """Evaluate ``indices`` (every variable) on ``graph``.

        Examples
        --------
        >>> from factorgraph_nl.testing import random_graph
        >>> g = random_graph(np.random.default_rng(1), variables=1, factors=1)
        >>> Plan.from_graph(g, {"v0": 0}).assignment["v0"]
        'v0=0'
        """
        costs = graph.factor_costs(indices)
        assignment = {v: graph.variables[v].labels[i] for v, i in indices.items()}
        robot = np.zeros((0, 2))
        people: dict[str, np.ndarray] = {}
        groundings = []
        pieces: tuple[np.ndarray, ...] = ()
        if graph._evidence is not None:
            paths = graph.paths("robot_path")
            i = indices["robot_path"]
            robot = paths.future[i].copy()
            pieces = tuple(
                paths.segments[i, d].copy() for d in range(paths.depth) if paths.segment_valid[i, d]
            )
            for name, paths in graph.evidence.person_paths.items():
                variable = f"person_path[{name}]"
                if variable in indices:
                    people[name] = paths.future[indices[variable]].copy()
                    along = robot_dependent_row(graph, variable, i)
                    if along is not None and indices[variable] == along[0]:
                        # This candidate depends on the robot's path: the chosen row's states.
                        people[name] = along[1][paths.history_steps :].copy()
            for k in range(len(graph.sdcs)):
                label = assignment.get(f"landmark[{k}]")
                if label is not None:
                    entity = graph.entities[label]
                    groundings.append(
                        {"sdc": k, "landmark": {"kind": entity.kind, "name": entity.name}}
                    )
        rows = []
        for factor in graph.factors:
            touched = [
                f"{v}={assignment[v]}"
                for v in factor.variables
                if graph.variables[v].kind == "correspondence"
            ]
            sdc = "prior" if factor.sdc is None else f"SDC {factor.sdc}"
            grounding = ", ".join(touched) or ", ".join(
                f"{v}={assignment[v]}" for v in factor.variables
            )
            rows.append((sdc, factor.kind, factor.label, grounding, costs[factor.name]))
        return cls(
            robot_states=robot,
            people_states=MappingProxyType(people),
            assignment=MappingProxyType(assignment),
            cost=math.fsum(costs.values()),
            factor_costs=MappingProxyType(costs),
            indices=MappingProxyType(dict(indices)),
            groundings=tuple(groundings),
            backend=backend,
            explanation=tuple(rows),
            robot_pieces=pieces,
        )

    def explain(self) -> str:
        """A per-SDC, per-field table of the costs (what the plan pays for, and why).

        Examples
        --------
        >>> from factorgraph_nl.testing import random_graph
        >>> g = random_graph(np.random.default_rng(0), variables=2, factors=2)
        >>> print(g.plan({"v0": 0, "v1": 0}).explain())  # doctest: +ELLIPSIS
        clause  field ... cost
        ...
        total ...
        """
        header = ("clause", "field", "factor", "grounding", "cost")
        rows = [(s, k, lab, g, f"{c:.3f}") for s, k, lab, g, c in self.explanation]
        rows.append(("total", "", "", "", f"{self.cost:.3f}"))
        widths = [max(len(r[i]) for r in [header, *rows]) for i in range(5)]
        lines = []
        for row in [header, *rows]:
            cells = [row[i].ljust(widths[i]) for i in range(4)] + [row[4].rjust(widths[4])]
            lines.append("  ".join(cells).rstrip())
        return "\n".join(lines)
