"""Suggested rooms (``fgnl places suggest``) and why roadmap components are dropped."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.cli import main
from factorgraph_nl.world import load_world
from factorgraph_nl.world.maps import OccupancyMap
from factorgraph_nl.world.places_file import load_places
from factorgraph_nl.world.roadmap import build_roadmap
from factorgraph_nl.world.rooms import places_yaml, suggest_rooms


def boxes(size, resolution, free, value=0):
    """Occupied everywhere except the (xmin, xmax, ymin, ymax) boxes (``value`` cells)."""
    cols, rows = round(size[0] / resolution), round(size[1] / resolution)
    x = (np.arange(cols) + 0.5) * resolution
    y = (np.arange(rows) + 0.5) * resolution
    grid = np.full((rows, cols), 100, dtype=np.int8)
    for spec in free:
        xmin, xmax, ymin, ymax, *kind = spec
        grid[np.ix_((y > ymin) & (y < ymax), (x > xmin) & (x < xmax))] = kind[0] if kind else value
    return OccupancyMap.from_array(grid, resolution=resolution, name="test")


def three_rooms(door: float) -> OccupancyMap:
    """Rooms x in (0.5, 5.9), (6.1, 11.5), (12.1, 17.5), y in (0.5, 5.5); doors at y = 3."""
    h = door / 2
    return boxes(
        (18.0, 6.0),
        0.1,
        [
            (0.5, 5.9, 0.5, 5.5),
            (6.1, 11.5, 0.5, 5.5),
            (12.1, 17.5, 0.5, 5.5),
            (5.8, 6.2, 3.0 - h, 3.0 + h),
            (11.4, 12.2, 3.0 - h, 3.0 + h),
        ],
    )


def room_of(found, xy):
    return [r.name for r in found.rooms if _inside(r.polygon, xy)]


def _inside(polygon, xy):
    from matplotlib.path import Path

    return bool(Path(polygon).contains_point(xy))


def test_doors_split_the_rooms_and_each_polygon_holds_its_own_room():
    found = suggest_rooms(three_rooms(door=0.9))
    assert len(found.rooms) == 3 and all(r.kind == "room" for r in found.rooms)
    names = [room_of(found, (x, 3.0)) for x in (3.0, 9.0, 15.0)]
    assert all(len(n) == 1 for n in names) and len({n[0] for n in names}) == 3
    for room in found.rooms:
        assert 5.4 * 5.0 * 0.85 < room.area < 5.4 * 5.0 * 1.05


def test_an_opening_wider_than_the_door_width_joins_the_rooms():
    found = suggest_rooms(three_rooms(door=2.5), door_width=1.2)
    assert len(found.rooms) == 1


def test_a_long_narrow_region_is_a_corridor():
    occupancy = boxes(
        (20.0, 8.0), 0.1, [(0.5, 5.5, 0.5, 7.5), (6.0, 19.5, 3.0, 4.5), (5.4, 6.1, 3.3, 4.2)]
    )
    found = suggest_rooms(occupancy)
    kinds = {r.kind: r for r in found.rooms}
    assert set(kinds) == {"room", "corridor"}
    assert _inside(kinds["corridor"].polygon, (15.0, 3.75))
    assert _inside(kinds["room"].polygon, (3.0, 4.0))


def test_unreachable_rooms_are_left_out_and_counted():
    occupancy = three_rooms(door=0.4)  # too narrow for the robot
    found = suggest_rooms(occupancy, door_width=0.9, reachable=build_roadmap(occupancy).reachable)
    assert found.left_out == 2 and len(found.rooms) == 1


def test_the_file_reads_back_as_places_that_load_with_the_map(tmp_path):
    occupancy = three_rooms(door=0.9)
    found = suggest_rooms(occupancy)
    path = tmp_path / "rooms.places.yaml"
    path.write_text(places_yaml(list(found.rooms), "test"))
    places = load_places(path, occupancy)
    assert places.names() == sorted(r.name for r in found.rooms)
    assert places.place("room_1").contains(np.array(found.rooms[0].polygon.mean(axis=0)))


@pytest.mark.parametrize("map_name", ["aws-small-house", "willow-2010"])
def test_suggest_on_a_shipped_map_gives_rooms_the_map_command_draws(tmp_path, map_name, capsys):
    out = tmp_path / f"{map_name}.places.yaml"
    assert main(["places", "suggest", map_name, "--out", str(out)]) == 0
    world = load_world(map_name, places=out)
    assert len(world.places) >= 5
    picture = tmp_path / "rooms.png"
    assert main(["map", "--map", map_name, "--places", str(out), "--out", str(picture)]) == 0
    assert picture.stat().st_size > 10_000
    assert f"{len(world.places)} places" in capsys.readouterr().out


def test_bad_options_are_refused_with_one_line(tmp_path, capsys):
    out = str(tmp_path / "x.places.yaml")
    assert main(["places", "suggest", "willow", "--out", out, "--door-width", "0"]) == 2
    assert main(["places", "suggest", "willow", "--out", str(tmp_path / "x.txt")]) == 2
    assert main(["places", "suggest", "no-such-map", "--out", out]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 3 and all(line.startswith("fgnl: error:") for line in lines)


# --- why roadmap components are dropped -------------------------------------------------


def test_a_door_narrower_than_the_robot_is_named_with_its_width():
    roadmap = build_roadmap(three_rooms(door=0.5))
    assert [d.reason for d in roadmap.dropped] == ["narrow", "narrow"]
    assert all(0.3 <= d.opening <= 0.6 for d in roadmap.dropped)  # 0.4 m of free cells
    assert "behind openings narrower than the robot" in roadmap.summary()


def test_a_room_without_a_door_is_an_island_and_unknown_cells_are_named():
    occupancy = boxes(
        (18.0, 6.0),
        0.1,
        [
            (0.5, 5.9, 0.5, 5.5),
            (6.1, 11.5, 0.5, 5.5),
            (12.1, 17.5, 0.5, 5.5),
            (5.8, 6.2, 2.0, 4.0, -1),  # unscanned cells where the first door is
        ],
    )
    roadmap = build_roadmap(occupancy)
    by_x = sorted(roadmap.dropped, key=lambda d: d.xy[0])
    assert [d.reason for d in by_x] == ["unknown", "island"]
    assert 6.1 < by_x[0].xy[0] < 11.5 and 12.1 < by_x[1].xy[0] < 17.5


def test_more_than_a_fifth_unreached_is_warned_about():
    assert "does not reach" in build_roadmap(three_rooms(door=0.4)).summary()
    assert "does not reach" not in build_roadmap(three_rooms(door=0.9)).summary()


def test_fgnl_map_lists_each_dropped_component_with_its_reason(tmp_path, capsys):
    assert main(["map", "--map", "willow-2010", "--out", str(tmp_path / "m.png")]) == 0
    out = capsys.readouterr().out
    assert "dropped roadmap components, longest first" in out
    assert "behind an opening" in out and "m wide (narrower than the robot)" in out
