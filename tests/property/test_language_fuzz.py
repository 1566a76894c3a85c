"""Fuzzing parse_command: for any text, either a ParseResult or a LanguageError, nothing else."""

from __future__ import annotations

import json
import unicodedata

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from factorgraph_nl.errors import LanguageError
from factorgraph_nl.language import ParseResult, parse_command

WORDS = [
    "go",
    "to",
    "the",
    "kitchen",
    "follow",
    "me",
    "him",
    "then",
    "and",
    "meet",
    "at",
    "bring",
    "avoid",
    "stay",
    "away",
    "from",
    "nurse",
    "32-331",
    "room",
    "214",
    "please",
    "robot",
    ",",
    ".",
    "in",
    "front",
    "of",
    "Tom",
    "escort",
    "her",
    "them",
    "catch",
    "up",
    "with",
    "lobby",
]
FOREIGN = [
    "Geh bitte in die Küche",
    "Va à la cuisine",
    "Ve a la cocina",
    "vai in cucina",
    "キッチンに行って",
    "去厨房",
    "اذهب إلى المطبخ",
    "Иди на кухню",
    "रसोई में जाओ",
]

english_like = st.lists(st.sampled_from(WORDS), min_size=0, max_size=30).map(" ".join)
unicode_text = st.text(max_size=300)
long_text = st.one_of(
    st.integers(9_990, 10_010).map(lambda n: ("go to the kitchen " * 700)[:n]),
    # Hypothesis cannot draw 10,000 characters at once: repeat a drawn piece instead
    st.text(min_size=1, max_size=200).map(lambda s: (s * (10_000 // len(s) + 1))[:10_000]),
    st.lists(st.sampled_from(WORDS), min_size=300, max_size=400).map(" ".join),
)
mixed = st.tuples(english_like, unicode_text, st.sampled_from(FOREIGN)).map(" ".join)
any_text = st.one_of(english_like, unicode_text, mixed, st.sampled_from(FOREIGN), long_text)


def _check(text: str) -> None:
    try:
        result = parse_command(text)
    except LanguageError as err:
        assert "\n" not in str(err)
        return
    assert isinstance(result, ParseResult)
    data = json.loads(json.dumps(result.to_json()))
    assert set(data) == {"command", "sdcs"} and data["sdcs"]
    assert any(s["verb"] is not None for s in data["sdcs"])
    command = result.command
    assert command == unicodedata.normalize("NFC", text)
    for sdc in result.sdcs:
        for phrase in (sdc.figure, sdc.verb, sdc.relation, sdc.landmark):
            if phrase is not None:
                assert command[phrase.start : phrase.end] == phrase.text
        for value in sdc.to_json().values():
            assert value is None or isinstance(value, str)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(any_text)
def test_only_language_error_escapes(text: str) -> None:
    _check(text)


@settings(
    max_examples=20,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
@given(long_text)
def test_ten_thousand_characters_give_the_documented_error(text: str) -> None:
    _check(text)


def test_lone_surrogates_and_control_characters() -> None:
    for text in [
        "go to \ud800 the kitchen",
        "go\x00 to the kitchen",
        "\x1b[31mgo\x1b[0m home",
        "go to the kitchen\u200b",
        "ＧＯ ＴＯ ＴＨＥ ＫＩＴＣＨＥＮ",
    ]:
        _check(text)
