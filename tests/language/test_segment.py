"""Segmentation rules (paper Fig. 2, Fig. 5) and pronoun resolution, on hand-made tags."""

from __future__ import annotations

from factorgraph_nl.language.corpus import format_annotated, parse_annotated
from factorgraph_nl.language.segment import build_sdcs


def _sdcs(line: str):
    cmd = parse_annotated(line)
    return build_sdcs(cmd.text, list(cmd.tokens), list(cmd.tags))


def _json(line: str) -> list[dict]:
    return [s.to_json() for s in _sdcs(line)]


def test_go_to_the_restroom_is_one_sdc() -> None:
    assert _json("[V Go] [R to] [L the restroom].") == [
        {"figure": "you", "verb": "go", "relation": "to", "landmark": "the restroom"}
    ]


def test_meet_the_person_at_the_kitchen_is_two_sdcs() -> None:
    assert _json("[V Meet] [L the person] [R at] [L the kitchen].") == [
        {"figure": "you", "verb": "meet", "relation": None, "landmark": "the person"},
        {"figure": "you", "verb": None, "relation": "at", "landmark": "the kitchen"},
    ]


def test_every_verb_starts_an_sdc_and_a_figure_joins_its_verb() -> None:
    got = _json("Could [F you] [V go] [R to] [L room 214] and [V follow] [L Tom]?")
    assert got == [
        {"figure": "you", "verb": "go", "relation": "to", "landmark": "room 214"},
        {"figure": "you", "verb": "follow", "relation": None, "landmark": "tom"},
    ]
    assert _json("[F The robot] should [V go] [R home]")[0]["figure"] == "the robot"


def test_second_relation_starts_a_new_sdc() -> None:
    got = _json("[V Go] [R down] [L the hall] [R to] [L the lounge]")
    assert [(s["relation"], s["landmark"]) for s in got] == [
        ("down", "the hall"),
        ("to", "the lounge"),
    ]


def test_character_spans_index_the_command() -> None:
    line = "Please [V escort] [L Mrs. Jones] [R to] [L the elevator]."
    text = parse_annotated(line).text
    for sdc in _sdcs(line):
        for phrase in (sdc.verb, sdc.relation, sdc.landmark):
            if phrase is not None:
                assert text[phrase.start : phrase.end] == phrase.text


def test_pronouns_resolve_to_the_last_person_and_me_to_the_speaker() -> None:
    sdcs = _sdcs(
        "[V Meet] [L the nurse] [R at] [L the lobby], [V find] [L Tom] and [V bring] [L him]"
        " [R to] [L me]"
    )
    him = next(s for s in sdcs if s.landmark_text == "him")
    me = next(s for s in sdcs if s.landmark_text == "me")
    assert him.landmark_refers_to == "tom"
    assert me.landmark_refers_to == "speaker"
    # a place is not a person: "her" skips "the lobby" back to "the nurse"
    sdcs = _sdcs("[V Meet] [L the nurse] [R at] [L the lobby] and [V follow] [L her]")
    assert sdcs[-1].landmark_refers_to == "the nurse"


def test_pronoun_without_antecedent_is_noted_not_resolved() -> None:
    (sdc,) = _sdcs("[V Follow] [L them]")
    assert sdc.landmark_refers_to is None
    assert any("no earlier person" in note for note in sdc.notes)


def test_verb_normalisation_in_context() -> None:
    sdcs = _sdcs("[V Walk] [L the visitor] [R to] [L the exit], then [V walk] [R to] [L the lab]")
    assert [s.verb_name for s in sdcs if s.verb] == ["bring", "go"]
    (avoid,) = _sdcs("[V Stayed away from] [L the nurse]")
    assert (avoid.verb_lemma, avoid.verb_name, avoid.relation_name) == (
        "stay away from",
        "avoid",
        None,
    )
    (unmodelled,) = _sdcs("[V Wave] [R at] [L Tom]")
    assert unmodelled.verb_name == "wave" and not unmodelled.verb_modelled
    assert any("not one of the five" in note for note in unmodelled.notes)


def test_annotation_round_trips() -> None:
    line = "Robot, [V follow] [L the guy with the hat] [R in front of] [L 32-331]!"
    cmd = parse_annotated(line)
    assert format_annotated(cmd.text, cmd.tokens, cmd.tags) == line
