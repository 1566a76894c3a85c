"""Object-to-room statistics: P(room | object class), and object and room synonyms.

"The kitchen" should ground where the refrigerator is even when no place is named kitchen;
"the fridge" should ground the refrigerator. This module gives landmark models what they
need for that, from a table shipped in ``params/object_rooms.json``:

- :func:`room_given_object` — ``"refrigerator" -> {"kitchen": 0.83, ...}``, normalised;
- :func:`canonical_object`, :func:`canonical_room` — a phrase's head noun to the table's
  class or room name (plural and synonym handling: "fridges" -> "refrigerator",
  "break room" -> "kitchen"), or ``None``;
- :func:`object_synonyms`, :func:`room_synonyms` — the synonym tables.

The table is derived (:func:`build_table`) from the Housekeep human placement judgements
(MIT) and the ProcTHOR placement priors (Apache-2.0), see NOTICE, plus a hand-written
office extension: home data knows no conference room, printer room or elevator lobby.
Housekeep's ``frac_correct`` is a per-room *plausibility*, inflated in rooms with few
receptacles (closet, garage), so each room's scores are first divided by that room's mean
over all objects (a lift), then sharpened (squared) and normalised over rooms.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

from factorgraph_nl.models.paramfile import params_dir, read_params, write_params

__all__ = [
    "ROOMS",
    "build_table",
    "canonical_object",
    "canonical_room",
    "object_classes",
    "object_synonyms",
    "room_given_object",
    "room_synonyms",
    "write_table",
]

TABLE_FILE = "object_rooms.json"
ROOMS: tuple[str, ...] = (
    "kitchen",
    "restroom",
    "lounge",
    "conference room",
    "printer room",
    "office",
    "lobby",
    "hallway",
    "bedroom",
    "dining room",
    "storage room",
    "utility room",
    "closet",
    "garage",
    "gym",
    "playroom",
)
# Source room -> our room (several may merge: living and television rooms are lounges).
_HOUSEKEEP_ROOMS = {
    "bathroom": "restroom",
    "bedroom": "bedroom",
    "childs_room": "bedroom",
    "closet": "closet",
    "corridor": "hallway",
    "dining_room": "dining room",
    "exercise_room": "gym",
    "garage": "garage",
    "home_office": "office",
    "kitchen": "kitchen",
    "living_room": "lounge",
    "lobby": "lobby",
    "pantry_room": "kitchen",
    "playroom": "playroom",
    "storage_room": "storage room",
    "television_room": "lounge",
    "utility_room": "utility room",
}
_PROCTHOR_ROOMS = {
    "inKitchens": "kitchen",
    "inLivingRooms": "lounge",
    "inBedrooms": "bedroom",
    "inBathrooms": "restroom",
}
_PROCTHOR_WEIGHT = {0: 0.02, 1: 0.4, 2: 1.0}

# Hand-written office extension: P(room | object) for things an office has (sums to 1).
OFFICE_OBJECTS: dict[str, dict[str, float]] = {
    "refrigerator": {"kitchen": 0.85, "lounge": 0.1, "office": 0.05},
    "microwave": {"kitchen": 0.9, "lounge": 0.1},
    "coffee machine": {"kitchen": 0.75, "lounge": 0.2, "lobby": 0.05},
    "vending machine": {"kitchen": 0.35, "lounge": 0.35, "lobby": 0.2, "hallway": 0.1},
    "water fountain": {"hallway": 0.6, "kitchen": 0.2, "lobby": 0.2},
    "sink": {"kitchen": 0.5, "restroom": 0.5},
    "toilet": {"restroom": 1.0},
    "urinal": {"restroom": 1.0},
    "hand dryer": {"restroom": 1.0},
    "couch": {"lounge": 0.7, "lobby": 0.2, "office": 0.1},
    "armchair": {"lounge": 0.6, "lobby": 0.3, "office": 0.1},
    "tv": {"lounge": 0.6, "conference room": 0.35, "lobby": 0.05},
    "projector": {"conference room": 0.9, "lounge": 0.1},
    "whiteboard": {"conference room": 0.6, "office": 0.35, "hallway": 0.05},
    "table": {"conference room": 0.45, "kitchen": 0.25, "lounge": 0.2, "office": 0.1},
    "printer": {"printer room": 0.8, "office": 0.2},
    "copier": {"printer room": 0.95, "office": 0.05},
    "fax": {"printer room": 0.9, "office": 0.1},
    "desk": {"office": 0.9, "lobby": 0.05, "conference room": 0.05},
    "computer": {"office": 0.85, "conference room": 0.05, "printer room": 0.1},
    "bookshelf": {"office": 0.6, "lounge": 0.3, "conference room": 0.1},
    "plant": {"lobby": 0.4, "lounge": 0.3, "office": 0.2, "hallway": 0.1},
    "elevator": {"lobby": 0.8, "hallway": 0.2},
    "reception desk": {"lobby": 1.0},
    "workbench": {"office": 0.5, "storage room": 0.3, "garage": 0.2},
}
_OBJECT_SYNONYMS = {
    "fridge": "refrigerator",
    "icebox": "refrigerator",
    "sofa": "couch",
    "settee": "couch",
    "television": "tv",
    "telly": "tv",
    "monitor": "computer",
    "pc": "computer",
    "laptop": "computer",
    "coffee maker": "coffee machine",
    "espresso machine": "coffee machine",
    "coffeemaker": "coffee machine",
    "photocopier": "copier",
    "copy machine": "copier",
    "xerox": "copier",
    "drinking fountain": "water fountain",
    "bubbler": "water fountain",
    "lift": "elevator",
    "houseplant": "plant",
    "potted plant": "plant",
    "bookcase": "bookshelf",
    "shelf": "bookshelf",
    "lavatory": "toilet",
    "wc": "toilet",
    "washbasin": "sink",
    "basin": "sink",
    "screen": "projector",
    "white board": "whiteboard",
    "soda machine": "vending machine",
    "snack machine": "vending machine",
    "microwave oven": "microwave",
    "oven": "microwave",
    "dryer": "hand dryer",
}
_ROOM_SYNONYMS = {
    "kitchenette": "kitchen",
    "break room": "kitchen",
    "breakroom": "kitchen",
    "pantry": "kitchen",
    "cafeteria": "kitchen",
    "canteen": "kitchen",
    "bathroom": "restroom",
    "washroom": "restroom",
    "toilets": "restroom",
    "lavatory": "restroom",
    "men's room": "restroom",
    "ladies' room": "restroom",
    "men's restroom": "restroom",
    "women's restroom": "restroom",
    "wc": "restroom",
    "living room": "lounge",
    "common room": "lounge",
    "tv room": "lounge",
    "sitting room": "lounge",
    "meeting room": "conference room",
    "conference": "conference room",
    "boardroom": "conference room",
    "seminar room": "conference room",
    "copy room": "printer room",
    "print room": "printer room",
    "copier room": "printer room",
    "mail room": "printer room",
    "study": "office",
    "cubicle": "office",
    "cubicles": "office",
    "workspace": "office",
    "reception": "lobby",
    "entrance": "lobby",
    "foyer": "lobby",
    "entry": "lobby",
    "hall": "hallway",
    "corridor": "hallway",
    "passage": "hallway",
    "dining area": "dining room",
    "storage": "storage room",
    "storeroom": "storage room",
    "gym": "gym",
    "exercise room": "gym",
}


def _singular(word: str) -> str:
    """A light plural stripper: fridges -> fridge, boxes -> box, libraries -> library."""
    if len(word) > 4 and word.endswith("ies"):
        return word[:-3] + "y"
    if len(word) > 3 and word.endswith(("ches", "shes", "xes", "sses")):
        return word[:-2]
    if len(word) > 3 and word.endswith("s") and not word.endswith(("ss", "us")):
        return word[:-1]
    return word


def _clean(phrase: str) -> str:
    words = [
        w
        for w in str(phrase).lower().replace("_", " ").split()
        if w not in {"the", "a", "an", "this", "that", "my", "our", "your"}
    ]
    return " ".join(words)


def _candidates(phrase: str) -> list[str]:
    """The phrase, its singular, then its trailing words (head noun last), most specific first."""
    words = _clean(phrase).split()
    out = []
    for start in range(len(words)):
        tail = words[start:]
        out += [" ".join(tail), " ".join([*tail[:-1], _singular(tail[-1])])]
    return list(dict.fromkeys(w for w in out if w))


@lru_cache(maxsize=4)
def _table(directory: str) -> dict:
    return read_params(Path(directory) / TABLE_FILE, "object-rooms")


def _payload() -> dict:
    return _table(str(params_dir()))


def object_classes() -> list[str]:
    """Object classes the table knows, sorted.

    Examples
    --------
    >>> {"refrigerator", "toilet", "printer"} <= set(object_classes())
    True
    """
    return sorted(_payload()["rooms_given_object"])


def canonical_object(phrase: str) -> str | None:
    """The table's class for an object phrase ("the fridges" -> "refrigerator"), or None.

    Examples
    --------
    >>> canonical_object("the fridge"), canonical_object("two sofas"), canonical_object("joy")
    ('refrigerator', 'couch', None)
    """
    known = _payload()["rooms_given_object"]
    for candidate in _candidates(phrase):
        name = _OBJECT_SYNONYMS.get(candidate, candidate)
        if name in known:
            return name
    return None


def canonical_room(phrase: str) -> str | None:
    """The room type a phrase names ("the break room" -> "kitchen"), or None.

    Examples
    --------
    >>> canonical_room("the kitchen"), canonical_room("Break Room"), canonical_room("bathrooms")
    ('kitchen', 'kitchen', 'restroom')
    >>> canonical_room("the elevators") is None
    True
    """
    for candidate in _candidates(phrase):
        name = _ROOM_SYNONYMS.get(candidate, candidate)
        if name in ROOMS:
            return name
    return None


def room_given_object(class_name: str) -> dict[str, float]:
    """P(room | object class), normalised over :data:`ROOMS`; ``{}`` for an unknown class.

    Examples
    --------
    >>> rooms = room_given_object("fridge")
    >>> max(rooms, key=rooms.get), round(sum(rooms.values()), 6)
    ('kitchen', 1.0)
    >>> max(room_given_object("toilet"), key=room_given_object("toilet").get)
    'restroom'
    >>> room_given_object("unicorn")
    {}
    """
    name = canonical_object(class_name)
    if name is None:
        return {}
    return dict(_payload()["rooms_given_object"][name])


def object_synonyms() -> dict[str, str]:
    """Synonym -> object class.

    Examples
    --------
    >>> object_synonyms()["fridge"]
    'refrigerator'
    """
    return dict(_OBJECT_SYNONYMS)


def room_synonyms() -> dict[str, str]:
    """Synonym -> room type.

    Examples
    --------
    >>> room_synonyms()["break room"]
    'kitchen'
    """
    return dict(_ROOM_SYNONYMS)


def _normalise(scores: dict[str, float]) -> dict[str, float]:
    total = sum(scores.values())
    return {k: v / total for k, v in scores.items()} if total > 0 else {}


def _snake_to_words(name: str) -> str:
    return name.replace("_", " ").strip()


def _camel_to_words(name: str) -> str:
    out = "".join(" " + c.lower() if c.isupper() else c for c in name).strip()
    return {
        "t v stand": "tv stand",
        "c d": "cd",
        "television": "tv",
        "fridge": "refrigerator",
        "sofa": "couch",
        "house plant": "plant",
        "arm chair": "armchair",
    }.get(out, out)


def build_table(housekeep_json: str | Path, procthor_json: str | Path) -> dict:
    """Derive the shipped table from the two source files (see the module docstring).

    Examples
    --------
    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> hk = {"rooms": ["kitchen", "bathroom"], "objects": {"mug": {
    ...     "kitchen": {"frac_correct": 0.8}, "bathroom": {"frac_correct": 0.1}}}}
    >>> pt = {"inKitchens": {"Mug": 2}, "inBathrooms": {"Mug": 0}}
    >>> _ = (folder / "hk.json").write_text(json.dumps(hk))
    >>> _ = (folder / "pt.json").write_text(json.dumps(pt))
    >>> table = build_table(folder / "hk.json", folder / "pt.json")
    >>> max(table["rooms_given_object"]["mug"], key=table["rooms_given_object"]["mug"].get)
    'kitchen'
    """
    housekeep = json.loads(Path(housekeep_json).read_text())
    procthor = json.loads(Path(procthor_json).read_text())
    objects = housekeep["objects"]
    room_means = {}
    for room in housekeep["rooms"]:
        values = [o[room]["frac_correct"] for o in objects.values() if room in o]
        room_means[room] = max(sum(values) / max(len(values), 1), 1e-6)
    table: dict[str, dict[str, float]] = {}
    for name, rooms in objects.items():
        scores: dict[str, float] = {}
        for room, cell in rooms.items():
            ours = _HOUSEKEEP_ROOMS.get(room)
            if ours is not None:
                lift = cell["frac_correct"] / room_means[room]
                scores[ours] = scores.get(ours, 0.0) + lift**2
        table[_snake_to_words(name)] = _normalise(scores)
    for key, ours in _PROCTHOR_ROOMS.items():
        for name, value in procthor.get(key, {}).items():
            if value is None:
                continue
            word = _camel_to_words(name)
            table.setdefault(f"procthor:{word}", {})[ours] = _PROCTHOR_WEIGHT[int(value)]
    for key in [k for k in table if k.startswith("procthor:")]:
        word, prior = key.split(":", 1)[1], _normalise(table.pop(key))
        old = table.get(word)
        table[word] = (
            prior
            if not old
            else _normalise(
                {r: 0.5 * old.get(r, 0.0) + 0.5 * prior.get(r, 0.0) for r in set(old) | set(prior)}
            )
        )
    for word, hand in OFFICE_OBJECTS.items():
        old = table.get(word)
        table[word] = (
            dict(hand)
            if not old
            else _normalise(
                {r: 0.3 * old.get(r, 0.0) + 0.7 * hand.get(r, 0.0) for r in set(old) | set(hand)}
            )
        )
    rounded = {
        word: {r: round(p, 6) for r, p in sorted(rooms.items()) if round(p, 6) > 0}
        for word, rooms in sorted(table.items())
        if rooms
    }
    return {
        "rooms": list(ROOMS),
        "rooms_given_object": {w: _normalise(r) for w, r in rounded.items()},
        "sources": [
            "yashkant/housekeep cos_eor/scripts/orm/amt_data (MIT), via its DERIVED scores",
            "allenai/procthor procthor/databases/placement-annotations.json (Apache-2.0)",
            "hand-written office extension (factorgraph_nl.models.object_rooms.OFFICE_OBJECTS)",
        ],
    }


def write_table(out_dir: str | Path, source_dir: str | Path) -> Path:
    """Build the table from ``source_dir`` (the shared data folder) and write it.

    Examples
    --------
    >>> write_table("/nonexistent", "/nonexistent")
    Traceback (most recent call last):
    ...
    FileNotFoundError: ...
    """
    source = Path(source_dir)
    payload = build_table(
        source / "housekeep-object-room" / "object_room_scores.DERIVED.json",
        source / "procthor-placement" / "placement-annotations.json",
    )
    return write_params(Path(out_dir) / TABLE_FILE, "object-rooms", payload)
