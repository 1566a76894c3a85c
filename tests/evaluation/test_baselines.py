"""``fgnl evaluate --baselines``: the null robots as rows of Table 3 beside the planner, and
the contact columns of every run."""

from pathlib import Path

import pandas as pd
import pytest

from factorgraph_nl.evaluation.null_robots import NULL_ROBOTS, must_fail

TINY = Path(__file__).resolve().parent / "tiny_corpus"  # go, meet and a compound, small house


@pytest.fixture(scope="module")
def baseline_run(tmp_path_factory, run_evaluate):
    out = tmp_path_factory.mktemp("baselines")
    status, text = run_evaluate(
        [
            "--corpus",
            str(TINY),
            "--jobs",
            "1",
            "--no-demonstrators",
            "--baselines",
            "--out",
            str(out / "results.csv"),
        ]
    )
    return status, text, pd.read_csv(out / "results.csv")


def test_every_robot_runs_every_scenario(baseline_run):
    status, _, frame = baseline_run
    assert status == 0
    counts = frame.groupby("robot")["scenario"].nunique().to_dict()
    assert counts == {"planner": 3, "stay": 3, "straight": 3, "lead": 3, "chase": 3, "at once": 3}
    assert {"success", "closest_person_m", "closest_person", "touched"} <= set(frame.columns)


def test_the_null_robots_fail_what_they_must(baseline_run):
    _, _, frame = baseline_run
    stay = frame[frame["robot"] == "stay"]
    assert not stay["success"].any()  # stay must fail every scenario
    for _, row in frame[frame["robot"] != "planner"].iterrows():
        if must_fail(row["robot"], row["verbs"].split("+")):
            assert not row["success"], (row["robot"], row["scenario"], row["verdict"])


def test_the_table_has_a_row_per_robot_and_counts_contacts(baseline_run):
    _, text, frame = baseline_run
    assert "Table 3 by robot" in text
    for name in ("planner", *NULL_ROBOTS):
        assert any(line.startswith(name) for line in text.splitlines()), name
    assert "null robots passing scenarios they must fail: 0" in text
    planner = frame[frame["robot"] == "planner"]
    touched = int(planner["touched"].sum())
    assert f"planner {touched}/3 runs touched someone" in text


def test_baselines_with_perturbed_copies_is_a_one_line_error(run_evaluate, capsys):
    from factorgraph_nl.cli import main

    status = main(["evaluate", "--corpus", str(TINY), "--baselines", "--perturb", "2"])
    assert status == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--baselines" in err[0] and "fix:" in err[0]
