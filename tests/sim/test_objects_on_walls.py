"""Objects where a laser map puts them (on occupied cells): the places file loads, and
"go to the refrigerator" ends within arm's reach of it."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import yaml

from factorgraph_nl.cli import main
from factorgraph_nl.world import load_world

WILLOW = Path(__file__).resolve().parents[2] / "factorgraph_nl" / "data" / "maps" / "willow"


def _onto_walls(tmp_path: Path) -> Path:
    """A copy of the Willow places with every object moved onto its nearest occupied cell."""
    occupancy = load_world("willow").map
    data = yaml.safe_load((WILLOW / "willow.places.yaml").read_text())
    r = np.arange(-0.8, 0.81, 0.05)
    offsets = np.stack(np.meshgrid(r, r), -1).reshape(-1, 2)
    for thing in data["objects"]:
        xy = np.asarray(thing["xy"], float)
        grid = xy + offsets
        occupied = grid[~occupancy.is_free(grid) & occupancy.in_bounds(grid)]
        nearest = occupied[np.argmin(np.hypot(*(occupied - xy).T))]
        thing["xy"] = [float(v) for v in nearest]
    for name in ("willow.yaml", "willow-full.pgm"):
        shutil.copy(WILLOW / name, tmp_path / name)
    (tmp_path / "willow.places.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    scenario = {
        "schema": "factorgraph_nl/scenario@1",
        "map": "willow.yaml",
        "places": "willow.places.yaml",
        "robot": {"at": "lobby"},
        "people": [],
        "limits": {"max_time": 120},
        "seed": 0,
    }
    path = tmp_path / "fridge.yaml"
    path.write_text(yaml.safe_dump(scenario))
    return path


def test_go_to_an_object_on_an_occupied_cell_reaches_it(tmp_path: Path) -> None:
    scenario = _onto_walls(tmp_path)
    places = yaml.safe_load((tmp_path / "willow.places.yaml").read_text())
    occupancy = load_world("willow").map
    spots = np.array([thing["xy"] for thing in places["objects"]])
    assert not occupancy.is_free(spots).any()  # every object sits on an occupied cell
    trace = tmp_path / "t.json"
    status = main(["run", "Go to the refrigerator.", "--scenario", str(scenario),
                   "--trace", str(trace)])  # fmt: skip
    assert status == 0
    fridge = np.array(next(t["xy"] for t in places["objects"] if t["class"] == "refrigerator"))
    steps = json.loads(trace.read_text())["steps"]
    assert np.hypot(*(np.array(steps[0]["robot"]) - fridge)) > 5.0
    assert np.hypot(*(np.array(steps[-1]["robot"]) - fridge)) <= 1.0
