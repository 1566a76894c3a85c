"""From BIO tags to SDCs: deterministic segmentation, normalisation, pronoun resolution.

Segmentation follows the paper (Fig. 2, Fig. 5). Each field fills the current SDC in
the order figure, verb, relation, landmark; a field that is already filled, or that
comes out of that order, starts a new SDC. A verb always starts a new SDC (keeping a
figure that came just before it). So "Go to the restroom" is one SDC (V, R, L) and
"Meet the person at the kitchen" is two: (V, L) then (R, L).
"""

from __future__ import annotations

from dataclasses import replace

from factorgraph_nl.language.lexicon import (
    VERB_NAMES,
    VERB_RELATIONS,
    VERBS_BRING_WITH_OBJECT,
    VERBS_GO_WITH_RELATION,
    normalise_verb,
)
from factorgraph_nl.language.mentions import SPEAKER_WORDS as _SPEAKER
from factorgraph_nl.language.mentions import THIRD_PERSON as _THIRD_PERSON
from factorgraph_nl.language.mentions import is_person
from factorgraph_nl.language.spelling import fuzzy_verb, normalise_relation
from factorgraph_nl.language.tokens import Token, lemmatise
from factorgraph_nl.sdc import SDC, Phrase

__all__ = ["FIELDS", "TAGS", "build_sdcs", "is_person", "spans_from_tags"]

#: The field letters of the BIO tags: figure, verb, relation, landmark.
FIELDS = ("F", "V", "R", "L")
TAGS = ("O", *(f"{p}-{f}" for f in FIELDS for p in "BI"))
_ORDER = {"F": 0, "V": 1, "R": 2, "L": 3}
_ATTR = {"F": "figure", "V": "verb", "R": "relation", "L": "landmark"}
# Verbs whose object is a person ("meet the plumber"), whatever the noun.
_PERSON_VERBS = frozenset({"follow", "meet", "bring", "avoid"})
_DEICTIC = frozenset({"here", "there", "it", "this", "that"})
_TURN_VERBS = frozenset({"take", "make", "hang"})


def spans_from_tags(tags: list[str]) -> list[tuple[str, int, int]]:
    """Field spans ``(field, first token, one past last token)`` from BIO tags.

    An ``I-`` tag that does not continue its field opens a new span, so every tag
    sequence the CRF can produce has a reading.

    Examples
    --------
    >>> spans_from_tags(["B-V", "B-R", "B-L", "I-L", "O", "I-L"])
    [('V', 0, 1), ('R', 1, 2), ('L', 2, 4), ('L', 5, 6)]
    """
    spans: list[tuple[str, int, int]] = []
    for i, tag in enumerate(tags):
        if tag == "O":
            continue
        prefix, field = tag.split("-", 1)
        if prefix == "I" and spans and spans[-1][0] == field and spans[-1][2] == i:
            spans[-1] = (field, spans[-1][1], i + 1)
        else:
            spans.append((field, i, i + 1))
    return spans


def _phrase(text: str, tokens: list[Token], start: int, end: int) -> Phrase:
    a, b = tokens[start].start, tokens[end - 1].end
    return Phrase(text[a:b], a, b)


def _verb_lemma(words: list[str]) -> tuple[str, str | None]:
    """The lemma of a (possibly multi-word) verb phrase, and a note if a typo was fixed."""
    first = lemmatise(words[0])
    lemma = " ".join([first, *(w.lower() for w in words[1:])])
    if lemma in VERB_NAMES or first in VERB_NAMES:
        return lemma, None
    corrected = fuzzy_verb(words[0])
    if corrected is not None:
        return " ".join([corrected, *(w.lower() for w in words[1:])]), (
            f"read {words[0]!r} as {corrected!r}"
        )
    return lemma, None


_NEGATORS = frozenset({"don't", "dont", "don’t", "not", "never", "no"})
_SKIPPABLE = frozenset({"please", "ever", "you", "just", "do", "to", "kindly"})
# Negators that negate the clause after them even where the tagger left its verb out
# ("and don't go through the lobby", "but not through the lobby"). "no" is left out: "No,
# go to the kitchen" does not negate the going. "without" negates only a clause with a
# place in it ("without going past the lab"), not "without stopping" or "without delay".
_CLAUSE_NEGATORS = _NEGATORS - {"no"}


def _negated_before(tokens: list[Token], start: int, end: int, *, placed: bool = False) -> bool:
    """Whether a clause negator lies in ``tokens[start:end]`` (the words before a clause).

    ``placed``: the clause has a relation or landmark, so a "without" just before it
    negates it too.

    Examples
    --------
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> toks = tokenise("go to the kitchen but not through the lobby")
    >>> _negated_before(toks, 4, 6), _negated_before(toks, 0, 0)
    (True, False)
    >>> toks = tokenise("go to the kitchen without going past the lab")
    >>> _negated_before(toks, 4, 5), _negated_before(toks, 4, 5, placed=True)
    (False, True)
    """
    if placed and start < end and tokens[end - 1].lower == "without":
        return True  # (only right before the clause: "without delay, then go" is no negation)
    return any(t.lower in _CLAUSE_NEGATORS for t in tokens[start:end])


def _is_negated(tokens: list[Token], verb_start: int) -> bool:
    """Whether a negator comes just before the verb: "don't follow", "please do not go".

    Examples
    --------
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> toks = tokenise("Please do not follow him")
    >>> _is_negated(toks, 3), _is_negated(tokenise("follow him"), 0)
    (True, False)
    """
    for i in range(verb_start - 1, max(verb_start - 4, -1), -1):
        low = tokens[i].lower
        if low in _NEGATORS:
            return True
        if low not in _SKIPPABLE:
            return False
    return False


def build_sdcs(text: str, tokens: list[Token], tags: list[str]) -> tuple[SDC, ...]:
    """Group tagged spans into SDCs and fill in lemmas, names and pronoun referents.

    Examples
    --------
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> text = "Meet the nurse at the kitchen"
    >>> tags = ["B-V", "B-L", "I-L", "B-R", "B-L", "I-L"]
    >>> [s.to_json() for s in build_sdcs(text, tokenise(text), tags)]
    [{'figure': 'you', 'verb': 'meet', 'relation': None, 'landmark': 'the nurse'},
     {'figure': 'you', 'verb': None, 'relation': 'at', 'landmark': 'the kitchen'}]
    """
    groups: list[dict[str, tuple[int, int]]] = []
    for field, start, end in spans_from_tags(tags):
        current = groups[-1] if groups else None
        starts_new = (
            current is None
            or field in current
            or any(_ORDER[f] > _ORDER[field] for f in current)
            or (field == "V" and set(current) != {"F"})
        )
        if starts_new:
            groups.append({})
        groups[-1][field] = (start, end)
    sdcs: list[SDC] = []
    last_person: Phrase | None = None
    last_place: Phrase | None = None
    previous_end = 0  # the token after the previous clause
    for group in groups:
        fields = {_ATTR[f]: _phrase(text, tokens, a, b) for f, (a, b) in group.items()}
        first = min(a for a, _ in group.values())
        placed = "R" in group or "L" in group
        negated_clause = _negated_before(tokens, previous_end, first, placed=placed)
        previous_end = max(b for _, b in group.values())
        notes: list[str] = []
        verb_lemma = verb_name = relation_name = refers_to = None
        landmark = fields.get("landmark")
        if landmark is not None:
            low = landmark.lower
            if low in _SPEAKER:
                refers_to = "speaker"
            elif low == "here":
                refers_to = "here"  # where the speaker is (the robot, with no speaker)
            elif low == "there":
                if last_place is not None:
                    refers_to = last_place.lower
                else:
                    notes.append("'there' has no earlier place to refer to")
            elif low in _THIRD_PERSON:
                if last_person is not None:
                    refers_to = last_person.lower
                else:
                    notes.append(f"pronoun {landmark.text!r} has no earlier person to refer to")
            elif is_person(landmark):
                last_person = landmark
        negated = False
        if "V" in group:
            a, b = group["V"]
            verb_lemma, note = _verb_lemma([t.text for t in tokens[a:b]])
            if note:
                notes.append(note)
            # (A negator tagged as the verb, "follow the nurse, not the doctor", negates too.)
            negated = _is_negated(tokens, a) or negated_clause or _negated_before(tokens, a, b)
            if negated:
                notes.append(f"the verb {verb_lemma!r} is negated; negation is not modelled")
            with_person = (
                "R" in group
                and fields["relation"].lower == "with"
                and (is_person(landmark) or refers_to is not None)
            )
            verb_name = normalise_verb(
                verb_lemma,
                direct_object="R" not in group and landmark is not None,
                with_person=with_person,
            )
            if (
                verb_lemma in _TURN_VERBS
                and landmark is not None
                and (landmark.lower.split()[-1] in ("left", "right"))
            ):
                verb_name = "turn"  # "take a left", "make the second right": a turn, not bring
            if verb_name not in VERB_NAMES.values():
                notes.append(f"verb {verb_lemma!r} is not one of the five modelled verbs")
        elif negated_clause:
            negated = True
            notes.append("the clause is negated; negation is not modelled")
        person = landmark is not None and (is_person(landmark) or refers_to is not None)
        if landmark is not None and refers_to is None and not person:
            if "R" not in group and verb_name in _PERSON_VERBS:
                last_person = landmark  # "greet the plumber": whom one meets is a person
            elif landmark.lower not in _DEICTIC:
                last_place = landmark
        if "R" in group:
            relation_name = normalise_relation(fields["relation"].text)
            if verb_lemma in VERBS_GO_WITH_RELATION and not person:
                verb_name = "go"  # "get out of the kitchen"
        elif verb_lemma in VERB_RELATIONS and landmark is not None and not person:
            verb_name, relation_name = VERB_RELATIONS[verb_lemma]
            notes.append(f"read {verb_lemma!r} as {verb_name!r} {relation_name!r}")
        sdcs.append(
            SDC(
                **fields,
                verb_lemma=verb_lemma,
                verb_name=verb_name,
                relation_name=relation_name,
                landmark_refers_to=refers_to,
                notes=tuple(notes),
                negated=negated,
            )
        )
    from factorgraph_nl.language.clauses import everyday_rules

    return _while_going(text, tuple(everyday_rules(text, list(_drop_reflexives_and_idioms(sdcs)))))


# "Get yourself to the kitchen": a reflexive object of a motion verb is the figure itself,
# so the verb is intransitive and the destination that follows belongs to it.
_REFLEXIVES = frozenset({"yourself", "yourselves", "itself", "oneself"})
# "on your way to the copy room": the idiom says "while going", it names no landmark.
_WAY = frozenset({"your way", "the way", "my way", "its way", "our way", "their way"})


def _drop_reflexives_and_idioms(sdcs: list[SDC]) -> tuple[SDC, ...]:
    """Apply the two rules above after segmentation.

    Examples
    --------
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> text = "Get yourself to the kitchen"
    >>> tags = ["B-V", "B-L", "B-R", "B-L", "I-L"]
    >>> [s.to_json() for s in build_sdcs(text, tokenise(text), tags)]
    [{'figure': 'you', 'verb': 'get', 'relation': 'to', 'landmark': 'the kitchen'}]
    >>> text = "Avoid Maria on your way to the lab"
    >>> tags = ["B-V", "B-L", "B-R", "B-L", "I-L", "B-R", "B-L", "I-L"]
    >>> [s.to_json()["landmark"] for s in build_sdcs(text, tokenise(text), tags)]
    ['maria', 'the lab']
    """
    out: list[SDC] = []
    for sdc in sdcs:
        if sdc.verb is None and sdc.relation_name in ("on", "along") and sdc.landmark_text in _WAY:
            continue
        previous = out[-1] if out else None
        if (
            previous is not None
            and previous.landmark is None
            and previous.relation is None
            and previous.verb is not None
            and previous.notes
            and any("reflexive" in n for n in previous.notes)
            and sdc.verb is None
        ):
            out[-1] = replace(
                previous,
                relation=sdc.relation,
                landmark=sdc.landmark,
                relation_name=sdc.relation_name,
                landmark_refers_to=sdc.landmark_refers_to,
            )
            continue
        if sdc.verb is not None and sdc.relation is None and sdc.landmark_text in _REFLEXIVES:
            sdc = replace(
                sdc,
                landmark=None,
                # "get/take/walk yourself to ...": without an object these verbs mean go
                verb_name="go"
                if sdc.verb_lemma in VERBS_BRING_WITH_OBJECT
                else normalise_verb(sdc.verb_lemma, direct_object=False),
                notes=(*sdc.notes, f"reflexive {sdc.landmark.text!r} is the figure itself"),
            )
        out.append(sdc)
    return tuple(out)


# "avoid the nurse while you go to the lab": the go clause is how the avoiding is done (its
# destination), not a second task after it, as in "avoid the nurse on your way to the lab".
_WHILE = ("while", "as", "whilst", "on the way", "on your way")


def _while_going(text: str, sdcs: tuple[SDC, ...]) -> tuple[SDC, ...]:
    """Make "while (you) go(ing) to L" after an avoid clause that clause's destination.

    Examples
    --------
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> text = "Avoid Kim while going to the lab"
    >>> tags = ["B-V", "B-L", "O", "B-V", "B-R", "B-L", "I-L"]
    >>> [s.to_json()["verb"] for s in build_sdcs(text, tokenise(text), tags)]
    ['avoid', None]
    """
    out = list(sdcs)
    for i in range(1, len(out)):
        sdc, before = out[i], out[i - 1]
        if sdc.verb is None or sdc.verb_name != "go" or sdc.relation is None:
            continue
        owner = next((s for s in reversed(out[:i]) if s.verb is not None), None)
        if owner is None or owner.verb_name != "avoid":
            continue
        last = max(
            p.end for p in (before.figure, before.verb, before.relation, before.landmark) if p
        )
        gap = text[last : sdc.verb.start].lower()
        words = " ".join(gap.replace(",", " ").split())
        if not any(words == w or words.startswith(w + " ") for w in _WHILE):
            continue
        out[i] = replace(
            sdc,
            verb=None,
            verb_lemma=None,
            verb_name=None,
            notes=(
                *sdc.notes,
                f"{words!r} {sdc.verb.text!r}: read as the avoid clause's destination",
            ),
        )
    return tuple(out)
