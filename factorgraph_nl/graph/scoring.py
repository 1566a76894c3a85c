"""Tables and costs of a grounding graph: the log-potential of each factor, summed (Eq. 2-4).

:class:`GraphScoring` is the half of :class:`~factorgraph_nl.graph.grounding_graph.GroundingGraph`
that turns an assignment into costs; it needs only ``_variables``, ``_factors`` and
``_cache`` from the graph.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from factorgraph_nl.errors import GraphError
from factorgraph_nl.graph.factors import Factor
from factorgraph_nl.graph.plan import Plan

__all__ = ["GraphScoring"]


class GraphScoring:
    """Factor tables (cached per evidence), assignments as indices, costs and plans.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> isinstance(example_graph(), GraphScoring)
    True
    """

    _variables: Mapping[str, Any]
    _factors: tuple[Factor, ...]
    _cache: dict[str, np.ndarray]

    def log_table(self, factor: Factor) -> np.ndarray:
        """The factor's log-potential table, computed once per evidence and cached.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> g.log_table(g.factors[1]).shape  # figure, landmark, robot_path, person_path
        (1, 1, 13, 3)
        """
        table = self._cache.get(factor.name)
        if table is None:
            table = np.array(factor.compute(self), dtype=float)
            shape = tuple(self._variables[v].size for v in factor.variables)
            if table.shape != shape:
                raise GraphError(
                    f"factor {factor.name} table has the wrong shape",
                    value=table.shape,
                    fix=f"return an array of shape {shape}",
                )
            if np.isnan(table).any() or np.isposinf(table).any():
                raise GraphError(
                    f"factor {factor.name} returned NaN or +inf log-scores",
                    fix="return finite log-scores, or -inf where impossible",
                )
            table.setflags(write=False)
            self._cache[factor.name] = table
        return table

    def tables(self) -> dict[str, np.ndarray]:
        """Every factor's table, by factor name (computes all of them).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> len(example_graph().tables())
        10
        """
        return {f.name: self.log_table(f) for f in self._factors}

    def index(self, assignment: Mapping[str, int | str]) -> dict[str, int]:
        """An assignment of every variable as indices (labels are looked up).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> g.index({**{v: 0 for v in g.variables}, "segment[1]": "whole"})["segment[1]"]
        3
        """
        missing = [v for v in self._variables if v not in assignment]
        if missing:
            raise GraphError("assignment misses variables", value=missing)
        out = {}
        for name, value in assignment.items():
            if name not in self._variables:
                raise GraphError("unknown variable", value=name, choices=list(self._variables))
            variable = self._variables[name]
            if isinstance(value, str):
                out[name] = variable.index(value)
            elif 0 <= int(value) < variable.size:
                out[name] = int(value)
            else:
                raise GraphError(f"index out of range for {name}", value=value)
        return out

    def factor_costs(self, assignment: Mapping[str, int | str]) -> dict[str, float]:
        """Each factor's cost (minus its log-potential) under ``assignment``.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> g.factor_costs({v: 0 for v in g.variables})["sdc0.figure"]
        0.0
        """
        index = self.index(assignment)
        return {
            f.name: 0.0 - float(self.log_table(f)[tuple(index[v] for v in f.variables)])
            for f in self._factors
        }

    def cost(self, assignment: Mapping[str, int | str]) -> float:
        """The total cost: ``math.fsum`` of the factor costs (exact, order-free).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> a = {v: 0 for v in g.variables}
        >>> g.cost(a) == math.fsum(g.factor_costs(a).values())
        True
        """
        return math.fsum(self.factor_costs(assignment).values())

    def plan(self, assignment: Mapping[str, int | str], *, backend: str = "") -> Plan:
        """The :class:`Plan` of a full assignment (what every backend returns).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> g.plan({v: 0 for v in g.variables}).assignment["robot_path"]
        'stay'
        """
        return Plan.from_graph(self, self.index(assignment), backend=backend)

    def best_plan_exhaustive(self, max_entries: int = 10**7) -> Plan:
        """The exact optimum by brute force (small graphs;
        :func:`~factorgraph_nl.graph.exhaustive.exhaustive_argmin`).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> example_graph().best_plan_exhaustive().assignment["landmark[1]"]
        'kitchen'
        """
        from factorgraph_nl.graph.exhaustive import exhaustive_argmin

        return exhaustive_argmin(self, max_entries=max_entries)
