"""The map picture: grey levels, formats, atomic writes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.render.map_picture import FORMATS, check_format, draw_world, occupancy_image
from factorgraph_nl.world import World
from factorgraph_nl.world.maps import OccupancyMap
from factorgraph_nl.world.places import Place, Places, SceneObject
from factorgraph_nl.world.roadmap import build_roadmap
from factorgraph_nl.world.visibility import Visibility

MAGIC = {".png": b"\x89PNG", ".pdf": b"%PDF", ".svg": b"<?xml"}


@pytest.fixture(scope="module")
def small_world() -> World:
    grid = np.full((40, 60), 100, dtype=np.int8)
    grid[5:35, 5:55] = 0
    grid[15:25, 20:40] = 100  # a block in the middle: the roadmap rings it
    grid[30:34, 45:50] = -1
    occupancy_map = OccupancyMap.from_array(grid, resolution=0.1, name="ring")
    places = Places(
        places=(
            Place.from_polygon("west side", [[0.6, 0.6], [1.9, 0.6], [1.9, 3.4], [0.6, 3.4]]),
            Place.from_disc("north east", (4.8, 2.8), 0.5, ("corner",)),
        ),
        objects=(SceneObject("sink 1", "sink", np.array([1.0, 1.0])),),
        source="inline",
    )
    return World(
        name="ring",
        map=occupancy_map,
        roadmap=build_roadmap(occupancy_map),
        places=places,
        visibility=Visibility(occupancy_map),
    )


def test_grey_levels() -> None:
    grid = np.array([[0, 100, -1], [25, 75, 0]], dtype=np.int8)
    assert occupancy_image(grid).tolist() == [[1.0, 0.0, 0.65], [0.75, 0.25, 1.0]]


@pytest.mark.parametrize("suffix", FORMATS)
def test_each_format_is_written(small_world: World, tmp_path: Path, suffix: str) -> None:
    out = tmp_path / f"ring{suffix}"
    draw_world(small_world, out)
    assert out.read_bytes().startswith(MAGIC[suffix])
    assert [p.name for p in tmp_path.iterdir()] == [out.name]  # no temporary file left


def test_an_empty_places_world_draws(small_world: World, tmp_path: Path) -> None:
    bare = World(
        name="ring",
        map=small_world.map,
        roadmap=small_world.roadmap,
        places=Places.empty(),
        visibility=small_world.visibility,
    )
    out = tmp_path / "bare.png"
    draw_world(bare, out)
    assert out.stat().st_size > 1000


def test_unknown_suffix_and_missing_folder_fail_cleanly(small_world: World, tmp_path: Path) -> None:
    with pytest.raises(
        FgnlError, match=r"unknown picture format '\.gif'; valid choices: \.pdf, \.png, \.svg"
    ):
        draw_world(small_world, tmp_path / "map.gif")
    with pytest.raises(FgnlError, match="unknown picture format"):
        check_format(tmp_path / "map")
    with pytest.raises(FgnlError, match="output folder does not exist"):
        draw_world(small_world, tmp_path / "no" / "such" / "map.png")
    assert list(tmp_path.iterdir()) == []
    assert check_format("A.SVG") == "svg"
