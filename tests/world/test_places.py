"""Places and objects: geometry by hand, every places@1 error, the willow file, load_world."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from factorgraph_nl.errors import MapError, PlacesError, UnknownNameError
from factorgraph_nl.world import load_world
from factorgraph_nl.world.maps import OccupancyMap, load_map
from factorgraph_nl.world.places import (
    SCHEMA,
    Place,
    Places,
    builtin_places_path,
    normalise_name,
)
from factorgraph_nl.world.places_file import load_places, parse_places

# An L-shape: the 4 x 2 bar [0,4]x[0,2] plus the 2 x 2 block [0,2]x[2,4]. By hand: area 12,
# centroid = (8 * (2, 1) + 4 * (1, 3)) / 12 = (5/3, 5/3).
L_SHAPE = [[0, 0], [4, 0], [4, 2], [2, 2], [2, 4], [0, 4]]


def test_polygon_geometry_by_hand() -> None:
    place = Place.from_polygon("hall", L_SHAPE, ("corridor",))
    assert place.centroid.tolist() == pytest.approx([5 / 3, 5 / 3])
    points = np.array([[1, 1], [3, 1], [1, 3], [3, 3], [5, 1], [-1, -1]])
    assert place.contains(points).tolist() == [True, True, True, False, False, False]
    # outside: (3, 3) is 1 from the edge y = 2 (and x = 2), (5, 1) 1 from x = 4, (-1, -1) is
    # sqrt(2) from the corner (0, 0)
    assert place.distance(points).tolist() == pytest.approx([0, 0, 0, 1, 1, math.sqrt(2)])
    assert place.names == ("hall", "corridor")
    assert place.center is None and place.radius is None


def test_disc_geometry_by_hand() -> None:
    disc = Place.from_disc("lobby", (2.0, -1.0), 1.5)
    assert disc.polygon.shape == (32, 2)
    assert np.linalg.norm(disc.polygon - [2.0, -1.0], axis=1) == pytest.approx(np.full(32, 1.5))
    points = np.array([[2.0, 0.4], [3.5, -1.0], [2.0, 2.0], [5.0, 3.0]])
    assert disc.contains(points).tolist() == [True, True, False, False]
    assert disc.distance(points).tolist() == pytest.approx([0, 0, 1.5, 3.5])
    assert disc.centroid.tolist() == [2.0, -1.0]


def test_names_are_normalised() -> None:
    assert normalise_name("  The   Kitchen ") == "kitchen"
    assert normalise_name("A Lounge") == "lounge"
    assert normalise_name("theatre") == "theatre"  # only a whole leading word is dropped


def _grid_map() -> OccupancyMap:
    """10 m x 6 m at 0.1 m; a wall block at x 4..5, y 0..6 with a door at y 2..3."""
    grid = np.zeros((60, 100), dtype=np.int8)
    grid[:, 40:50] = 100
    grid[20:30, 40:50] = 0
    return OccupancyMap.from_array(grid, resolution=0.1, name="box")


def _data(**changes: object) -> dict:
    data = {
        "schema": SCHEMA,
        "places": [
            {
                "name": "kitchen",
                "aliases": ["break room"],
                "polygon": [[1, 1], [3, 1], [3, 4], [1, 4]],
            },
            {"name": "lounge", "center": [7.5, 3.0], "radius": 1.0},
        ],
        "objects": [
            {"class": "sink", "xy": [1.5, 1.5]},
            {"class": "sink", "xy": [2.5, 1.5]},
            {"class": "couch", "xy": [7.5, 3.5]},
        ],
    }
    data.update(changes)
    return data


def test_a_valid_file_parses() -> None:
    places = parse_places(_data(), occupancy_map=_grid_map())
    assert places.names() == ["kitchen", "lounge"]
    assert [o.name for o in places.objects] == ["sink 1", "sink 2", "couch 1"]
    assert places.object("couch 1").xy.tolist() == [7.5, 3.5]
    assert places.place("Break Room").name == "kitchen"
    assert places.place("the lounge").radius == 1.0
    assert [p.name for p in places.containing(np.array([2.0, 2.0]))] == ["kitchen"]
    assert places.object_classes() == ["couch", "sink"]


def _place(**entry: object) -> dict:
    return _data(places=[entry])


BAD_FILES = {
    "unknown schema": (
        {"schema": "factorgraph_nl/places@9", "places": []},
        "unknown places schema",
    ),
    "no schema": ({"places": []}, "lacks 'schema'"),
    "no places": ({"schema": SCHEMA}, "lacks 'places'"),
    "not a mapping": (["a", "list"], "must be a mapping"),
    "unknown top key": (_data(rooms=[]), "unknown top-level key"),
    "no name": (_place(polygon=[[1, 1], [2, 1], [2, 2]]), "needs a 'name'"),
    "upper case": (_place(name="Kitchen", center=[1, 1], radius=1), "lower case"),
    "no shape": (_place(name="hall"), "needs either 'polygon' or 'center'"),
    "both shapes": (
        _place(name="hall", polygon=[[1, 1], [2, 1], [2, 2]], center=[1, 1], radius=1),
        "needs either",
    ),
    "two points": (_place(name="hall", polygon=[[1, 1], [2, 1]]), "at least 3 points"),
    "bad point": (_place(name="hall", polygon=[[1, 1], [2, "x"], [2, 2]]), "bad polygon point"),
    "bow tie": (_place(name="hall", polygon=[[1, 1], [3, 3], [3, 1], [1, 3]]), "intersects itself"),
    "folds back": (_place(name="hall", polygon=[[1, 1], [3, 1], [2, 1]]), "intersects itself"),
    "repeated point": (
        _place(name="hall", polygon=[[1, 1], [3, 1], [3, 1], [2, 2]]),
        "repeats a point",
    ),
    "off the map": (_place(name="hall", polygon=[[1, 1], [12, 1], [12, 2]]), "leaves the map"),
    "zero radius": (_place(name="hall", center=[1, 1], radius=0), "positive number"),
    "negative radius": (_place(name="hall", center=[1, 1], radius=-2), "positive number"),
    "radius only": (_place(name="hall", radius=2), "needs both 'center' and 'radius'"),
    "center off map": (_place(name="hall", center=[-5, 1], radius=1), "outside the map"),
    "unknown place key": (
        _place(name="hall", center=[1, 1], radius=1, colour="red"),
        "unknown key",
    ),
    "duplicate name": (
        _data(places=[{"name": "hall", "center": [1, 1], "radius": 1}] * 2),
        "duplicate place name or alias",
    ),
    "alias clashes with a name": (
        _data(
            places=[
                {"name": "hall", "center": [1, 1], "radius": 1},
                {"name": "lobby", "aliases": ["the  hall"], "center": [7, 1], "radius": 1},
            ]
        ),
        "used by 'hall' and 'lobby'",
    ),
    "object off the map": (_data(objects=[{"class": "sink", "xy": [20, 1]}]), "outside the map"),
    "object in a wall": (
        _data(objects=[{"class": "sink", "xy": [4.5, 0.5]}]),
        "inside an obstacle",
    ),
    "object without xy": (_data(objects=[{"class": "sink"}]), "needs 'xy'"),
    "object without class": (_data(objects=[{"xy": [1, 1]}]), "needs a 'class'"),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_each_bad_file_gives_one_line(case: str) -> None:
    data, expected = BAD_FILES[case]
    with pytest.raises(PlacesError) as caught:
        parse_places(data, source="test.places.yaml", occupancy_map=_grid_map())
    message = str(caught.value)
    assert expected in message
    assert "\n" not in message
    assert "fix:" in message


def test_bad_yaml_and_missing_file(tmp_path: Path) -> None:
    broken = tmp_path / "broken.places.yaml"
    broken.write_text("schema: factorgraph_nl/places@1\nplaces: [\n  - name: x\n")
    with pytest.raises(PlacesError, match="malformed places YAML at line"):
        load_places(broken)
    with pytest.raises(PlacesError, match="not found"):
        load_places(tmp_path / "nothing.yaml")


def test_unknown_place_lists_the_names() -> None:
    places = parse_places(_data())
    with pytest.raises(UnknownNameError, match="valid choices: kitchen, lounge"):
        places.place("garage")
    with pytest.raises(UnknownNameError, match="unknown object"):
        places.object("sink 9")
    assert len(Places.empty()) == 0


# --- the built-in willow places ------------------------------------------------------------


@pytest.fixture(scope="module")
def willow_places() -> Places:
    return load_places(builtin_places_path("willow"), load_map("willow"))


def test_willow_has_the_promised_places(willow_places: Places) -> None:
    assert len(willow_places.places) >= 15
    for phrase, name in [
        ("the kitchen", "kitchen"),
        ("the elevators", "elevators"),
        ("the lounge", "lounge"),
        ("the exit", "lobby"),
        ("the entrance", "lobby"),
        ("the bathroom", "men's restroom"),
        ("the women's restroom", "women's restroom"),
        ("the conference room", "conference room"),
        ("the printer room", "copy room"),
        ("room 32-331", "32-331"),
        ("office 32-331", "32-331"),
    ]:
        assert willow_places.place(phrase).name == name
    offices = [n for n in willow_places.names() if n.startswith("32-")]
    assert len(offices) >= 5


def test_willow_objects_hint_at_their_rooms(willow_places: Places) -> None:
    assert len(willow_places.objects) >= 25
    expected = {
        "kitchen": {"refrigerator", "microwave", "sink", "coffee machine"},
        "men's restroom": {"toilet", "sink"},
        "women's restroom": {"toilet", "sink"},
        "lounge": {"couch"},
        "copy room": {"printer", "copier"},
    }
    for place_name, classes in expected.items():
        place = willow_places.place(place_name)
        inside = {o.class_name for o in willow_places.objects if place.contains(o.xy)}
        assert classes <= inside, place_name


def test_willow_places_cover_free_floor(willow_places: Places) -> None:
    occupancy_map = load_map("willow")
    rows, cols = np.mgrid[0 : occupancy_map.shape[0], 0 : occupancy_map.shape[1]]
    centres = occupancy_map.cell_to_world(np.stack([rows, cols], axis=-1))
    for place in willow_places.places:
        inside = place.contains(centres)
        # drawn inside the walls: mostly floor, at least 2 m2 of it
        assert occupancy_map.free[inside].mean() > 0.7, place.name
        assert occupancy_map.free[inside].sum() * occupancy_map.resolution**2 > 2.0, place.name


# --- load_world ------------------------------------------------------------------------------


def _write_map(folder: Path, grid: np.ndarray, stem: str = "rooms") -> Path:
    """A map_server PGM + YAML (0.1 m cells); grid[0] is the bottom row."""
    pixels = np.where(grid == 0, 254, np.where(grid == 100, 0, 205)).astype(np.uint8)[::-1]
    header = f"P5\n{pixels.shape[1]} {pixels.shape[0]}\n255\n".encode()
    (folder / f"{stem}.pgm").write_bytes(header + pixels.tobytes())
    meta = {
        "image": f"{stem}.pgm",
        "resolution": 0.1,
        "origin": [0.0, 0.0, 0.0],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
    }
    path = folder / f"{stem}.yaml"
    path.write_text(yaml.safe_dump(meta))
    return path


def _two_rooms() -> np.ndarray:
    """Two 3 m x 2 m rooms joined by a door, and a sealed 1.2 m closet."""
    grid = np.full((40, 100), 100, dtype=np.int8)
    grid[5:25, 5:35] = 0
    grid[5:25, 45:75] = 0
    grid[12:18, 35:45] = 0  # the door
    grid[5:17, 85:97] = 0  # the closet, not connected
    return grid


def test_load_world_uses_the_places_beside_the_map(tmp_path: Path) -> None:
    map_path = _write_map(tmp_path, _two_rooms())
    bare = load_world(map_path)
    assert len(bare.places) == 0
    assert "no places file" in bare.summary()
    assert bare.summary().startswith("rooms: 100x40 cells @0.1 m, ")

    places = {
        "schema": SCHEMA,
        "places": [
            {"name": "west room", "polygon": [[0.6, 0.6], [3.4, 0.6], [3.4, 2.4], [0.6, 2.4]]}
        ],
        "objects": [{"class": "desk", "xy": [1.0, 1.0]}],
    }
    other = tmp_path / "other"
    other.mkdir()
    beside = _write_map(other, _two_rooms(), stem="office")
    (other / "office.places.yaml").write_text(yaml.safe_dump(places))
    world = load_world(str(beside))
    assert world.name == "office"
    assert world.places.names() == ["west room"]
    summary = world.summary()
    assert "1 places, 1 objects" in summary
    assert all(warning in summary for warning in world.roadmap.warnings)
    assert load_world(str(beside)) is world  # cached
    # an explicit places file wins over the one beside the map
    explicit = tmp_path / "explicit.yaml"
    places["places"][0]["name"] = "east room"
    places["places"][0]["polygon"] = [[4.6, 0.6], [7.4, 0.6], [7.4, 2.4], [4.6, 2.4]]
    explicit.write_text(yaml.safe_dump(places))
    assert load_world(beside, places=explicit).places.names() == ["east room"]


def test_load_world_rejects_a_place_the_robot_cannot_reach(tmp_path: Path) -> None:
    map_path = _write_map(tmp_path, _two_rooms())
    closet = tmp_path / "closet.yaml"
    closet.write_text(
        yaml.safe_dump(
            {
                "schema": SCHEMA,
                "places": [
                    {"name": "closet", "polygon": [[8.5, 0.5], [9.7, 0.5], [9.7, 1.7], [8.5, 1.7]]}
                ],
            }
        )
    )
    with pytest.raises(PlacesError, match="place has no free floor the robot can reach 'closet'"):
        load_world(map_path, places=closet)


def test_load_world_names_and_radius() -> None:
    with pytest.raises(MapError, match=r"valid choices: .*willow"):
        load_world("atlantis")
    with pytest.raises(MapError, match="robot radius"):
        load_world("willow", robot_radius=0)
    world = load_world("willow")
    assert world.places.source.endswith("willow.places.yaml")
    assert world.roadmap.robot_radius == 0.3
    assert world.visibility.map is world.map


def test_summary_shows_dropped_roadmap_components() -> None:
    world = load_world("willow")
    assert world.roadmap.dropped, "willow has rooms behind too-narrow doors"
    assert "dropped" in world.summary()
