"""`fgnl map` and `fgnl demo` through the CLI: pictures, exit statuses, one-line errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from factorgraph_nl.cli import main


def _write_map(folder: Path, stem: str = "box", image: str | None = None) -> Path:
    grid = np.full((30, 50), 0, dtype=np.uint8)
    grid[5:25, 5:45] = 254  # free room inside black walls
    header = f"P5\n{grid.shape[1]} {grid.shape[0]}\n255\n".encode()
    (folder / f"{stem}.pgm").write_bytes(header + grid.tobytes())
    meta = {
        "image": image or f"{stem}.pgm",
        "resolution": 0.1,
        "origin": [0.0, 0.0, 0.0],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
    }
    path = folder / f"{stem}.yaml"
    path.write_text(yaml.safe_dump(meta))
    return path


def _one_line_error(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert err.startswith("fgnl: error: ")
    assert "\n" not in err
    assert "Traceback" not in err
    return err


def test_map_writes_the_willow_picture(tmp_path: Path, capsys) -> None:
    out = tmp_path / "willow.png"
    assert main(["map", "--out", str(out)]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
    assert out.stat().st_size > 50_000
    assert "willow: 540x587 cells @0.1 m" in capsys.readouterr().out


def test_map_of_a_yaml_path_without_places(tmp_path: Path, capsys) -> None:
    out = tmp_path / "box.svg"
    assert main(["map", "--map", str(_write_map(tmp_path)), "--out", str(out)]) == 0
    assert out.read_bytes().startswith(b"<?xml")
    assert "no places file" in capsys.readouterr().out


def _broken_yaml(tmp_path: Path) -> list[str]:
    path = tmp_path / "broken.yaml"
    path.write_text("image: box.pgm\nresolution: [0.1\n")
    return ["--map", str(path)]


def _missing_image(tmp_path: Path) -> list[str]:
    return ["--map", str(_write_map(tmp_path, image="nowhere.pgm"))]


def _bad_places(tmp_path: Path) -> list[str]:
    places = tmp_path / "bad.places.yaml"
    places.write_text(
        "schema: factorgraph_nl/places@1\n"
        "places:\n  - name: hall\n    center: [1, 1]\n    radius: -1\n"
    )
    return ["--map", str(_write_map(tmp_path)), "--places", str(places)]


def _unknown_name(tmp_path: Path) -> list[str]:
    return ["--map", "atlantis"]


def _bad_suffix(tmp_path: Path) -> list[str]:
    return []


CASES = {
    "broken map yaml": (_broken_yaml, "out.png", "malformed map YAML"),
    "missing image": (_missing_image, "out.png", "nowhere.pgm"),
    "bad places file": (_bad_places, "out.png", "radius of place 'hall'"),
    "unknown map name": (_unknown_name, "out.png", "valid choices: "),
    "unknown picture format": (_bad_suffix, "out.gif", "unknown picture format"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_exits_2_with_one_line_and_no_file(case: str, tmp_path: Path, capsys) -> None:
    make_args, out_name, expected = CASES[case]
    out = tmp_path / "pictures" / out_name
    out.parent.mkdir()
    assert main(["map", *make_args(tmp_path), "--out", str(out)]) == 2
    assert expected in _one_line_error(capsys)
    assert list(out.parent.iterdir()) == []


def test_demo_writes_demo_png_here(tmp_path: Path, monkeypatch, capsys) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["demo"]) == 0
    assert (tmp_path / "demo.png").read_bytes()[:4] == b"\x89PNG"
    assert "willow" in capsys.readouterr().out
