"""The open registry of judge rules: one rule per verb, declared with :func:`judge_rule`.

A *judge rule* says, for one verb, whether a clause with that verb held on its part of a run.
The built-in verbs (go, follow, meet, avoid, bring, wait, stop, return, come) are declared
with the same decorator a user's module uses, so a user who adds a verb to the planner (a
verb family in :mod:`factorgraph_nl.models.registry`) can say how the judge reads it::

    import numpy as np
    from factorgraph_nl.sim.judge_rules import judge_rule
    from factorgraph_nl.sim.rules import Check

    @judge_rule("retreat", person=True)
    def retreat(clause):                      # a ClauseContext in
        gap = clause.distance()               # robot-to-person distance per step
        return Check(gap >= gap[0] + 3.0, lambda j: f"{gap[0]:.1f} m -> {gap[j]:.1f} m")

A rule receives a :class:`ClauseContext` (the clause, its segment of the run, the landmark
resolved to a region or a person's track, the destination) and returns a
:class:`~factorgraph_nl.sim.rules.Check`: ``holds[j]`` says whether the clause is satisfied
if its part of the run ends at local step ``j``. A verb with no rule is *not judged*: the
verdict says so instead of "obeyed" or "not obeyed".

Rules are looked up by the SDC's verb lemma first ("return" has its own rule although the
parser's tables read it as "go"), then by the verb the lemma normalises to
(:func:`~factorgraph_nl.sim.clauses.normalise_verb`: "escort" is bring).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.sim.regions import Region
from factorgraph_nl.sim.rules import Check, Segment, Thresholds

__all__ = [
    "ClauseContext",
    "JudgeRule",
    "JudgeRuleError",
    "judge_rule",
    "lookup_rule",
    "rule_names",
    "unregister_rule",
]


class JudgeRuleError(FgnlError):
    """A judge rule was declared twice, or under a bad name.

    Examples
    --------
    >>> str(JudgeRuleError("judge rule 'go' exists; fix: pass replace=True"))
    "judge rule 'go' exists; fix: pass replace=True"
    """


@dataclass(frozen=True)
class JudgeRule:
    """One registered rule: its name, its function and what it needs.

    ``person``: the clause's landmark must be a person (follow, meet, avoid, bring): the
    judge finds them (the only person in the run when the landmark names none) and fails the
    clause, with a reason, when there is nobody. ``standing``: a clause without a destination
    is a standing order (avoid): it holds from its start to the end of the run and does not
    hold up the clauses after it.

    Examples
    --------
    >>> JudgeRule("go", lambda clause: None).person
    False
    """

    name: str
    function: Callable[[ClauseContext], Check]
    person: bool = False
    standing: bool = False


_RULES: dict[str, JudgeRule] = {}


def judge_rule(
    name: str,
    *,
    aliases: tuple[str, ...] = (),
    person: bool = False,
    standing: bool = False,
    replace: bool = False,
) -> Callable[[Callable[[ClauseContext], Check]], Callable[[ClauseContext], Check]]:
    """Declare the judge rule of a verb (and its aliases), as a decorator.

    Parameters
    ----------
    name : str
        The verb lemma, as the parser writes it (case-folded).
    aliases : tuple of str
        Other lemmas judged by the same rule.
    person : bool
        The landmark must be a person (see :class:`JudgeRule`).
    standing : bool
        A clause without a destination is a standing order (see :class:`JudgeRule`).
    replace : bool
        Allow replacing a rule that exists.

    Raises
    ------
    JudgeRuleError
        The name is empty, or declared already and ``replace`` is false.

    Examples
    --------
    >>> @judge_rule("hover")
    ... def hover(clause):
    ...     return clause.fail("hovering is not a thing")
    >>> lookup_rule("Hover").name
    'hover'
    >>> unregister_rule("hover")
    """

    def register(function: Callable[[ClauseContext], Check]) -> Callable[[ClauseContext], Check]:
        for each in (name, *aliases):
            key = " ".join(str(each).lower().split())
            if not key:
                raise JudgeRuleError(
                    f"judge rule name {each!r} is empty; fix: name the verb, e.g. 'retreat'"
                )
            if key in _RULES and not replace:
                raise JudgeRuleError(
                    f"judge rule {key!r} exists (rules: {', '.join(rule_names())}); "
                    "fix: pick another name or pass replace=True"
                )
            _RULES[key] = JudgeRule(key, function, person, standing)
        return function

    return register


def lookup_rule(name: str | None) -> JudgeRule | None:
    """The rule declared for a verb lemma, or ``None``.

    Examples
    --------
    >>> import factorgraph_nl.sim.judge  # declares the built-in rules
    >>> lookup_rule("follow").person, lookup_rule("dance") is None
    (True, True)
    """
    if name is None:
        return None
    return _RULES.get(" ".join(name.lower().split()))


def rule_names() -> tuple[str, ...]:
    """Every verb with a judge rule, sorted.

    Examples
    --------
    >>> import factorgraph_nl.sim.judge
    >>> {"go", "follow", "wait", "stop", "return"} <= set(rule_names())
    True
    """
    return tuple(sorted(_RULES))


def unregister_rule(name: str) -> None:
    """Remove a verb's rule (no error when it has none).

    Examples
    --------
    >>> unregister_rule("no such verb")
    """
    _RULES.pop(" ".join(name.lower().split()), None)


@dataclass(frozen=True)
class ClauseContext:
    """What a rule sees: one clause and its part of the run.

    Attributes
    ----------
    verb : str
        The rule's name.
    lemma, relation, landmark : str or None
        As the SDC gives them.
    segment : Segment
        The robot's steps from the clause's start to the end of the run.
    region : Region or None
        The landmark as a region (a person as a moving disc), from the clause's start.
    person : str or None
        The person the clause is about (for a ``person`` rule, never ``None``).
    track : ndarray or None
        That person's positions over the segment, (n, 2), NaN where absent.
    destination : Region or None
        Where the clause ends ("follow P | to L"), from the clause's start.
    robot_start : ndarray
        Where the robot was at the start of the run, (2,).
    speaker : ndarray or None
        The speaker's positions over the segment, (n, 2), when the run has one.
    people : mapping
        Everyone's positions over the segment.

    Examples
    --------
    >>> seg = Segment(0, np.arange(3.0), np.zeros((3, 2)), Thresholds())
    >>> clause = ClauseContext("stop", "stop", None, None, seg, robot_start=np.zeros(2))
    >>> clause.fail("nope").holds.tolist()
    [False, False, False]
    """

    verb: str
    lemma: str | None
    relation: str | None
    landmark: str | None
    segment: Segment
    region: Region | None = None
    person: str | None = None
    track: np.ndarray | None = None
    destination: Region | None = None
    robot_start: np.ndarray | None = None
    speaker: np.ndarray | None = None
    people: Mapping[str, np.ndarray] | None = None
    unknown: str = ""
    extra: Mapping[str, Any] | None = None

    @property
    def thresholds(self) -> Thresholds:
        """The judge's numbers for this run.

        Examples
        --------
        >>> seg = Segment(0, np.arange(1.0), np.zeros((1, 2)), Thresholds(stop_distance=0.2))
        >>> ClauseContext("stop", None, None, None, seg).thresholds.stop_distance
        0.2
        """
        return self.segment.thresholds

    def distance(self) -> np.ndarray:
        """Robot-to-person distance per step of the segment (inf where the person is absent).

        Examples
        --------
        >>> seg = Segment(0, np.arange(2.0), np.zeros((2, 2)), Thresholds())
        >>> track = np.array([[3.0, 4.0], [np.nan, np.nan]])
        >>> ClauseContext("meet", None, None, None, seg, track=track).distance().tolist()
        [5.0, inf]
        """
        if self.track is None:
            return np.full(self.segment.size, np.inf)
        gap = np.linalg.norm(self.segment.robot - self.track, axis=1)
        return np.where(np.isnan(gap), np.inf, gap)

    def fail(self, reason: str, step: int | None = None) -> Check:
        """A check that never holds, with ``reason`` (broken at local ``step``, default the end).

        Examples
        --------
        >>> seg = Segment(0, np.arange(2.0), np.zeros((2, 2)), Thresholds())
        >>> check = ClauseContext("go", None, None, None, seg).fail("no such place", 0)
        >>> check.explain(1), check.broken_at(1)
        ('no such place', 0)
        """
        size = self.segment.size
        return Check(
            np.zeros(size, dtype=bool),
            lambda j: reason,
            (lambda j: j) if step is None else (lambda j: min(step, j)),
        )

    def inside_destination(self) -> tuple[np.ndarray, str]:
        """Per step, whether the robot is inside the destination (all true without one), and
        the words that say so.

        Examples
        --------
        >>> seg = Segment(0, np.arange(2.0), np.array([[0.0, 0], [5, 0]]), Thresholds())
        >>> room = Region.disc("room", (5.0, 0.0), 1.0)
        >>> inside, words = ClauseContext("meet", None, None, None, seg,
        ...                               destination=room).inside_destination()
        >>> inside.tolist(), words
        ([False, True], " inside 'room'")
        """
        if self.destination is None:
            return np.ones(self.segment.size, dtype=bool), ""
        return self.destination.inside(self.segment.robot), f" inside {self.destination.name!r}"
