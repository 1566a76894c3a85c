"""The held-out building corpus (factorgraph_nl/data/evaluation_tuw): it is what its README says,
its places file stays in the corpus folder, its places are reachable floor, and the scripted
demonstrators obey it. The rules every corpus keeps are in test_eval_corpus.py."""

from collections import Counter
from itertools import combinations
from pathlib import Path

import numpy as np
import pytest

from factorgraph_nl.evaluation.corpus import CATEGORIES, load_corpus
from factorgraph_nl.evaluation.demonstrators import demonstrate
from factorgraph_nl.sim.scenario import load_scenario
from factorgraph_nl.world import load_world
from factorgraph_nl.world.places import builtin_places_path

FOLDER = Path(__file__).resolve().parents[2] / "factorgraph_nl" / "data" / "evaluation_tuw"
PLACES = FOLDER / "tuw-freihaus-eg.places.yaml"


@pytest.fixture(scope="module")
def corpus():
    return load_corpus(FOLDER)


@pytest.fixture(scope="module")
def world():
    return load_world("tuw-freihaus-eg", places=PLACES)


def test_three_scenarios_per_category_on_the_one_building(corpus):
    assert Counter(entry.category for entry in corpus) == {c: 3 for c in CATEGORIES}
    for entry in corpus:
        scenario = load_scenario(entry.path, check_world=False)
        assert (entry.map, scenario.map) == ("tuw-freihaus-eg", "tuw-freihaus-eg"), entry.id
        assert Path(scenario.places) == PLACES.resolve(), entry.id


def test_the_places_file_is_not_beside_the_map():
    # load_world("tuw-freihaus-eg") would pick up a places file beside the map, and the learned
    # models' held-out test map (models/demonstrations) would gain landmark regions.
    assert not builtin_places_path("tuw-freihaus-eg").exists()
    assert load_world("tuw-freihaus-eg").places.source == ""


def test_every_place_is_reachable_floor_and_no_two_overlap(world):
    rows, cols = np.indices(world.map.shape)
    centres = world.map.cell_to_world(np.stack([rows.ravel(), cols.ravel()], axis=1))
    reachable = world.roadmap.reachable.ravel()
    cell_area = world.map.resolution**2
    inside = {place.name: np.asarray(place.contains(centres)) for place in world.places.places}
    assert len(inside) >= 10
    for name, cells in inside.items():
        assert cells.sum() * cell_area >= 8.0, name  # a room, not a sliver
        assert reachable[cells].mean() >= 0.75, name  # the robot's disc fits on most of it
    for (a, cells_a), (b, cells_b) in combinations(inside.items(), 2):
        assert not (cells_a & cells_b).any(), (a, b)


def test_every_gold_place_is_a_labelled_place(corpus, world):
    # A go clause's landmark and a destination clause's are places (aliases count).
    for entry in corpus:
        for sdc in entry.expected:
            if sdc["verb"] in (None, "go"):
                assert world.places.place(sdc["landmark"]).name, (entry.id, sdc["landmark"])


@pytest.mark.parametrize(
    "scenario_id",
    ["go_tuw_printer_room", "follow_tuw_student_library", "meet_tuw_anna_lecture_hall",
     "avoid_tuw_courier_lobby", "bring_tuw_visitor_lecture_hall",
     "compound_tuw_meet_paul_bring_cafe",
     # "avoid X, then go": the demonstrators move on once X has stopped, well clear
     "compound_tuw_avoid_cleaner_lab"],
)  # fmt: skip
def test_demonstrators_obey(corpus, world, scenario_id):
    """Fairness, one scenario per category: the judge's conditions are achievable here."""
    entry = next(e for e in corpus if e.id == scenario_id)
    scenario = load_scenario(entry.path)
    for style in "AB":
        demo = demonstrate(scenario, world, entry.expected, style)
        assert demo.verdict.ok, (style, demo.verdict.summary)
