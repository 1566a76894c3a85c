"""Spatial description clauses (SDCs), the paper's shallow semantic structure (Sec. 3, Fig. 2).

An SDC has a figure, a verb, a spatial relation and a landmark, any of which may be
missing. A command is a sequence of SDCs (Eq. 3): "Meet the person at the kitchen" is
``SDC(verb="meet", landmark="the person")`` then ``SDC(relation="at", landmark="the kitchen")``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

__all__ = ["CONDITION_KINDS", "MODELLED_VERBS", "SDC", "Condition", "Phrase"]

#: The five verbs of motion the paper models; other verbs are kept and flagged.
MODELLED_VERBS: tuple[str, ...] = ("go", "follow", "meet", "avoid", "bring")
#: The kinds of condition a clause may carry ("wait until Tom arrives", "when you see her").
CONDITION_KINDS: tuple[str, ...] = ("until", "when", "once", "as soon as", "after", "before")


@dataclass(frozen=True)
class Phrase:
    """A stretch of the command: its text as written and its character span.

    Examples
    --------
    >>> command = "Go to the kitchen."
    >>> p = Phrase("the kitchen", 6, 17)
    >>> command[p.start:p.end] == p.text
    True
    """

    text: str
    start: int
    end: int

    @property
    def lower(self) -> str:
        """The text in lower case, as the parse JSON shows it.

        Examples
        --------
        >>> Phrase("The Kitchen", 6, 17).lower
        'the kitchen'
        """
        return self.text.lower()


@dataclass(frozen=True)
class SDC:
    """One spatial description clause.

    Parameters
    ----------
    figure, verb, relation, landmark : Phrase or None
        The four fields as written in the command; ``None`` when missing. An implicit
        figure ("(you)", the robot) is ``None`` here and ``"you"`` in JSON.
    verb_lemma : str or None
        The verb's lemma in lower case ("escort" for "escorting").
    verb_name : str or None
        The normalised verb: one of :data:`MODELLED_VERBS` when the meaning is the same
        ("escort" -> "bring"), otherwise the lemma itself.
    relation_name : str or None
        The normalised relation in lower case ("to", "away from").
    landmark_refers_to : str or None
        For a pronoun landmark, the phrase it resolves to ("him" -> "the visitor");
        ``"speaker"`` for "me".
    notes : tuple of str
        What the extractor noticed: a corrected typo, an unmodelled verb, an unresolved
        pronoun, a negation.
    negated : bool
        The verb is negated ("don't follow the nurse"). No factor models negation: a
        planner should refuse such an SDC rather than obey its positive reading.
    condition : Condition or None
        When the clause starts or ends: "wait at the elevators | until Tom arrives".

    Examples
    --------
    >>> sdc = SDC(verb=Phrase("Go", 0, 2), relation=Phrase("to", 3, 5),
    ...           landmark=Phrase("the kitchen", 6, 17), verb_lemma="go", verb_name="go",
    ...           relation_name="to")
    >>> sdc.to_json()
    {'figure': 'you', 'verb': 'go', 'relation': 'to', 'landmark': 'the kitchen'}
    >>> sdc.verb_modelled
    True
    """

    figure: Phrase | None = None
    verb: Phrase | None = None
    relation: Phrase | None = None
    landmark: Phrase | None = None
    verb_lemma: str | None = None
    verb_name: str | None = None
    relation_name: str | None = None
    landmark_refers_to: str | None = None
    notes: tuple[str, ...] = field(default=(), compare=False)
    negated: bool = False
    condition: Condition | None = None

    @property
    def verb_modelled(self) -> bool:
        """Whether the verb is one of the five modelled verbs (or absent).

        Examples
        --------
        >>> SDC(verb=Phrase("escort", 0, 6), verb_lemma="escort", verb_name="bring").verb_modelled
        True
        >>> SDC(verb=Phrase("dance", 0, 5), verb_lemma="dance", verb_name="dance").verb_modelled
        False
        >>> SDC(relation=Phrase("to", 0, 2), relation_name="to").verb_modelled  # verbless
        True
        """
        return self.verb_name is None or self.verb_name in MODELLED_VERBS

    @property
    def landmark_text(self) -> str | None:
        """The landmark phrase in lower case, or ``None``.

        Examples
        --------
        >>> SDC(landmark=Phrase("The Kitchen", 6, 17)).landmark_text
        'the kitchen'
        >>> SDC(verb=Phrase("stop", 0, 4)).landmark_text is None
        True
        """
        return self.landmark.lower if self.landmark is not None else None

    def to_json(self) -> dict[str, Any]:
        """The ``fgnl parse --json`` form: figure ("you" if implicit), verb, relation, landmark;
        ``refers_to`` when the landmark is a pronoun resolved to an earlier phrase ("him":
        "tom"), and ``condition`` when the clause has one. Readers may ignore both.

        The verb is the lemma as written ("escort"), not the normalised ``verb_name``.

        Examples
        --------
        >>> clause = SDC(figure=Phrase("Tom", 0, 3), verb=Phrase("escorts", 4, 11),
        ...              landmark=Phrase("the Nurse", 12, 21), verb_lemma="escort",
        ...              verb_name="bring")
        >>> clause.to_json()
        {'figure': 'tom', 'verb': 'escort', 'relation': None, 'landmark': 'the nurse'}
        """
        data: dict[str, Any] = {
            "figure": self.figure.lower if self.figure is not None else "you",
            "verb": self.verb_lemma,
            "relation": self.relation_name,
            "landmark": self.landmark_text,
        }
        if self.landmark_refers_to is not None:  # optional, as the condition is
            data["refers_to"] = self.landmark_refers_to
        if self.condition is not None:  # optional: readers that do not know it keep working
            data["condition"] = self.condition.to_json()
        return data


@dataclass(frozen=True)
class Condition:
    """When a clause holds: a kind (:data:`CONDITION_KINDS`) and a clause of its own.

    ``until``: the clause it belongs to lasts until the condition first holds, and the next
    clause starts then. ``when``, ``once``, ``as soon as``, ``after``: the clause starts only
    once the condition has held. ``before``: the clause is done before the condition holds.
    The condition's clause is an SDC whose figure is who does it ("Tom arrives"; ``None``:
    the robot, "you reach the kitchen") and whose verb is the event's lemma (``arrive``,
    ``reach``, ``see``, ``stop``, ``start``, ``leave``).

    Parameters
    ----------
    kind : str
        One of :data:`CONDITION_KINDS`.
    sdc : SDC
        The condition's own clause.
    span : Phrase
        The words of the condition as written, marker included ("until Tom arrives").
    refers_to : str or None
        For a pronoun ("until she stops"), the phrase it stands for ("maria").

    Examples
    --------
    >>> tom = SDC(figure=Phrase("Tom", 6, 9), verb=Phrase("arrives", 10, 17),
    ...           verb_lemma="arrive", verb_name="arrive")
    >>> Condition("until", tom, Phrase("until Tom arrives", 0, 17)).to_json()
    ... # doctest: +NORMALIZE_WHITESPACE
    {'kind': 'until',
     'sdc': {'figure': 'tom', 'verb': 'arrive', 'relation': None, 'landmark': None}}
    """

    kind: str
    sdc: SDC
    span: Phrase
    refers_to: str | None = None

    def to_json(self) -> dict[str, Any]:
        """``{"kind": ..., "sdc": {...}}``, plus ``"refers_to"`` for a pronoun.

        Examples
        --------
        >>> she = SDC(figure=Phrase("she", 0, 3), verb=Phrase("stops", 4, 9), verb_lemma="stop")
        >>> until = Condition("until", she, Phrase("until she stops", 0, 15), "maria")
        >>> until.to_json()["refers_to"]
        'maria'
        """
        data: dict[str, Any] = {"kind": self.kind, "sdc": self.sdc.to_json()}
        if self.refers_to is not None:
            data["refers_to"] = self.refers_to
        return data
