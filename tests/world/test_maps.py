"""Map loading: map_server semantics checked pixel by pixel against hand-derived values."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from factorgraph_nl.errors import MapError
from factorgraph_nl.fileio.shared_data import shared_data_dir
from factorgraph_nl.world.maps import (
    FREE,
    OCCUPIED,
    UNKNOWN,
    OccupancyMap,
    builtin_map_names,
    builtin_map_path,
    load_map,
)

_DATA = shared_data_dir()
SHARED = _DATA.parent if _DATA is not None else None
needs_shared = pytest.mark.skipif(SHARED is None, reason="../shared (or $FGNL_SHARED) is absent")


def _write_pgm(path: Path, rows: list[list[int]]) -> None:
    pixels = np.array(rows, dtype=np.uint8)
    header = f"P5\n# test image\n{pixels.shape[1]} {pixels.shape[0]}\n255\n".encode()
    path.write_bytes(header + pixels.tobytes())


def _write_yaml(path: Path, image: str, **overrides: object) -> Path:
    meta = {
        "image": image,
        "resolution": 0.5,
        "origin": "[0.0, 0.0, 0.0]",
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
    }
    meta.update(overrides)
    lines = [f"{key}: {value}" for key, value in meta.items() if value is not None]
    path.write_text("\n".join(lines) + "\n")
    return path


def _load(tmp_path: Path, rows: list[list[int]], **overrides: object) -> np.ndarray:
    _write_pgm(tmp_path / "img.pgm", rows)
    occupancy_map = load_map(_write_yaml(tmp_path / "m.yaml", "img.pgm", **overrides))
    return occupancy_map.grid[::-1]  # back to image order for comparison


# p = (255 - x) / 255 with thresholds 0.65 / 0.196:
# x=0 -> 1.0 occ; 89 -> 0.65098 occ; 90 -> 0.64706 unk; 204 -> 0.2 unk;
# 205 -> 0.196078 unk (just above 0.196); 206 -> 0.192157 free; 255 -> 0 free.
ROW = [0, 89, 90, 204, 205, 206, 255]


def test_trinary_thresholds(tmp_path: Path) -> None:
    grid = _load(tmp_path, [ROW])
    assert grid.tolist() == [[100, 100, -1, -1, -1, 0, 0]]


def test_trinary_negate(tmp_path: Path) -> None:
    # p = x / 255: 0 -> 0 free; 89 -> 0.349 unk; 90 -> 0.353 unk; 204 -> 0.8 occ;
    # 205 -> 0.804 occ; 206 -> 0.808 occ; 255 -> 1 occ.  And 49 -> 0.192 free, 50 -> 0.196078 unk,
    # 165 -> 0.647 unk, 166 -> 0.65098 occ.
    grid = _load(tmp_path, [[*ROW, 49, 50, 165, 166]], negate=1)
    assert grid.tolist() == [[0, -1, -1, 100, 100, 100, 100, 0, -1, -1, 100]]


def test_scale_mode(tmp_path: Path) -> None:
    # In between the thresholds: value = int(1 + 98 * (p - 0.196) / (0.65 - 0.196)).
    # x=128: p = 127/255 = 0.498039 -> ratio 0.665285 -> 66.198 -> 66
    # x=90:  p = 165/255 = 0.647059 -> ratio 0.993522 -> 98.365 -> 98
    # x=205: p = 0.196078           -> ratio 0.000173 -> 1.017  -> 1
    grid = _load(tmp_path, [[0, 128, 90, 205, 206, 255]], mode="scale")
    assert grid.tolist() == [[100, 66, 98, 1, 0, 0]]


def test_scale_mode_negate(tmp_path: Path) -> None:
    # negate: p = x / 255; x=127 -> 0.498039 -> 66; x=165 -> 0.647059 -> 98; x=255 -> occupied
    grid = _load(tmp_path, [[127, 165, 255, 0]], mode="scale", negate=1)
    assert grid.tolist() == [[66, 98, 100, 0]]


def test_raw_mode(tmp_path: Path) -> None:
    # raw: the value itself; > 100 cannot be an occupancy and reads as unknown (nav2 rule)
    grid = _load(tmp_path, [[0, 37, 100, 101, 200, 255]], mode="raw")
    assert grid.tolist() == [[0, 37, 100, -1, -1, -1]]
    negated = _load(tmp_path, [[255, 218, 155, 154, 0]], mode="raw", negate=1)
    assert negated.tolist() == [[0, 37, 100, -1, -1]]


def test_scale_values_are_neither_free_nor_occupied(tmp_path: Path) -> None:
    _write_pgm(tmp_path / "img.pgm", [[128, 255]])
    occupancy_map = load_map(_write_yaml(tmp_path / "m.yaml", "img.pgm", mode="scale"))
    assert occupancy_map.free[::-1].tolist() == [[False, True]]


def test_png_rgb_averages_channels(tmp_path: Path) -> None:
    # averages: 60 -> p 0.765 occ; 240 -> 0.059 free; 210 -> 0.176 free; 190 -> 0.255 unk
    pixels = np.array([[[30, 60, 90], [250, 240, 230], [200, 210, 220], [180, 190, 200]]], np.uint8)
    Image.fromarray(pixels).save(tmp_path / "img.png")
    grid = load_map(_write_yaml(tmp_path / "m.yaml", "img.png")).grid
    assert grid.tolist() == [[100, 0, 0, -1]]


def test_png_alpha_trinary_and_scale(tmp_path: Path) -> None:
    pixels = np.array(
        [[[255, 255, 255, 0], [255, 255, 255, 255], [0, 0, 0, 0], [128, 128, 128, 0]]], np.uint8
    )
    pixels = np.concatenate([pixels, np.full((1, 4, 4), [128, 128, 128, 255], np.uint8)])
    Image.fromarray(pixels).save(tmp_path / "img.png")
    # trinary averages alpha in: (255*3 + 0)/4 = 191.25 -> p 0.25 unk; (128*3+0)/4 = 96 -> 0.624 unk
    trinary = load_map(_write_yaml(tmp_path / "t.yaml", "img.png")).grid[::-1]
    assert trinary.tolist() == [[-1, 0, 100, -1], [-1, -1, -1, -1]]
    # scale leaves alpha out of the average; a transparent in-between pixel is unknown,
    # an opaque 128 grey is 66 (see test_scale_mode); free and occupied win over alpha.
    scale = load_map(_write_yaml(tmp_path / "s.yaml", "img.png", mode="scale")).grid[::-1]
    assert scale.tolist() == [[0, 0, 100, -1], [66, 66, 66, 66]]


def test_ascii_and_16_bit_pgm(tmp_path: Path) -> None:
    (tmp_path / "a.pgm").write_text("P2\n# ascii\n3 1\n# another comment\n15\n0 15\n 7\n")
    # maxval 15: 0 -> 0 (occ), 15 -> 255 (free), 7 -> round(119) = 119 -> p 0.533 unknown
    assert load_map(_write_yaml(tmp_path / "a.yaml", "a.pgm")).grid.tolist() == [[100, 0, -1]]
    values = np.array([[0, 65535]], dtype=">u2")
    (tmp_path / "b.pgm").write_bytes(b"P5 2 1 65535\n" + values.tobytes())
    assert load_map(_write_yaml(tmp_path / "b.yaml", "b.pgm")).grid.tolist() == [[100, 0]]


def test_grid_row_zero_is_the_bottom_image_row(tmp_path: Path) -> None:
    _write_pgm(tmp_path / "img.pgm", [[0, 0], [255, 255], [255, 0]])
    occupancy_map = load_map(_write_yaml(tmp_path / "m.yaml", "img.pgm"))
    assert occupancy_map.grid.tolist() == [[FREE, OCCUPIED], [FREE, FREE], [OCCUPIED, OCCUPIED]]
    assert occupancy_map.grid.dtype == np.int8
    assert occupancy_map.name == "m"
    assert occupancy_map.source == str(tmp_path / "m.yaml")


def test_image_path_relative_to_yaml_and_absolute(tmp_path: Path, monkeypatch) -> None:
    (tmp_path / "maps").mkdir()
    _write_pgm(tmp_path / "maps" / "img.pgm", [[255, 0]])
    monkeypatch.chdir(tmp_path)  # relative to the YAML, not to the working folder
    relative = load_map(_write_yaml(tmp_path / "maps" / "r.yaml", "img.pgm"))
    absolute = load_map(_write_yaml(tmp_path / "a.yaml", str(tmp_path / "maps" / "img.pgm")))
    assert relative.grid.tolist() == absolute.grid.tolist() == [[0, 100]]


def test_transforms_without_yaw() -> None:
    occupancy_map = OccupancyMap.from_array(
        np.zeros((4, 6), np.int8), resolution=0.5, origin=(-1.0, 2.0, 0.0)
    )
    # cell (row 1, col 2): x = -1 + 2.5 * 0.5 = 0.25, y = 2 + 1.5 * 0.5 = 2.75
    assert occupancy_map.cell_to_world(np.array([1, 2])).tolist() == [0.25, 2.75]
    assert occupancy_map.world_to_cell(np.array([0.49, 2.51])).tolist() == [1, 2]
    assert occupancy_map.world_to_cell(np.array([-1.01, 1.99])).tolist() == [-1, -1]
    assert occupancy_map.extent() == (-1.0, 2.0, 2.0, 4.0)


def test_transforms_with_yaw() -> None:
    # yaw 90 deg: the column axis points along +y, the row axis along -x
    occupancy_map = OccupancyMap.from_array(
        np.zeros((2, 3), np.int8), resolution=0.5, origin=(1.0, 2.0, math.pi / 2)
    )
    centres = occupancy_map.cell_to_world(np.array([[0, 0], [0, 1], [1, 0]]))
    np.testing.assert_allclose(centres, [[0.75, 2.25], [0.75, 2.75], [0.25, 2.25]], atol=1e-12)
    assert occupancy_map.world_to_cell(centres).tolist() == [[0, 0], [0, 1], [1, 0]]
    np.testing.assert_allclose(occupancy_map.extent(), (0.0, 1.0, 2.0, 3.5), atol=1e-12)
    assert occupancy_map.in_bounds(np.array([[0.9, 3.4], [1.1, 2.5]])).tolist() == [True, False]


def test_transform_round_trip_with_arbitrary_yaw() -> None:
    occupancy_map = OccupancyMap.from_array(
        np.zeros((30, 40), np.int8), resolution=0.05, origin=(3.0, -2.0, 0.35)
    )
    rows, cols = np.meshgrid(np.arange(30), np.arange(40), indexing="ij")
    cells = np.stack([rows.ravel(), cols.ravel()], axis=-1)
    back = occupancy_map.world_to_cell(occupancy_map.cell_to_world(cells))
    assert np.array_equal(back, cells)


def test_in_bounds_and_is_free() -> None:
    grid = np.array([[0, 100], [-1, 0]], np.int8)
    occupancy_map = OccupancyMap.from_array(grid, resolution=1.0)
    points = np.array([[0.5, 0.5], [1.5, 0.5], [0.5, 1.5], [1.5, 1.5], [2.5, 0.5], [-0.5, 0.5]])
    assert occupancy_map.in_bounds(points).tolist() == [True] * 4 + [False] * 2
    assert occupancy_map.is_free(points).tolist() == [True, False, False, True, False, False]
    assert occupancy_map.free.tolist() == [[True, False], [False, True]]


def test_grid_is_read_only() -> None:
    occupancy_map = OccupancyMap.from_array(np.zeros((2, 2)), resolution=1.0)
    with pytest.raises(ValueError):
        occupancy_map.grid[0, 0] = 100


def test_builtin_willow() -> None:
    assert "willow" in builtin_map_names()
    assert builtin_map_path("willow").name == "willow.yaml"
    willow = load_map("willow")
    assert willow.name == "willow"
    assert willow.shape == (587, 540)
    assert willow.resolution == 0.1
    assert 0.40 < willow.free.mean() < 0.48


def test_unknown_builtin_lists_names() -> None:
    with pytest.raises(MapError, match=r"unknown built-in map 'mars'.*valid choices: .*willow"):
        load_map("mars")


def _error_message(tmp_path: Path, yaml_text: str | None, image: bytes | None = None) -> str:
    if image is not None:
        (tmp_path / "img.pgm").write_bytes(image)
    if yaml_text is not None:
        (tmp_path / "m.yaml").write_text(yaml_text)
    with pytest.raises(MapError) as info:
        load_map(tmp_path / "m.yaml")
    message = str(info.value)
    assert "\n" not in message
    assert "fix:" in message
    return message


GOOD_PGM = b"P5 2 1 255\n" + bytes([255, 0])
BASE = "image: img.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
THRESHOLDS = "occupied_thresh: 0.65\nfree_thresh: 0.196\n"


@pytest.mark.parametrize(
    ("yaml_text", "image", "expected"),
    [
        (None, None, "map YAML not found"),
        ("image: [unclosed\n", GOOD_PGM, "malformed map YAML"),
        ("- just a list\n", GOOD_PGM, "must be a mapping"),
        ("image: img.pgm\nresolution: 0.1\n", GOOD_PGM, "lacks required key"),
        (BASE + "occupied_thresh: 0.2\nfree_thresh: 0.6\n", GOOD_PGM, "free_thresh < occupied"),
        (BASE + "occupied_thresh: 1.5\nfree_thresh: 0.1\n", GOOD_PGM, "free_thresh < occupied"),
        (BASE + "occupied_thresh: 0.6\nfree_thresh: -0.1\n", GOOD_PGM, "free_thresh < occupied"),
        (BASE.replace("0.1", "0") + THRESHOLDS, GOOD_PGM, "resolution must be positive"),
        (BASE.replace("0.1", "fine") + THRESHOLDS, GOOD_PGM, "'resolution' must be a number"),
        (BASE + THRESHOLDS + "mode: fancy\n", GOOD_PGM, "unknown map mode 'fancy'"),
        (BASE.replace("[0, 0, 0]", "[0, 0]") + THRESHOLDS, GOOD_PGM, "origin must be"),
        (BASE.replace("negate: 0", "negate: 2") + THRESHOLDS, GOOD_PGM, "'negate' must be 0 or 1"),
        (BASE + THRESHOLDS, None, "map image not found"),
        (BASE + THRESHOLDS, b"P5 2 1 255\n" + bytes([1]), "cannot read map image"),
        (BASE + THRESHOLDS, b"hello world", "cannot read map image"),
        (BASE + THRESHOLDS, b"P5 2 1 255\n" + bytes([0, 0]), "map has no free space"),
    ],
)
def test_errors_are_one_line_with_a_fix(
    tmp_path: Path, yaml_text: str | None, image: bytes | None, expected: str
) -> None:
    assert expected in _error_message(tmp_path, yaml_text, image)


def test_error_names_the_file(tmp_path: Path) -> None:
    message = _error_message(tmp_path, BASE + THRESHOLDS + "mode: fancy\n", GOOD_PGM)
    assert str(tmp_path / "m.yaml") in message
    assert "valid choices: raw, scale, trinary" in message


def test_unreadable_png(tmp_path: Path) -> None:
    (tmp_path / "img.png").write_bytes(b"\x89PNG\r\n\x1a\nbroken")
    (tmp_path / "m.yaml").write_text(BASE.replace("img.pgm", "img.png") + THRESHOLDS)
    with pytest.raises(MapError, match="cannot read map image"):
        load_map(tmp_path / "m.yaml")


def test_from_array_checks() -> None:
    with pytest.raises(MapError, match="no free space"):
        OccupancyMap.from_array(np.full((3, 3), 100), resolution=0.1)
    with pytest.raises(MapError, match="resolution must be positive"):
        OccupancyMap.from_array(np.zeros((3, 3)), resolution=-1.0)
    with pytest.raises(MapError, match="non-empty 2-D"):
        OccupancyMap.from_array(np.zeros(3), resolution=0.1)


# (folder, yaml, shape (rows, cols), resolution, origin, (free, occupied, unknown) fractions
# from SOURCE.md), tolerance 0.02 absolute.
REAL_MAPS = [
    (
        "willow-full-stage",
        "willow-full.DERIVED.yaml",
        (587, 540),
        0.1,
        (0, 0, 0),
        (0.44, 0.027, 0.54),
    ),
    (
        "willow-2010-turtlebot",
        "willow-2010-02-18-0.10.yaml",
        (608, 566),
        0.1,
        (0, 0, 0),
        (0.32, 0.002, 0.68),
    ),
    ("tuw-freihaus-eg", "map.yaml", (1169, 1654), 0.0889, (-87, -33, 0), (None, None, 0.0)),
    ("aws-small-house", "map.yaml", (500, 500), 0.05, (-12.5, -12.5, 0), (0.25, None, 0.73)),
    ("aws-bookstore", "map.yaml", (384, 384), 0.05, (-10, -10, 0), (None, None, None)),
    ("nav2-tb3-sandbox", "tb3_sandbox.yaml", (384, 384), 0.05, (-10, -10, 0), (None, None, None)),
]


@needs_shared
@pytest.mark.parametrize(
    ("folder", "yaml_name", "shape", "resolution", "origin", "fractions"), REAL_MAPS
)
def test_real_maps(folder, yaml_name, shape, resolution, origin, fractions) -> None:
    occupancy_map = load_map(SHARED / "data" / folder / yaml_name)
    assert occupancy_map.shape == shape
    assert occupancy_map.resolution == pytest.approx(resolution)
    assert occupancy_map.origin == pytest.approx(origin)
    grid = occupancy_map.grid
    # every real map here is trinary: only the three classes occur
    assert set(np.unique(grid).tolist()) <= {FREE, OCCUPIED, UNKNOWN}
    measured = [(grid == FREE).mean(), (grid == OCCUPIED).mean(), (grid == UNKNOWN).mean()]
    for expected, value in zip(fractions, measured, strict=True):
        if expected is not None:
            assert value == pytest.approx(expected, abs=0.02)
    assert (grid == FREE).mean() > 0.04


@needs_shared
def test_cad_plan_has_no_unknown_and_thin_walls() -> None:
    tuw = load_map(SHARED / "data" / "tuw-freihaus-eg" / "map.yaml")
    assert not np.any(tuw.grid == UNKNOWN)
    assert 0.01 < (tuw.grid == OCCUPIED).mean() < 0.06


@needs_shared
def test_stage_willow_matches_builtin() -> None:
    stage = load_map(SHARED / "data" / "willow-full-stage" / "willow-full.DERIVED.yaml")
    assert np.array_equal(stage.grid, load_map("willow").grid)


def test_exponent_numbers_read_as_map_server_reads_them(tmp_path) -> None:
    # YAML 1.1 (PyYAML) leaves 5e-2 a string; map_server's YAML 1.2 reads a number.
    _write_pgm(tmp_path / "img.pgm", [[255, 0]])
    path = _write_yaml(
        tmp_path / "m.yaml", "img.pgm", resolution="5e-2", origin="[1e1, -2E0, 0]",
        occupied_thresh="65e-2",
    )  # fmt: skip
    occupancy_map = load_map(path)
    assert occupancy_map.resolution == 0.05
    assert tuple(occupancy_map.origin)[:2] == (10.0, -2.0)


def test_a_nonsensical_resolution_is_a_map_error_not_a_memory_blow_up(tmp_path) -> None:
    # 0.1 mm per pixel: the robot's 0.3 m disc covers the map thousands of times over.
    from factorgraph_nl.world.roadmap import build_roadmap

    _write_pgm(tmp_path / "img.pgm", [[255] * 40] * 40)
    occupancy_map = load_map(_write_yaml(tmp_path / "m.yaml", "img.pgm", resolution=0.0001))
    with pytest.raises(MapError, match="no free space is left after inflating"):
        build_roadmap(occupancy_map)
