"""Word lists the extractor uses: CRF lexicon features and the normalisation tables.

The lexicons are features, not rules: the CRF learns how much to trust them, and the
held-out split (see ``data/language/README.md``) holds words that are in none of them.
"""

from __future__ import annotations

__all__ = [
    "KNOWN_VERBS",
    "MOTION_VERBS",
    "MULTIWORD_VERBS",
    "PERSON_WORDS",
    "PLACE_WORDS",
    "PRONOUNS",
    "RELATIONS",
    "RELATION_NAMES",
    "VERB_NAMES",
    "VERB_RELATIONS",
    "normalise_verb",
]


def _alts(text: str) -> list[str]:
    return text.split("|")


def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


#: Verb lemma -> modelled verb, where the meaning is the same (the issue's table).
VERB_NAMES: dict[str, str] = {
    **dict.fromkeys(
        _alts(
            "go|walk|head|move|proceed|drive|come|navigate|travel|run|return|reach|roll|"
            "hurry|wander|get to|make your way|make way"
        ),
        "go",
    ),
    **dict.fromkeys(
        _alts(
            "follow|trail|tail|chase|shadow|pursue|stalk|go after|come after|chase after|run after|"
            "stay behind|stay close to|keep close to|stay with|keep up with|"
            "stick with|go along with"
        ),
        "follow",
    ),
    **dict.fromkeys(
        _alts(
            "bring|escort|take|lead|guide|fetch|carry|deliver|accompany|get|show|walk|"
            "usher|drive|go get|go fetch|come get|pick up|grab|collect"
        ),
        "bring",
    ),
    **dict.fromkeys(
        _alts(
            "avoid|evade|dodge|elude|stay away from|keep clear of|keep away from|"
            "steer clear of|keep your distance from|stay clear of|keep off|"
            "get away from|run away from|flee|flee from|escape|escape from|"
            "stay out of the way of|keep out of the way of|get out of the way of"
        ),
        "avoid",
    ),
    **dict.fromkeys(
        _alts(
            "meet|find|join|catch up with|meet up with|catch|intercept|greet|approach|"
            "go meet|come meet|locate|go find|come find|go see|come see"
        ),
        "meet",
    ),
}
# "walk"/"drive"/"move" with a direct object mean bring ("walk the visitor to the lobby",
# "move the chair"); the segmenter says when the verb has one. Their default is go.
VERB_NAMES["walk"] = "go"
VERB_NAMES["drive"] = "go"
VERBS_BRING_WITH_OBJECT = frozenset(_words("walk drive take get move roll"))
#: Verbs whose path is in the verb ("leave the kitchen" is "go out of the kitchen"): lemma ->
#: (modelled verb, the relation they mean when none is written). Kept out of VERB_NAMES,
#: whose words are CRF features: these verbs tag as they did.
VERB_RELATIONS: dict[str, tuple[str, str]] = {
    "leave": ("go", "out of"),
    "exit": ("go", "out of"),
    "enter": ("go", "into"),
    "cross": ("go", "through"),
}
# Not "pass": "pass me the remote" hands something over (HuRIC says so, often).
# "get out of the kitchen", "get into the lounge": "get" with a relation and no person is go
# (with a person, "get the visitor", it is bring).
VERBS_GO_WITH_RELATION = frozenset({"get"})
# "come with me", "go with the nurse": accompanying a person is following them.
VERBS_FOLLOW_WITH = frozenset(_words("come go walk move head stay keep"))

#: Verbs whose words run past the first token (tagged V as a whole, see docs/language.md).
MULTIWORD_VERBS: tuple[str, ...] = tuple(sorted((v for v in VERB_NAMES if " " in v), key=len))

#: Single words the CRF sees as "motion verb" (lexicon feature).
MOTION_VERBS: frozenset[str] = frozenset(w for v in VERB_NAMES for w in [v.split()[0]]) | _words(
    "turn wait stop stand park enter exit leave cross pass circle search look "
    "grab put place open close inspect check give tell ask stay keep steer make "
    "pick remove clean switch wander patrol hand throw bump push pull rotate face"
)

#: Every verb lemma the lemmatiser may restore a silent "e" or a doubled consonant for.
KNOWN_VERBS: frozenset[str] = MOTION_VERBS | _words(
    "escape evade dodge chase guide usher approach return arrive move leave lose "
    "use see be have do like want need drive come take make give close place face "
    "rotate navigate proceed locate trail tail join accompany deliver wave dance "
    "hurry carry shadow pursue stalk greet intercept collect elude"
)

#: Relation phrases (lower case, longest first). Multi-word ones are matched as one.
RELATIONS: tuple[str, ...] = tuple(
    sorted(
        set(
            _alts(
                "to|into|in|at|towards|toward|away from|past|through|down|up|along|across|"
                "around|by|near|next to|beside|behind|in front of|out of|to the left of|"
                "to the right of|on the left of|on the right of|left of|right of|from|out|"
                "inside|outside|onto|on|over|under|between|beyond|until|till|as far as|"
                "all the way to|back to|up to|close to|far from|in the direction of|"
                "alongside|outside of|inside of|on top of|via|round|within|opposite|among|"
                "after|with|forward|forwards|backward|backwards|back|left|right|straight|"
                "ahead|straight ahead|out of the way of|nearby|near to|"
                "close by|away|upstairs|downstairs|home|over to|before|for|from behind|"
                "closer to|closer"
            )
        ),
        key=lambda r: (-len(r.split()), r),
    )
)

#: Spelling variants -> the normalised relation name (as ``fgnl parse --json`` prints it).
RELATION_NAMES: dict[str, str] = {
    "toward": "towards",
    "forwards": "forward",
    "backwards": "backward",
    "till": "until",
    "beside": "next to",
    "alongside": "next to",
    "near to": "near",
    "close to": "near",
    "close by": "near",
    "nearby": "near",
    "on the left of": "to the left of",
    "on the right of": "to the right of",
    "left of": "to the left of",
    "right of": "to the right of",
    "inside": "into",
    "inside of": "into",
    "outside of": "out of",
    "all the way to": "to",
    "up to": "to",
    "as far as": "to",
    "back to": "to",
    "closer to": "towards",
    "closer": "towards",
    "over to": "to",
    "onto": "on",
    "round": "around",
    "in the direction of": "towards",
    "far from": "away from",
    "straight ahead": "forward",
    "ahead": "forward",
    "straight": "forward",
    "tward": "towards",
    "twoards": "towards",
    "toawrds": "towards",
    "too": "to",
    "tot he": "to",
    "ot": "to",
    "int": "into",
    "awya from": "away from",
    # informal spellings of route directions and texting
    "thru": "through",
    "thro": "through",
    "2": "to",
}

PRONOUNS: dict[str, str] = {
    "him": "person",
    "her": "person",
    "them": "person",
    "me": "speaker",
    "us": "speaker",
    "it": "thing",
    "myself": "speaker",
}

PERSON_WORDS: frozenset[str] = _words(
    "person people man woman men women guy lady gentleman nurse visitor doctor patient "
    "guest kid child boy girl professor student teacher janitor manager boss colleague "
    "friend worker mailman postman courier officer guard security receptionist secretary "
    "engineer technician intern director someone somebody human father mother dad mom "
    "brother sister wife husband son daughter grandmother grandfather owner customer "
    "client stranger resident cleaner chef cook waiter delivery group team everyone "
    "anybody assistant researcher scientist supervisor host hostess user operator driver"
)

PLACE_WORDS: frozenset[str] = _words(
    "kitchen restroom bathroom lounge elevator elevators office hallway hall lobby room "
    "lab laboratory exit entrance stairs stairwell staircase door doors copier printer "
    "desk bedroom living dining garage corridor reception cafeteria library closet toilet "
    "balcony garden window table couch sofa bed fridge refrigerator microwave sink tv "
    "television shelf cabinet wall corner end area meeting conference classroom "
    "auditorium atrium foyer gym pantry storage basement attic porch yard parking lot "
    "building floor counter chair bench fountain machine vending station mailroom mailbox "
    "whiteboard bookshelf lamp plant cubicle cubicles workshop server studio bar den "
    "study nursery ward pharmacy exam waiting"
)


def normalise_verb(lemma: str, *, direct_object: bool = False, with_person: bool = False) -> str:
    """Return the modelled verb for a verb lemma, or the lemma itself when unmodelled.

    ``direct_object`` says whether the verb has a landmark with no relation before it:
    "walk the guest to the exit" is bring, "walk to the exit" is go. ``with_person``
    says whether its relation is "with" a person: "come with me" is follow.

    Examples
    --------
    >>> normalise_verb("escort"), normalise_verb("stay away from"), normalise_verb("wave")
    ('bring', 'avoid', 'wave')
    >>> normalise_verb("walk"), normalise_verb("walk", direct_object=True)
    ('go', 'bring')
    >>> normalise_verb("come", with_person=True), normalise_verb("leave")
    ('follow', 'go')
    """
    key = " ".join(lemma.lower().split())
    if key in VERB_RELATIONS:
        return VERB_RELATIONS[key][0]
    if direct_object and key in VERBS_BRING_WITH_OBJECT:
        return "bring"
    if with_person and key in VERBS_FOLLOW_WITH:
        return "follow"
    return VERB_NAMES.get(key, key)
