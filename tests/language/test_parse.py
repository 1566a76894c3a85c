"""parse_command with the shipped model: tricky parses, the JSON contract, bad input."""

from __future__ import annotations

import json

import pytest

from factorgraph_nl.errors import LanguageError
from factorgraph_nl.language import MAX_COMMAND_CHARS, ParseResult, parse_command


def _rows(text: str) -> list[tuple]:
    return [
        (s["verb"], s["relation"], s["landmark"]) for s in parse_command(text).to_json()["sdcs"]
    ]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # paper examples (Fig. 2, Fig. 5)
        (
            "Meet the person at the kitchen.",
            [("meet", None, "the person"), (None, "at", "the kitchen")],
        ),
        (
            "Go to the restroom, and then follow the person.",
            [("go", "to", "the restroom"), ("follow", None, "the person")],
        ),
        (
            "Follow the person to the kitchen. Then move towards the bathroom. "
            "Next go down the hall to the lounge.",
            [
                ("follow", None, "the person"),
                (None, "to", "the kitchen"),
                ("move", "towards", "the bathroom"),
                ("go", "down", "the hall"),
                (None, "to", "the lounge"),
            ],
        ),
        # multi-word verbs and relations
        ("Stay away from the nurse", [("stay away from", None, "the nurse")]),
        (
            "Catch up with Alice at the front door",
            [("catch up with", None, "alice"), (None, "at", "the front door")],
        ),
        ("Go in front of the TV", [("go", "in front of", "the tv")]),
        ("Go to the left of the couch", [("go", "to the left of", "the couch")]),
        ("Go away from the kitchen", [("go", "away from", "the kitchen")]),
        # room numbers, politeness, vocatives, capitals
        ("Robot, take me to 32-331 please.", [("take", None, "me"), (None, "to", "32-331")]),
        ("Could you please navigate to room 214?", [("navigate", "to", "room 214")]),
        ("I WANT YOU TO FOLLOW THE NURSE", [("follow", None, "the nurse")]),
        # a typo in the verb
        ("folow the nurse to the lab", [("follow", None, "the nurse"), (None, "to", "the lab")]),
    ],
)
def test_tricky_parses(text: str, expected: list[tuple]) -> None:
    assert _rows(text) == expected


def test_normalised_verbs_and_flags() -> None:
    result = parse_command("Escort the visitor to the lobby, then wave at the guard.")
    verbs = [(s.verb_lemma, s.verb_name, s.verb_modelled) for s in result.sdcs if s.verb]
    assert verbs == [("escort", "bring", True), ("wave", "wave", False)]


def test_pronouns_resolve_in_a_parse() -> None:
    result = parse_command("Meet the two people at the elevators and bring them to 32-331")
    them = next(s for s in result.sdcs if s.landmark_text == "them")
    assert them.landmark_refers_to == "the two people"
    me = parse_command("Follow me to the kitchen").sdcs[0]
    assert me.landmark_refers_to == "speaker"


def test_json_contract() -> None:
    result = parse_command("Follow the nurse to the kitchen")
    data = json.loads(json.dumps(result.to_json()))
    assert set(data) == {"command", "sdcs"}
    assert data["command"] == "Follow the nurse to the kitchen"
    for sdc in data["sdcs"]:
        assert set(sdc) == {"figure", "verb", "relation", "landmark"}
        assert sdc["figure"] == "you"
        for value in sdc.values():
            assert value is None or value == value.lower()
    assert data["sdcs"][1]["verb"] is None


def test_spans_point_into_the_command() -> None:
    text = "Please guide Mr. Okafor to the MRI suite, then come back to me."
    result = parse_command(text)
    assert isinstance(result, ParseResult)
    for sdc in result.sdcs:
        for phrase in (sdc.figure, sdc.verb, sdc.relation, sdc.landmark):
            if phrase is not None:
                assert text[phrase.start : phrase.end] == phrase.text


def test_unknown_words_are_reported() -> None:
    result = parse_command("Go to the kitchen blorptastically zzyzx")
    assert "blorptastically" in result.unknown_words or "zzyzx" in result.unknown_words


@pytest.mark.parametrize(
    "text",
    [
        "",
        "   \n\t",
        "?!...",
        "---",
        "the kitchen",
        "Geh bitte in die Küche",
        "Ve a la cocina por favor",
        "Sigue a la persona hasta la cocina",
        "请去厨房",
        "x" * (MAX_COMMAND_CHARS + 1),
        "go " * 5000,
    ],
)
def test_bad_input_raises_one_line_language_error(text: str) -> None:
    with pytest.raises(LanguageError) as info:
        parse_command(text)
    assert "\n" not in str(info.value)
    assert "fix:" in str(info.value)


def test_other_language_with_a_verb_like_word_is_a_partial_parse_that_says_so() -> None:
    result = parse_command("vai in cucina")
    assert "vai" in result.unknown_words
    assert not result.sdcs[0].verb_modelled


def test_non_text_is_refused() -> None:
    with pytest.raises(LanguageError):
        parse_command(None)  # type: ignore[arg-type]


def test_negated_verbs_are_flagged_not_obeyed_silently() -> None:
    result = parse_command("Go to the kitchen but don't go through the lounge")
    assert [s.negated for s in result.sdcs if s.verb] == [False, True]
    assert "don't" not in result.unknown_words
    (sdc,) = [s for s in parse_command("Please do not follow the nurse").sdcs if s.verb]
    assert sdc.negated and any("negated" in note for note in sdc.notes)
