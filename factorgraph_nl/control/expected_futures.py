"""People's futures averaged out of a grounding graph: the robot does not choose them.

Searching jointly over the robot's path and every person's continuation (the paper's
Alg. 1) lets the planner assume whatever future suits the command best: that the person
walking at the robot will turn off before reaching it, so "avoid" need not move. Here each
person's likely continuations (those within ``margin`` nats of the most likely one under
the person prior) are weighted by that prior, and every factor touching the person's state
variable is replaced by its expectation over them:

.. math:: \\tilde\\phi_f(r, c) = \\sum_p w_p \\log \\phi_f(r, p, c), \\quad
   w_p \\propto p(p \\mid \\text{history})

Because the cost is a sum of factors, this is exactly the expected cost of each robot plan
and correspondence, E_p[cost(r, p, c)]. The person's variable keeps one candidate, the most
likely continuation, for pictures and traces. A person the robot is to bring
(:mod:`factorgraph_nl.candidates.comes_along`) keeps their comes-along candidate only: their own
most likely walk until the robot reaches them, then following it, a future that depends on
the robot's plan row by row.

Backends that score the graph's own tables (enumerate, the exhaustive and pgmpy ones) plan
on the expectation; backends that grow paths of their own recompute tables against the
most likely continuation only (documented in the controller).
"""

from __future__ import annotations

import numpy as np

from factorgraph_nl.candidates.comes_along import ROBOT_DEPENDENT
from factorgraph_nl.candidates.yield_paths import ONCOMING

__all__ = ["expected_futures", "future_weights"]


def future_weights(graph, margin: float) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per person variable: (kept candidate indices, their prior weights summing to 1).

    A person who may come along, or pursues the robot (a candidate whose states depend on the
    robot's path), keeps that candidate only.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> kept, weights = future_weights(example_graph(), 1.0)["person_path[person]"]
    >>> bool(np.isclose(weights.sum(), 1.0)), len(kept) == len(weights)
    (True, True)
    """
    found = {}
    for factor in graph.factors:
        if factor.kind != "prior" or factor.variables[0] == "robot_path":
            continue
        variable = factor.variables[0]
        labels = graph.variables[variable].labels
        dependent = [labels.index(label) for label in ROBOT_DEPENDENT if label in labels]
        if ONCOMING in labels:
            # Someone coming down the robot's way keeps coming
            # (:mod:`factorgraph_nl.candidates.yield_paths`);
            # this future replaces the pursuer's, which would walk them into a side room.
            dependent = [labels.index(ONCOMING)]
        if dependent:
            # Their future is their own walk until the robot reaches them, then with it (or,
            # for a pursuer, after the robot from now): exactly that candidate (the others
            # would let the planner assume they walk to the destination by themselves).
            found[variable] = (np.array(dependent[:1]), np.ones(1))
            continue
        scores = np.asarray(graph.log_table(factor), dtype=float)
        if not np.isfinite(scores.max()):
            continue  # no possible future: leave the variable to the search
        kept = np.flatnonzero(scores >= scores.max() - margin)
        weights = np.exp(scores[kept] - scores[kept].max())
        found[variable] = (kept, weights / weights.sum())
    return found


def _expect(table: np.ndarray, axis: int, kept: np.ndarray, weights: np.ndarray) -> np.ndarray:
    sub = np.moveaxis(np.take(table, kept, axis=axis), axis, -1)
    # A weight-0 term never counts, even when its log-potential is -inf.
    mean = np.where(weights > 0, sub * weights, 0.0).sum(axis=-1)
    return np.expand_dims(mean, axis)


def expected_futures(graph, margin: float = 1.0):
    """``graph`` with each person's likely continuations averaged out of its tables.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> expected = expected_futures(g)
    >>> expected.variables["person_path[person]"].size, g.variables["person_path[person]"].size
    (1, 3)
    >>> expected.variables["robot_path"].labels == g.variables["robot_path"].labels
    True
    """
    weights = future_weights(graph, margin)
    if not weights:
        return graph
    names = {f"person_path[{p}]": p for p in graph.evidence.person_paths}
    representative = {
        names[variable]: graph.paths(variable).select([int(kept[np.argmax(w)])])
        for variable, (kept, w) in weights.items()
    }
    averaged = graph.with_candidates(people=representative)
    for factor in graph.factors:
        table = np.asarray(graph.log_table(factor), dtype=float)
        for axis, variable in enumerate(factor.variables):
            if variable in weights:
                table = _expect(table, axis, *weights[variable])
        averaged._cache[factor.name] = table  # same evidence: these are the exact tables
    return averaged
