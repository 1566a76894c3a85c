"""Check a whole command before a run: can the planner plan, and the judge judge, every clause?

A run that simulates for minutes and then ends "not obeyed: unknown relation '2'" wasted
the user's time on bad input. Every clause's verb must have a planner family (or be
absent) and its relation a relation family; and the judge must have a rule for the verb
and, for going, the relation. Otherwise the command is refused before the run, naming
the clause, the bad word and the supported ones (exit 2).

A verb the judge has no rule for but a user's plugin plans is reported "not judged" by a
judge that has that verdict; only a judge without it makes the verb bad input here.
"""

from __future__ import annotations

from collections.abc import Sequence

from factorgraph_nl.errors import UnknownNameError
from factorgraph_nl.sdc import SDC

__all__ = ["check_judgeable", "check_plannable", "clause_text"]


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


def _where(command: str, k: int, sdc: SDC) -> str:
    return f"clause {k} ({clause_text(command, sdc)!r})"


def check_plannable(command: str, sdcs: Sequence[SDC]) -> None:
    """Raise when a clause has a verb or relation no planner family is registered for.

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> parsed = parse_command("Go to the kitchen, then turn left")
    >>> check_plannable(parsed.command, parsed.sdcs)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.UnknownNameError: clause 1 ('turn left') has a verb the planner \
cannot plan 'turn'; valid choices: ...
    """
    from factorgraph_nl.models.registry import names

    verbs = set(names("verb"))
    relations = set(names("relation"))
    for k, sdc in enumerate(sdcs):
        lemmas = [n for n in (sdc.verb_lemma, sdc.verb_name) if n]
        if lemmas and not any(n.lower() in verbs for n in lemmas):
            raise UnknownNameError(
                f"{_where(command, k, sdc)} has a verb the planner cannot plan",
                value=sdc.verb_lemma or sdc.verb_name,
                choices=sorted(verbs),
                fix="say it with one of these verbs, or declare a verb family for it (@verb)",
            )
        if sdc.relation_name and sdc.relation_name.lower() not in relations:
            raise UnknownNameError(
                f"{_where(command, k, sdc)} has a relation the planner cannot plan",
                value=sdc.relation_name,
                choices=sorted(relations),
                fix="say it with one of these relations, or declare a relation family (@relation)",
            )


def _judge_rules() -> tuple[object, set[str]] | None:
    """The judge's rule lookup and names, when the judge has an open rule registry."""
    try:
        import factorgraph_nl.sim.judge  # noqa: F401  (declares the built-in rules)
        from factorgraph_nl.sim import judge_rules  # type: ignore[attr-defined]
    except ImportError:
        return None
    return judge_rules.lookup_rule, set(judge_rules.rule_names())


def check_judgeable(command: str, sdcs: Sequence[SDC]) -> None:
    """Raise when the judge could not judge a clause: no rule for its verb, or for going
    with its relation.

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> parsed = parse_command("Go to the kitchen.")
    >>> check_judgeable(parsed.command, parsed.sdcs)
    """
    from factorgraph_nl.sim.clauses import JUDGED_VERBS, normalise_verb
    from factorgraph_nl.sim.rules import RELATION_RULES

    registry = _judge_rules()
    for k, sdc in enumerate(sdcs):
        lemma = sdc.verb_lemma
        judged = normalise_verb(
            lemma, person_object=sdc.landmark_refers_to is not None, relation=sdc.relation_name
        )
        if registry is not None:
            lookup, rule_names = registry
            known = lookup(lemma) is not None or lookup(judged) is not None  # type: ignore[operator]
            choices = sorted(rule_names)
        else:
            known = judged in JUDGED_VERBS
            choices = list(JUDGED_VERBS)
        if lemma is not None and not known and registry is None:
            raise UnknownNameError(
                f"{_where(command, k, sdc)} has a verb the judge cannot judge",
                value=lemma,
                choices=choices,
                fix="say it with one of these verbs",
            )
        if (
            registry is None
            and lemma is not None
            and judged == "go"
            and not sdc.relation_name
            and sdc.landmark is None
        ):
            # "... and then return": a going to nowhere would count as done when it starts
            raise UnknownNameError(
                f"{_where(command, k, sdc)} names no place to go to, so the judge cannot judge it",
                value=lemma,
                fix="say where to go ('go back to the lobby')",
            )
        if judged == "go" and sdc.relation_name and sdc.relation_name not in RELATION_RULES:
            raise UnknownNameError(
                f"{_where(command, k, sdc)} has a relation the judge cannot judge",
                value=sdc.relation_name,
                choices=sorted(RELATION_RULES),
                fix="say it with one of these relations",
            )
