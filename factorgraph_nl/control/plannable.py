"""Can the planner plan a command? Every verb and relation needs a registered family.

A command whose clause has a verb ("turn") or relation ("right") no family is registered
for would be planned with a neutral factor for it, that is, not planned at all: it is
refused before any work, naming the clause, the word and the supported ones.
"""

from __future__ import annotations

from collections.abc import Sequence

from factorgraph_nl.errors import UnknownNameError
from factorgraph_nl.sdc import SDC

__all__ = ["check_plannable", "clause_place", "clause_text"]


def clause_text(command: str, sdc: SDC) -> str:
    """The words of one clause as written (from its first field to its last).

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> parsed = parse_command("Go to the kitchen, then turn left")
    >>> clause_text(parsed.command, parsed.sdcs[1])
    'turn left'
    """
    phrases = [p for p in (sdc.figure, sdc.verb, sdc.relation, sdc.landmark) if p is not None]
    start = min(p.start for p in phrases)
    end = max(p.end for p in phrases)
    if start >= end:
        return " ".join(p.text for p in phrases)
    return " ".join(command[start:end].split())


def clause_place(command: str, k: int, sdc: SDC) -> str:
    """How messages name clause ``k`` (from 0): its number as a user counts (from 1), and
    its words.

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> parsed = parse_command("Go to the kitchen")
    >>> clause_place(parsed.command, 0, parsed.sdcs[0])
    "clause 1 ('Go to the kitchen')"
    """
    return f"clause {k + 1} ({clause_text(command, sdc)!r})"


def check_plannable(command: str, sdcs: Sequence[SDC]) -> None:
    """Raise when a clause has a verb or relation no planner family is registered for.

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> parsed = parse_command("Go to the kitchen, then spin around")
    >>> check_plannable(parsed.command, parsed.sdcs)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.UnknownNameError: clause 2 ('spin around') has a verb the planner \
cannot plan 'spin'; valid choices: ...
    >>> turn = parse_command("Go to the kitchen, then turn left")  # a route: planned as one
    >>> check_plannable(turn.command, turn.sdcs)
    """
    from factorgraph_nl.language.routes import route_of
    from factorgraph_nl.models.registry import names

    verbs = set(names("verb"))
    relations = set(names("relation"))
    for k, sdc in enumerate(sdcs):
        if route_of(sdc) is not None:
            continue  # "turn left", "the second door on your right": planned as routes
        lemmas = [n for n in (sdc.verb_lemma, sdc.verb_name) if n]
        if lemmas and not any(n.lower() in verbs for n in lemmas):
            raise UnknownNameError(
                f"{clause_place(command, k, sdc)} has a verb the planner cannot plan",
                value=sdc.verb_lemma or sdc.verb_name,
                choices=sorted(verbs),
                fix="say it with one of these verbs, or declare a verb family for it (@verb)",
            )
        if sdc.relation_name and sdc.relation_name.lower() not in relations:
            raise UnknownNameError(
                f"{clause_place(command, k, sdc)} has a relation the planner cannot plan",
                value=sdc.relation_name,
                choices=sorted(relations),
                fix="say it with one of these relations, or declare a relation family (@relation)",
            )
