"""Event variables: when a clause's condition first holds ("until Tom arrives").

A clause with a condition (:class:`~factorgraph_nl.sdc.Condition`) adds one variable to its
grounding graph, ``event[k]``: the planning step at which the condition first holds, with
the labels ``held`` (it has held, at a step the controller observed) and ``not yet``
(it lies beyond what has been observed: in the future, maybe beyond the horizon). A
``condition`` factor binds it to the clause it gates: its path piece (``segment[k]``, or the
robot's path for a clause without one) and, for a condition about a person the clause is
also about, that person's state sequence.

The event is observed, never inferred: the robot detects it from what it sees
(:mod:`factorgraph_nl.control.conditions`) and the controller switches clauses on it, as it
switches on the inflection point. What a backend must do with it:

- an event that has held, or an ``until`` / ``before`` event that has not: nothing (the
  clause is planned as it is; an ``until`` clause goes on past the horizon);
- a ``when`` / ``once`` / ``as soon as`` / ``after`` event that has not held yet, with its
  clause in the graph: the clause must not start, so the only plan is to stay put. A backend
  that does not say it honours this (``plans_events = True``) refuses the graph through
  ``can_run``, saying why (:func:`event_refusal`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

from factorgraph_nl.sdc import SDC

__all__ = [
    "EVENT_LABELS",
    "GATING_KINDS",
    "EventVariable",
    "event_refusal",
    "event_variables",
    "events_spec",
    "gated_waiting",
    "observe_events",
]

#: The labels of an event variable.
EVENT_LABELS: tuple[str, ...] = ("held", "not yet")
#: Condition kinds that hold their clause back until the event.
GATING_KINDS = frozenset({"when", "once", "as soon as", "after"})


@dataclass(frozen=True)
class EventVariable:
    """One condition's event: its variable name, kind, words, clause and observed value.

    ``observed``: ``"held"`` or ``"not yet"``.

    Examples
    --------
    >>> e = EventVariable("event[0]", "until", "until Tom arrives", 0, "tom")
    >>> e.observed, e.gates
    ('not yet', False)
    """

    name: str
    kind: str
    words: str
    clause: int
    person: str | None = None
    observed: str = "not yet"

    @property
    def gates(self) -> bool:
        """Whether the clause may not start before the event (when, once, as soon as, after).

        Examples
        --------
        >>> EventVariable("event[1]", "when", "when you see her", 1).gates
        True
        """
        return self.kind in GATING_KINDS


def event_variables(sdcs: Sequence[SDC]) -> tuple[EventVariable, ...]:
    """The event variables of a command's clauses (none without conditions).

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> parsed = parse_command("When you see the nurse, follow her.")
    >>> [(e.name, e.kind, e.words, e.person) for e in event_variables(parsed.sdcs)]
    [('event[0]', 'when', 'When you see the nurse', 'the nurse')]
    """
    out = []
    for k, sdc in enumerate(sdcs):
        condition = sdc.condition
        if condition is None:
            continue
        event = condition.sdc
        person = condition.refers_to
        if person is None and event.verb_lemma != "reach":
            phrase = event.figure if event.figure is not None else event.landmark
            person = phrase.lower if phrase is not None else None
        out.append(EventVariable(f"event[{k}]", condition.kind, condition.span.text, k, person))
    return tuple(out)


def observe_events(events: Sequence[EventVariable], held: Any) -> tuple[EventVariable, ...]:
    """The events with ``observed`` set: ``held`` contains the clause indices that have held.

    Examples
    --------
    >>> e = (EventVariable("event[0]", "when", "when Tom arrives", 0),)
    >>> observe_events(e, {0})[0].observed
    'held'
    """
    return tuple(replace(e, observed="held" if e.clause in held else "not yet") for e in events)


def gated_waiting(graph: Any) -> list[EventVariable]:
    """The events of ``graph`` that hold one of its clauses back (gating, not yet held).

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> gated_waiting(SimpleNamespace(_grounding=None))
    []
    """
    structure = getattr(graph, "_grounding", None)
    events = getattr(structure, "events", ()) or ()
    return [e for e in events if e.gates and e.observed == "not yet"]


def event_refusal(graph: Any, backend: str) -> str:
    """Why ``backend`` (which does not honour events) cannot plan ``graph``; ``""`` if it can.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> event_refusal(SimpleNamespace(_grounding=None), "pgmpy")
    ''
    """
    waiting = gated_waiting(graph)
    if not waiting:
        return ""
    e = waiting[0]
    return (
        f"{backend} cannot plan a clause held back by a condition that has not held yet "
        f"({e.name}: {e.words!r}): the clause must not start before it; plan with a backend "
        "that honours events (enumerate)"
    )


def events_spec(graph: Any) -> tuple[list[Any], list[Any]]:
    """Spec nodes and edges for a graph's event variables and their condition factors.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> events_spec(SimpleNamespace(_grounding=None))
    ([], [])
    """
    from factorgraph_nl.graph.spec import SpecEdge, SpecNode
    from factorgraph_nl.graph.variables import person_path

    structure = getattr(graph, "_grounding", None)
    events = getattr(structure, "events", ()) or ()
    nodes: list[Any] = []
    edges: list[Any] = []
    variables = getattr(graph, "variables", {})
    for e in events:
        own = [f"{role}[{e.clause}]" for role in ("figure", "landmark", "segment")]
        if not any(name in variables for name in own):
            continue  # the clause is not in this planning step's graph
        label = f"{e.words} ({e.observed})"
        nodes.append(SpecNode(e.name, "variable", "event", label, f"t_e{e.clause + 1}", e.clause))
        factor = f"sdc{e.clause}.condition"
        nodes.append(SpecNode(factor, "factor", "condition", e.kind, "gate(t_e, s_φ)", e.clause))
        edges.append(SpecEdge(factor, e.name))
        # the piece of the robot's path the clause is grounded on (its whole path without one)
        piece = f"segment[{e.clause}]" if f"segment[{e.clause}]" in variables else "robot_path"
        edges.append(SpecEdge(factor, piece))
        for name in variables:
            entity = getattr(structure, "entities", {}).get(name[len("person_path[") : -1])
            if name.startswith("person_path[") and entity is not None and e.person is not None:
                words = {entity.name.lower(), *(a.lower() for a in entity.aliases)}
                bare = e.person.removeprefix("the ")
                if bare in words or e.person in words:
                    edges.append(SpecEdge(factor, person_path(entity.name)))
    return nodes, edges
