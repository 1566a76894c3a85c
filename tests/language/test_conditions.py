"""Conditions in the parse: 'until/when/once/as soon as/after/before' clauses, attached to the
clause they gate or end, shown as the optional 'condition' field of the parse JSON."""

from __future__ import annotations

import pytest

from factorgraph_nl.language import parse_command


def _json(text):
    return parse_command(text).to_json()["sdcs"]


def test_wait_until_tom_arrives_then_bring_him():
    sdcs = parse_command("Wait at the elevators until Tom arrives, then bring him to the lounge.")
    first = sdcs.sdcs[0].to_json()
    assert (first["verb"], first["relation"], first["landmark"]) == ("wait", "at", "the elevators")
    assert first["condition"] == {
        "kind": "until",
        "sdc": {"figure": "tom", "verb": "arrive", "relation": None, "landmark": None},
    }
    assert [s.to_json()["verb"] for s in sdcs.sdcs[1:]] == ["bring", None]
    assert sdcs.sdcs[1].landmark_refers_to == "tom"  # "him": the person of the condition
    assert "condition" not in sdcs.sdcs[1].to_json()


def test_when_you_see_the_nurse_follow_her():
    (sdc,) = parse_command("When you see the nurse, follow her.").sdcs
    assert sdc.verb_lemma == "follow" and sdc.landmark_refers_to == "the nurse"
    assert sdc.to_json()["condition"] == {
        "kind": "when",
        "sdc": {"figure": "you", "verb": "see", "relation": None, "landmark": "the nurse"},
    }


def test_follow_maria_until_she_stops_then_come_back():
    follow, back = parse_command("Follow Maria until she stops, then come back.").sdcs
    assert follow.to_json()["condition"] == {
        "kind": "until",
        "sdc": {"figure": "she", "verb": "stop", "relation": None, "landmark": None},
        "refers_to": "maria",
    }
    assert back.verb_name == "return" and back.condition is None


def test_go_down_the_hall_until_you_reach_the_kitchen():
    sdcs = _json("Go down the hall until you reach the kitchen, then turn left.")
    assert (sdcs[0]["verb"], sdcs[0]["relation"], sdcs[0]["landmark"]) == ("go", "down", "the hall")
    assert sdcs[0]["condition"]["sdc"] == {
        "figure": "you",
        "verb": "reach",
        "relation": None,
        "landmark": "the kitchen",
    }
    assert "condition" not in sdcs[1]


@pytest.mark.parametrize(
    ("text", "kind", "event"),
    [
        ("As soon as the visitor shows up, bring her to the kitchen.", "as soon as", "arrive"),
        ("Go to the kitchen after Tom leaves the lounge.", "after", "leave"),
        ("Meet me in the lobby before Anna arrives.", "before", "arrive"),
        ("Once Anna gets to the kitchen, go to the lounge.", "once", "arrive"),
        ("Stay here till the nurse starts walking, then follow her.", "until", "start"),
        ("When Sam reaches the copy room, go to the lobby.", "when", "arrive"),
    ],
)
def test_kinds_and_events(text, kind, event):
    conditions = [s["condition"] for s in _json(text) if "condition" in s]
    assert len(conditions) == 1
    assert conditions[0]["kind"] == kind and conditions[0]["sdc"]["verb"] == event


@pytest.mark.parametrize(
    "text",
    [
        "Go to the kitchen. When you arrive, follow the man.",
        "Once you get there, wait for Bob.",
        "Go to the kitchen when you are done.",
        "Go to the lounge as soon as possible.",
        "Go after him.",
    ],
)
def test_plain_sequencing_is_no_condition(text):
    assert all("condition" not in s for s in _json(text))


def test_a_condition_keeps_every_span_in_place():
    text = "Wait in the lounge until you see Alice, then follow her."
    parsed = parse_command(text)
    for sdc in parsed.sdcs:
        for phrase in (sdc.verb, sdc.relation, sdc.landmark):
            if phrase is not None:
                assert text[phrase.start : phrase.end] == phrase.text
    span = parsed.sdcs[0].condition.span
    assert text[span.start : span.end] == span.text == "until you see Alice"


def test_parse_json_names_whom_a_pronoun_means_and_only_then():
    sdcs = parse_command(
        "Wait at the elevators until Tom arrives, then bring him to the lounge."
    ).sdcs
    assert sdcs[1].to_json()["landmark"] == "him"
    assert sdcs[1].to_json()["refers_to"] == "tom"
    assert "refers_to" not in sdcs[0].to_json()
