"""Object-room table: normalised, sensible, synonyms and plurals, and built as documented."""

import json

import pytest

from factorgraph_nl.models import object_rooms as rooms


@pytest.mark.parametrize(
    ("thing", "room"),
    [
        ("refrigerator", "kitchen"),
        ("the fridge", "kitchen"),
        ("toilet", "restroom"),
        ("printer", "printer room"),
        ("copiers", "printer room"),
        ("projector", "conference room"),
        ("couch", "lounge"),
        ("elevator", "lobby"),
        ("desk", "office"),
        ("bed", "bedroom"),
    ],
)
def test_most_likely_room(thing, room):
    table = rooms.room_given_object(thing)
    assert max(table, key=table.get) == room
    assert sum(table.values()) == pytest.approx(1.0)
    assert set(table) <= set(rooms.ROOMS)


def test_every_row_is_a_distribution():
    for name in rooms.object_classes():
        row = rooms.room_given_object(name)
        assert sum(row.values()) == pytest.approx(1.0, abs=1e-6) and min(row.values()) > 0


def test_names_synonyms_and_plurals():
    assert rooms.canonical_object("the fridges") == "refrigerator"
    assert rooms.canonical_object("a big sofa") == "couch"
    assert rooms.canonical_object("quantum flux") is None
    assert rooms.canonical_room("The Break Room") == "kitchen"
    assert rooms.canonical_room("the men's restroom") == "restroom"
    assert rooms.canonical_room("meeting rooms") == "conference room"
    assert rooms.canonical_room("the elevators") is None
    assert rooms.room_given_object("unicorn") == {}


def test_build_table_lift_and_mixing_by_hand(tmp_path):
    # Two rooms; kitchen judgements are generous overall (mean 0.6), bathroom strict (0.2).
    hk = {
        "rooms": ["kitchen", "bathroom"],
        "objects": {
            "mug": {"kitchen": {"frac_correct": 0.6}, "bathroom": {"frac_correct": 0.2}},
            "soap": {"kitchen": {"frac_correct": 0.6}, "bathroom": {"frac_correct": 0.2}},
        },
    }
    (tmp_path / "hk.json").write_text(json.dumps(hk))
    (tmp_path / "pt.json").write_text(
        json.dumps({"inKitchens": {"Soap": 0}, "inBathrooms": {"Soap": 2}})
    )
    table = rooms.build_table(tmp_path / "hk.json", tmp_path / "pt.json")["rooms_given_object"]
    # Lifts are 1 and 1 for both rooms: Housekeep alone says 50/50.
    assert table["mug"] == {"kitchen": 0.5, "restroom": 0.5}
    # ProcTHOR soap: weights 0.02 / 1.0 -> (0.0196, 0.9804); mixed 50/50 with (0.5, 0.5).
    kitchen = 0.5 * 0.5 + 0.5 * 0.02 / 1.02
    assert table["soap"]["kitchen"] == pytest.approx(kitchen, abs=1e-6)
    assert table["soap"]["restroom"] == pytest.approx(1 - kitchen, abs=1e-6)
