"""Held back by bystanders: a clause is not done while people it is not about are in the way.

The controller's done rules (arrived, settled, inflection; see
:mod:`factorgraph_nl.control.controller`) read "staying costs no more than the best plan"
as "no future is a better example of the clause than what has been done". In a crowd it
can also mean that every better future crosses someone's personal space: a bystander
standing in the kitchen's door while the robot brings Ann to the kitchen. Stopping there
is waiting, not arriving.

:func:`without_bystanders` is the same graph with the clearance factor
(:mod:`factorgraph_nl.graph.clearance`) scored against the command's own people only (those
with a ``person_path`` variable: the person followed, brought, met or avoided); every other
table is reused as it is. :func:`held_back` says whether, on that graph, some plan beats
staying by more than the done rule allows (and by more than with the bystanders). The
controller then keeps the clause open, re-planning as usual, and its stall rule still ends
a wait that never ends.

Examples
--------
A bystander stands in the corridor between the robot and the kitchen: every way in crowds
them, so staying is the best plan. Without them, going on is clearly better: held back.
Once in the kitchen, nothing is.

>>> from factorgraph_nl.control import build_graph
>>> from factorgraph_nl.control.planning import solve_or_fallback
>>> from factorgraph_nl.testing import corridor_world, sdc
>>> from factorgraph_nl.world.path_config import CandidateConfig
>>> config = CandidateConfig(depth=2, max_paths=20, horizon_seconds=8)
>>> def graph_at(x):
...     history = [[x - 4.0, 1.0], [x - 2.0, 1.0], [x, 1.0]]  # driving east, towards it
...     return build_graph([sdc("go", "to", "kitchen")], corridor_world(), history=history,
...                        people={"bystander_1": [[17.2, 1.0]]}, candidates=config)
>>> solve = lambda g: solve_or_fallback(g, "enumerate")[0]
>>> solve(graph_at(15.0)).assignment["robot_path"]
'stay'
>>> [held_back(graph_at(x), solve, margin=1.0, gap=0.0) for x in (15.0, 19.0)]
[True, False]
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

from factorgraph_nl.control.replanning import _restricted
from factorgraph_nl.graph.clearance import command_people_spaces

__all__ = ["held_back", "without_bystanders"]

#: The clearance factor's name in every grounding graph.
CLEARANCE = "clearance.robot_path"


def without_bystanders(graph: Any) -> Any:
    """``graph`` with its clearance factor scored against the command's own people only.

    Every bystander's personal spaces are left out
    (:func:`~factorgraph_nl.graph.clearance.command_people_spaces`).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> g = example_graph()
    >>> bool((without_bystanders(g).log_table(next(
    ...     f for f in g.factors if f.name == CLEARANCE)) <= 0).all())
    True
    """
    spaces = dict(getattr(graph.evidence, "personal_spaces", {}) or {})
    kept, _ = command_people_spaces(graph, spaces)
    copy = _restricted(graph, range(len(graph.evidence.robot)))
    if len(kept) == len(spaces):
        return copy
    factor = next((f for f in graph.factors if f.name == CLEARANCE), None)
    if factor is None:
        return copy
    fewer = graph.with_evidence(replace(graph.evidence, personal_spaces=kept))
    copy._cache[CLEARANCE] = fewer.log_table(factor)  # the other tables do not read them
    return copy


def held_back(graph: Any, solve: Callable[[Any], Any], *, margin: float, gap: float) -> bool:
    """Whether bystanders hold the robot back: without their personal space, staying is
    worse than the best plan by more than ``margin`` nats, and by more than the ``gap`` it
    is worse by with them.

    ``solve`` plans a graph (the controller's backend over the graph's own candidates);
    ``margin`` is the done rule's own (``stay_margin`` for arrived, ``settle_margin`` for
    settled, ``tolerance`` for inflection).

    Examples
    --------
    See the module's: a bystander between the robot and the kitchen holds it back. Where
    nobody is about, staying is as much worse with them as without: nothing does.

    >>> from factorgraph_nl.testing import example_graph
    >>> from factorgraph_nl.control.planning import solve_or_fallback
    >>> graph, solve = example_graph(), lambda g: solve_or_fallback(g)[0]
    >>> gap = solve(_restricted(graph, [0])).cost - solve(graph).cost
    >>> held_back(graph, solve, margin=1.0, gap=gap)
    False
    """
    free = without_bystanders(graph)
    best = solve(free)
    stay = solve(_restricted(free, [0]))
    free_gap = stay.cost - best.cost
    return bool(free_gap > margin and free_gap > gap + 1e-9)
