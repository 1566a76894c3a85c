"""A seeded template grammar that writes annotated commands for the training corpus.

The vocabulary and the template families are split in two: the held-out test file uses
names, places, roles, some verb synonyms, politeness frames and compound joiners that
never occur in the training file, so held-out accuracy measures generalisation.
"""

from __future__ import annotations

import numpy as np

__all__ = ["SPLITS", "generate"]


def _alts(text: str) -> list[str]:
    return text.split("|")


# --- vocabulary: (train, test) -------------------------------------------------------
_NAMES = (
    _alts(
        "Tom|Alice|Bob|Maria|Stefanie|Nick|Deb|Sarah|Kevin|Priya|Juan|Mei|Omar|Laura|"
        "Peter|Ana|James|Fatima"
    ),
    _alts("Hiroshi|Greta|Olu|Dmitri|Rosa|Liam|Ingrid|Kwame|Yusuf|Chloe"),
)
_ROLES = (
    _alts(
        "person|nurse|visitor|doctor|man|woman|guest|professor|student|patient|janitor|"
        "courier|boss|kid|guy|lady|manager|receptionist|two people|delivery person|"
        "tall man|woman in red"
    ),
    _alts(
        "plumber|intern|technician|new hire|security guard|old man|"
        "girl with the backpack|mail carrier|cleaner|lab assistant"
    ),
)
_DETS = (["the", "the", "the", "that", "this"], ["the", "the", "that"])
_PLACES = (
    _alts(
        "kitchen|restroom|bathroom|lounge|elevators|elevator|lobby|conference room|"
        "hallway|hall|exit|front door|stairs|copier|printer|break room|mail room|lab|"
        "office|reception desk|cafeteria|main entrance|living room|bedroom|"
        "water fountain|meeting room|supply closet|end of the hall|glass doors|"
        "coffee machine"
    ),
    _alts(
        "vending machine|server closet|atrium|loading dock|fire exit|pantry|library|"
        "robotics lab|bike rack|dining room|staircase|workshop"
    ),
)
_ROOMS = (
    _alts("32-331|room 214|room 110|32-G882|room 5|suite 300|36-212"),
    ["room 407", "34-501", "room 12", "office 9"],
)
_POSSESSIVE_PLACES = (
    ["my office", "Tom's office", "your charging station", "her desk", "my desk"],
    ["Greta's lab", "his cubicle", "our meeting room"],
)

# --- verbs: annotated surface forms ---------------------------------------------------
_GO = (
    _alts("go|go|go|walk|head|move|drive|navigate|travel|come|make your way|return|run"),
    _alts("proceed|go|walk|head|roll|move|hurry"),
)
_FOLLOW = (
    _alts("follow|follow|follow|trail|tail|chase|go after|keep up with"),
    ["follow", "shadow", "tail", "pursue", "stick with"],
)
_BRING = (
    _alts("bring|bring|escort|take|lead|guide|walk|accompany"),
    ["bring", "usher", "escort", "take", "guide"],
)
_AVOID = (
    _alts("avoid|avoid|stay away from|keep clear of|keep away from|dodge|evade"),
    ["avoid", "steer clear of", "stay clear of", "keep your distance from"],
)
_MEET = (
    _alts("meet|meet|find|join|catch up with|meet up with|greet"),
    ["meet", "intercept", "find", "join", "catch up with"],
)
_OTHER = (
    _alts(
        "wait|stay|stop|park|turn|look|search|rest|halt|freeze|hover|sit|stand|charge|"
        "recharge|beep|watch|listen|relax|circle|patrol|dance|hold|return"
    ),
    ["pause", "linger", "idle", "spin", "scout"],
)

_GO_RELATIONS = (
    _alts(
        "to|to|to|into|towards|toward|past|through|down|in front of|next to|out of|"
        "away from|around|along|by|to the left of|to the right of|near|behind|in"
    ),
    _alts("to|into|towards|past|beside|alongside|inside|up to|across"),
)
_AT_RELATIONS = (
    _alts("at|at|in|near|by|next to|in front of|outside"),
    ["at", "beside", "inside", "close to"],
)
_TO_RELATIONS = (["to", "to", "into", "towards", "back to"], ["to", "into", "all the way to"])
_DIRECTIONS = (
    _alts("forward|back|left|right|straight ahead|backward"),
    ["forwards", "ahead", "backwards"],
)

# --- politeness and joiners -----------------------------------------------------------
_PREFIXES = (
    _alts(
        "please |Please |could [F you] please |can [F you] |Robot, |robot, please |"
        "I want [F you] to |I need [F you] to |would [F you] |hey robot, |okay, |now |"
        "go ahead and |[F you] should |[F you] need to |it's time to |your task is to |"
        "do me a favour and |if [F you] can, |robot, can [F you] |"
        "I would like [F you] to |hey, |alright, |so, |it is important that [F you] |"
        "make sure to |try to |[F you] must |it'd be nice if [F you] would |right, "
    ),
    _alts(
        "I'd like [F you] to |would [F you] kindly |Robot, could [F you] |um, |"
        "it would be great if [F you] could |computer, "
    ),
)
_SUFFIXES = (
    _alts(
        ".|.||| please.|!|, please| now.| right away.| quickly.| immediately.|"
        ", thank you very much.| if you can.| for me.| when you can.| at once.| asap.|"
        " carefully.| slowly please.|, ok?| and be quick.|?| without delay.|"
        " when you are ready.| at 3pm.| at noon.| in five minutes.| in 10 minutes.|"
        " tomorrow morning.| at 5 o'clock.| after lunch."
    ),
    [".", "", " thanks.", ", thank you.", " as soon as possible."],
)
_JOINERS = (
    _alts(
        ", then |. Then | and then |, next |. Next, |. After that, | and |"
        ", and once you're there, | then |; then |, and after that |. Afterwards, |"
        ". Once you get there, |. When you arrive, |, and when you're done, |"
        ". As soon as you arrive, |. After you are done, | and then please |"
        ", and if you can, |. Once that is done, "
    ),
    [". When you get there, ", ", after which ", " and afterwards ", ". Later, ", ", and finally "],
)

SPLITS = ("train", "test")


def _pick(rng: np.random.Generator, items: list[str]) -> str:
    return items[int(rng.integers(len(items)))]


class _Writer:
    """Builds one annotated command while remembering the people it mentioned."""

    def __init__(self, rng: np.random.Generator, split: int) -> None:
        self.rng = rng
        self.split = split

    def choose(self, pair: tuple[list[str], list[str]]) -> str:
        # the test split mostly, not only, uses its own words: a realistic mix
        side = self.split if self.split == 0 or self.rng.random() < 0.75 else 0
        return _pick(self.rng, pair[side])

    def person(self) -> str:
        roll = self.rng.random()
        if roll < 0.35:
            return f"[L {self.choose(_NAMES)}]"
        if roll < 0.45:
            return "[L me]"
        det = self.choose(_DETS)
        return f"[L {det} {self.choose(_ROLES)}]"

    def place(self) -> str:
        roll = self.rng.random()
        if roll < 0.15:
            return f"[L {self.choose(_ROOMS)}]"
        if roll < 0.25:
            return f"[L {self.choose(_POSSESSIVE_PLACES)}]"
        return f"[L the {self.choose(_PLACES)}]"

    def verb(self, pair: tuple[list[str], list[str]]) -> str:
        return f"[V {self.choose(pair)}]"

    def clause(self, pronoun_ok: bool) -> str:
        kind = _pick(self.rng, ["go", "go", "follow", "bring", "avoid", "meet", "other"])
        rel = lambda pair: f"[R {self.choose(pair)}]"  # noqa: E731
        who = (
            self.person()
            if not pronoun_ok or self.rng.random() < 0.6
            else (f"[L {_pick(self.rng, ['him', 'her', 'them'])}]")
        )
        if kind == "go":
            roll = self.rng.random()
            if roll < 0.12:
                return f"{self.verb(_GO)} [R {self.choose(_DIRECTIONS)}]"
            if roll < 0.3:
                return (
                    f"{self.verb(_GO)} [R {_pick(self.rng, ['down', 'through', 'along', 'past'])}]"
                    f" [L the {_pick(self.rng, ['hall', 'hallway', 'corridor'])}] "
                    f"{rel(_TO_RELATIONS)} {self.place()}"
                )
            if roll < 0.4:
                joiner = _pick(self.rng, [" and ", " and then ", ", "])
                return (
                    f"{self.verb(_GO)} {rel(_GO_RELATIONS)} {self.place()}{joiner}"
                    f"{rel(_GO_RELATIONS)} {self.place()}"
                )
            return f"{self.verb(_GO)} {rel(_GO_RELATIONS)} {self.place()}"
        if kind == "follow":
            if self.rng.random() < 0.5:
                return f"{self.verb(_FOLLOW)} {who}"
            return f"{self.verb(_FOLLOW)} {who} {rel(_TO_RELATIONS)} {self.place()}"
        if kind == "bring":
            if self.rng.random() < 0.2:
                return f"{self.verb(_BRING)} {who} {rel(_TO_RELATIONS)} [L me]"
            return f"{self.verb(_BRING)} {who} {rel(_TO_RELATIONS)} {self.place()}"
        if kind == "avoid":
            if self.rng.random() < 0.7:
                return f"{self.verb(_AVOID)} {who}"
            return f"{self.verb(_AVOID)} {who} {rel(_AT_RELATIONS)} {self.place()}"
        if kind == "meet":
            if self.rng.random() < 0.4:
                return f"{self.verb(_MEET)} {who}"
            return f"{self.verb(_MEET)} {who} {rel(_AT_RELATIONS)} {self.place()}"
        roll = self.rng.random()
        if roll < 0.4:
            return f"{self.verb(_OTHER)} {rel(_AT_RELATIONS)} {self.place()}"
        if roll < 0.6:
            return f"[V turn] [R {_pick(self.rng, ['left', 'right', 'around'])}]"
        return f"{self.verb(_OTHER)}"

    def command(self) -> str:
        n_clauses = 1 + int(self.rng.random() < 0.45) + int(self.rng.random() < 0.15)
        clauses = [self.clause(pronoun_ok=i > 0) for i in range(n_clauses)]
        if n_clauses > 1 and self.rng.random() < 0.15:
            first = "first " if self.split == 0 else _pick(self.rng, ["first ", "to start, "])
            clauses[0] = first + clauses[0]
        text = clauses[0]
        for clause in clauses[1:]:
            text += self.choose(_JOINERS) + clause
        text = self.choose(_PREFIXES) + text + self.choose(_SUFFIXES)
        return _surface(text, self.rng)


def _surface(line: str, rng: np.random.Generator) -> str:
    """Capitalise the first letter; sometimes lower-case everything or add a typo."""
    first = next((i for i, ch in enumerate(line) if ch.isalpha()), None)
    roll = rng.random()
    if first is not None and roll < 0.75:
        line = line[:first] + line[first].upper() + line[first + 1 :]
    elif roll > 0.95:
        line = line.upper()  # the field letters are capitals already
    if rng.random() < 0.12:
        line = _typo(line, rng)
    return line


def _typo(line: str, rng: np.random.Generator) -> str:
    """Swap, drop or double one letter inside one word of a bracketed field."""
    import re

    words = list(re.finditer(r"(?<=\s)[A-Za-z]{5,}(?=[\s\]])", line))
    if not words:
        return line
    m = words[int(rng.integers(len(words)))]
    word = m.group()
    i = int(rng.integers(1, len(word) - 2))
    kind = int(rng.integers(3))
    if kind == 0:
        new = word[:i] + word[i + 1] + word[i] + word[i + 2 :]
    elif kind == 1:
        new = word[:i] + word[i + 1 :]
    else:
        new = word[:i] + word[i] + word[i:]
    return line[: m.start()] + new + line[m.end() :]


def generate(split: str, count: int, seed: int) -> list[str]:
    """``count`` distinct annotated command lines of one split, reproducibly.

    Examples
    --------
    >>> generate("train", 3, seed=0) == generate("train", 3, seed=0)
    True
    >>> len(set(generate("test", 50, seed=1)))
    50
    """
    rng = np.random.default_rng(seed)
    writer = _Writer(rng, SPLITS.index(split))
    seen: dict[str, None] = {}
    attempts = 0
    while len(seen) < count and attempts < 50 * count:
        seen.setdefault(writer.command(), None)
        attempts += 1
    return list(seen)
