"""A saved trace is judged with the places its run used (``judge(..., places=...)``).

The trace (docs/formats.md) records only the map, so a run whose scenario has its own places file
(here: willow with its kitchen renamed "galley") must be judged with that file; with the
map's own places the verdict says that the landmark is not among them, and how to fix it.
The galley polygon is the willow kitchen's, [34.9, 42.3] x [10.1, 16.0]; the robot walks
along y = 13 from x = 30 (outside) to x = 38 (inside), 1 m per step, so it first stands
inside at step 5 (x = 35) by construction.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from factorgraph_nl.errors import PlacesError
from factorgraph_nl.sim.judge import judge
from factorgraph_nl.sim.trace import Grounding, Trace, TraceStep, read_trace, write_trace
from factorgraph_nl.world.places_file import load_places

GALLEY_PLACES = """\
schema: factorgraph_nl/places@1
places:
  - name: galley
    polygon: [[34.9, 10.1], [42.3, 10.1], [42.3, 16.0], [34.9, 16.0]]
"""
TO_GALLEY = {"figure": "you", "verb": "go", "relation": "to", "landmark": "the galley"}


@pytest.fixture
def places_file(tmp_path: Path) -> Path:
    path = tmp_path / "galley.places.yaml"
    path.write_text(GALLEY_PLACES, encoding="utf-8")
    return path


@pytest.fixture
def saved_trace(tmp_path: Path) -> Path:
    steps = tuple(TraceStep(0.1 * k, (30.0 + k, 13.0)) for k in range(9))
    trace = Trace("Go to the galley.", (TO_GALLEY,), "willow", 0.1, "completed", steps)
    path = tmp_path / "sc2.json"
    write_trace(path, trace)
    return path


def test_the_maps_own_places_do_not_know_the_galley_and_say_how_to_fix_it(
    saved_trace: Path,
) -> None:
    verdict = judge(read_trace(saved_trace))
    assert not verdict.ok
    reason = verdict.clauses[0].reason
    assert "'the galley'" in reason
    assert "places of map 'willow'" in reason  # where it looked
    assert "places=" in reason and "fix:" in reason  # how to fix it
    assert "\n" not in verdict.summary


@pytest.mark.parametrize("form", ["str", "path", "loaded"])
def test_judged_with_the_scenarios_places_the_run_is_obeyed(
    saved_trace: Path, places_file: Path, form: str
) -> None:
    places = {"str": str(places_file), "path": places_file, "loaded": None}[form]
    if places is None:
        places = load_places(places_file)
    verdict = judge(read_trace(saved_trace), places=places)
    assert verdict.ok, verdict.summary
    assert verdict.clauses[0].satisfied_step == 5
    assert verdict.summary == "obeyed: clause 1 go to 'the galley' held from step 5 (t=0.5 s)"


def test_a_grounding_to_the_galley_is_judged_the_same_way(
    saved_trace: Path, places_file: Path
) -> None:
    trace = read_trace(saved_trace)
    grounded = Trace(
        *[getattr(trace, f) for f in ("command", "sdcs", "map", "dt", "status")],
        trace.steps,
        (Grounding(0, "place", "galley"),),
    )
    assert judge(grounded, places=places_file).ok
    assert "places=" in judge(grounded).clauses[0].reason


def test_explicit_places_that_lack_the_landmark_give_the_plain_reason(
    saved_trace: Path, tmp_path: Path
) -> None:
    other = tmp_path / "other.places.yaml"
    other.write_text(GALLEY_PLACES.replace("galley", "pantry"), encoding="utf-8")
    verdict = judge(read_trace(saved_trace), places=other)
    assert not verdict.ok
    # the caller chose these places: nothing to suggest
    assert verdict.clauses[0].reason == "landmark 'the galley' names no place, object or person"


def test_a_map_whose_places_cannot_be_found_says_so(tmp_path: Path) -> None:
    steps = (TraceStep(0.0, (0.0, 0.0)), TraceStep(0.1, (1.0, 0.0)))
    trace = Trace(
        "Go to the galley.", (TO_GALLEY,), str(tmp_path / "gone.yaml"), 0.1, "completed", steps
    )
    reason = judge(trace).clauses[0].reason
    assert "no places file" in reason and "places=" in reason


def test_a_missing_places_path_is_a_places_error(saved_trace: Path, tmp_path: Path) -> None:
    with pytest.raises(PlacesError, match="places file not found"):
        judge(read_trace(saved_trace), places=tmp_path / "nowhere.places.yaml")
