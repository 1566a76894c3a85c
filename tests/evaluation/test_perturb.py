"""Perturbed copies of corpus scenarios (factorgraph_nl.evaluation.perturb) and
``fgnl evaluate --perturb N``: deterministic, realistic (starts stay in their place and in free
space, speeds and delays within their ranges, required separations kept), and the unperturbed
path unchanged."""

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from factorgraph_nl.cli import main
from factorgraph_nl.errors import ScenarioError
from factorgraph_nl.evaluation.corpus import load_corpus
from factorgraph_nl.evaluation.perturb import Perturbation, perturb_scenario, variant_rng
from factorgraph_nl.evaluation.runner import COLUMNS, PERTURBED_COLUMNS
from factorgraph_nl.sim.people import BehaviorSpec
from factorgraph_nl.sim.scenario import PersonSpec

TINY = Path(__file__).resolve().parent / "tiny_corpus"
BEYOND = Path(__file__).resolve().parents[2] / "factorgraph_nl" / "data" / "evaluation_beyond"
COPIES = 3


@pytest.fixture(scope="module")
def perturbed():
    """(entry, original, world, [copies]) for every scenario of both corpora."""
    out = []
    for entry in [*load_corpus(), *load_corpus(BEYOND)]:
        scenario = entry.load()
        world = scenario.load_world()
        copies = [
            perturb_scenario(scenario, rng=variant_rng(entry.id, 0, k), world=world)
            for k in range(COPIES)
        ]
        out.append((entry, scenario, world, copies))
    return out


def _starts(scenario, world):
    """(what, location as written, resolved xy) of every start."""
    yield "robot", scenario.robot_at, scenario.resolve(scenario.robot_at, world)
    for person in scenario.people:
        yield person.name, person.at, scenario.resolve(person.at, world)


def test_same_seed_and_index_give_the_same_copy(perturbed):
    entry, scenario, world, copies = perturbed[10]
    again = perturb_scenario(scenario, rng=variant_rng(entry.id, 0, 0), world=world)
    assert again == copies[0]
    assert copies[0] != copies[1]
    other_seed = perturb_scenario(scenario, rng=variant_rng(entry.id, 1, 0), world=world)
    assert other_seed != copies[0]
    # The original is a frozen value and stays what its file says.
    assert scenario == entry.load()


def test_starts_stay_in_their_place_in_free_space_and_within_the_radius(perturbed):
    moved = total = 0
    for entry, scenario, world, copies in perturbed:
        for copy in copies:
            for (what, written, before), (_, _, after) in zip(
                _starts(scenario, world), _starts(copy, world), strict=True
            ):
                total += 1
                moved += bool(np.linalg.norm(after - before) > 1e-9)
                assert np.linalg.norm(after - before) <= 1.5 + 1e-9, (entry.id, what)
                # The robot's 0.3 m disc fits: the roadmap's inflated free space.
                assert bool(world.roadmap.is_free(after)), (entry.id, what)
                # Open floor: 0.6 m from the nearest obstacle, unless the old start had less.
                wanted = min(0.6, float(world.roadmap.clearance_at(before)))
                assert float(world.roadmap.clearance_at(after)) >= wanted - 1e-9, (entry.id, what)
                if isinstance(written, str):
                    assert bool(world.places.place(written).contains(after)), (entry.id, what)
                inside_before = {p.name for p in world.places.places if p.contains(before)}
                inside_after = {p.name for p in world.places.places if p.contains(after)}
                assert inside_before == inside_after, (entry.id, what)
    assert moved > 0.9 * total  # the rules rarely leave a start where it was


def test_speeds_delays_seed_and_time_limit_within_their_ranges(perturbed):
    for _, scenario, _, copies in perturbed:
        for copy in copies:
            assert copy.seed != scenario.seed
            assert copy.command == scenario.command and copy.map == scenario.map
            assert copy.limits.max_time >= scenario.limits.max_time
            for old, new in zip(scenario.people, copy.people, strict=True):
                kind = old.behavior.kind
                assert new.behavior.kind == kind and new.behavior.goal == old.behavior.goal
                if kind in ("walk_to", "waypoints", "approach_robot", "wander"):
                    base = old.behavior.speed or 0.8  # the default person speed
                    assert 0.85 * base - 1e-9 <= new.behavior.speed <= min(1.15 * base, 1.0)
                else:
                    assert new.behavior.speed == old.behavior.speed
                if kind in ("walk_to", "waypoints", "approach_robot"):
                    assert old.behavior.delay <= new.behavior.delay <= old.behavior.delay + 3.0
                else:
                    assert new.behavior.delay == old.behavior.delay


def test_the_time_limit_stretches_only_for_walkers_with_a_destination(perturbed):
    stretched = 0
    for entry, scenario, _, copies in perturbed:
        for copy in copies:
            pairs = [
                (old.behavior, new.behavior)
                for old, new in zip(scenario.people, copy.people, strict=True)
                if old.behavior.kind in ("walk_to", "waypoints")
            ]
            if not pairs:  # nobody, or only chasers / wanderers / people who stay
                assert copy.limits.max_time == scenario.limits.max_time, entry.id
                continue
            # The documented rule: T * slowest slow-down + largest added delay + 1.5 m / 1.2 m/s.
            slowdown = max(max(1.0, (old.speed or 0.8) / new.speed) for old, new in pairs)
            added = max(new.delay - old.delay for old, new in pairs)
            expected = scenario.limits.max_time * slowdown + added + 1.5 / 1.2
            assert copy.limits.max_time == pytest.approx(expected, abs=0.051), entry.id
            stretched += 1
    assert stretched > 0


def test_people_keep_their_distance_from_the_robot(perturbed):
    for entry, scenario, world, copies in perturbed:
        robot0 = scenario.resolve(scenario.robot_at, world)
        for copy in copies:
            robot = np.asarray(copy.robot_at)
            for old, new in zip(scenario.people, copy.people, strict=True):
                before = np.linalg.norm(scenario.resolve(old.at, world) - robot0)
                after = np.linalg.norm(np.asarray(new.at) - robot)
                assert abs(after - before) <= max(0.2 * before, 1.0) + 1e-9, entry.id
                assert after >= 0.8, entry.id
                if before > 3.0:  # meet needs > 3 m at the start, avoid >= 2.5 m always
                    assert after > 3.0, entry.id


def test_a_start_given_as_xy_stays_in_the_place_it_was_in():
    entry = load_corpus()[0]
    scenario = entry.load()
    world = scenario.load_world()
    lounge = world.places.place("lounge")
    start = tuple(world.roadmap.free_point_in(lounge))
    person = PersonSpec("bob", start, BehaviorSpec("walk_to", goal="kitchen"))
    scenario = replace(scenario, robot_at="kitchen", people=(person,))
    for k in range(5):
        copy = perturb_scenario(scenario, rng=variant_rng("xy", 3, k), world=world)
        walker = copy.people[0]
        assert bool(lounge.contains(np.asarray(walker.at)))
        # speed unset means 0.8 m/s; the copy states its scaled speed
        assert 0.68 - 1e-9 <= walker.behavior.speed <= 0.92 + 1e-9


def test_a_start_with_no_room_to_move_stays_where_it_was():
    entry = load_corpus()[0]
    scenario = entry.load()
    world = scenario.load_world()
    copy = perturb_scenario(
        scenario, rng=variant_rng(entry.id, 0, 0), world=world, settings=Perturbation(attempts=0)
    )
    assert np.allclose(copy.robot_at, scenario.resolve(scenario.robot_at, world))


def test_negative_seed_or_index_is_a_one_line_error():
    with pytest.raises(ScenarioError, match="non-negative"):
        variant_rng("go", -1, 0)


@pytest.fixture(scope="module")
def tiny_perturbed(tmp_path_factory, run_evaluate):
    out = tmp_path_factory.mktemp("perturbed")
    status, text = run_evaluate(
        [
            "--corpus",
            str(TINY),
            "--jobs",
            "1",
            "--perturb",
            "1",
            "--perturb-seed",
            "7",
            "--out",
            str(out / "perturbed.csv"),
            "--runs",
            str(out),
        ]
    )
    return status, text, out


def test_cli_perturb_runs_every_scenario_once_and_reports(tiny_perturbed):
    status, text, out = tiny_perturbed
    assert status == 0
    frame = pd.read_csv(out / "perturbed.csv")
    assert list(frame.columns) == list(PERTURBED_COLUMNS)
    assert list(PERTURBED_COLUMNS[: len(COLUMNS)]) == list(COLUMNS)
    assert sorted(frame["scenario"]) == ["tiny_compound", "tiny_go_dining", "tiny_meet_guest"]
    assert set(frame["variant"]) == {0}
    assert frame["demo_a_obeyed"].isna().all()  # no demonstrators for perturbed runs
    obeyed = int(frame["success"].sum())
    assert f"perturbed: {obeyed}/3 obeyed" in text
    assert "Table 3" in text
    assert text.count("  failed ") == 3 - obeyed


def test_cli_perturb_starts_the_robot_at_the_perturbed_start(tiny_perturbed):
    _, _, out = tiny_perturbed
    entry = next(e for e in load_corpus(TINY) if e.id == "tiny_go_dining")
    scenario = entry.load()
    world = scenario.load_world()
    copy = perturb_scenario(scenario, rng=variant_rng(entry.id, 7, 0), world=world)
    trace = json.loads((out / "tiny_go_dining.v0.json").read_text())
    assert np.allclose(trace["steps"][0]["robot"], copy.robot_at)
    assert not np.allclose(trace["steps"][0]["robot"], scenario.resolve(scenario.robot_at, world))


def test_the_unperturbed_run_is_unchanged(tmp_path):
    from factorgraph_nl.evaluation.runner import evaluate_entry

    entry = next(e for e in load_corpus(TINY) if e.id == "tiny_go_dining")
    row = evaluate_entry(entry, demonstrators=False, runs_dir=str(tmp_path))
    assert list(row) == list(COLUMNS) and row["scenario"] == "tiny_go_dining"
    scenario = entry.load()
    trace = json.loads((tmp_path / "tiny_go_dining.json").read_text())
    start = scenario.resolve(scenario.robot_at, scenario.load_world())
    assert np.allclose(trace["steps"][0]["robot"], start)
    assert not list(tmp_path.glob("*.v*.json"))


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["--perturb", "0"], "--perturb must be at least 1"),
        (["--perturb", "-2"], "--perturb must be at least 1"),
        (["--perturb", "1", "--perturb-seed", "-1"], "--perturb-seed must be non-negative"),
        (["--perturb", "1", "--figures", "."], "fix: drop --figures"),
    ],
)
def test_cli_bad_perturb_input_exits_2_with_one_line(argv, needle, capsys):
    assert main(["evaluate", "--corpus", str(TINY), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and "\n" not in err
