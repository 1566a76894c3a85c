"""Words the parser reports as not understood: not those of a verb phrase it did read."""

from __future__ import annotations

from factorgraph_nl.language import parse_command


def test_words_inside_a_modelled_verb_phrase_are_understood() -> None:
    result = parse_command("Keep your distance from the nurse.")
    assert result.sdcs[0].verb_name == "avoid"
    assert result.unknown_words == ()


def test_unknown_words_elsewhere_are_still_reported() -> None:
    assert parse_command("Go to the kitchen and blorp.").unknown_words == ("blorp",)
    assert parse_command("Florb to the kitchen.").unknown_words == ("florb",)
