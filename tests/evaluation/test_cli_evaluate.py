"""``fgnl evaluate`` on a three-scenario corpus; one-line errors with exit status 2."""

from pathlib import Path

import pandas as pd
import pytest

from factorgraph_nl.cli import main
from factorgraph_nl.evaluation.runner import COLUMNS
from factorgraph_nl.evaluation.table import format_table3, table3

TINY = Path(__file__).resolve().parent / "tiny_corpus"


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory, run_evaluate):
    out = tmp_path_factory.mktemp("evaluate")
    status, text = run_evaluate(
        [
            "--corpus",
            str(TINY),
            "--jobs",
            "1",
            "--out",
            str(out / "results.csv"),
            "--runs",
            str(out),
            "--figures",
            str(out),
        ]
    )
    return status, text, out


def test_writes_the_csv_with_the_expected_columns(tiny_run):
    status, _, out = tiny_run
    assert status == 0
    frame = pd.read_csv(out / "results.csv")
    assert list(frame.columns) == list(COLUMNS)
    assert sorted(frame["scenario"]) == ["tiny_compound", "tiny_go_dining", "tiny_meet_guest"]
    assert frame["success"].dtype == bool
    assert set(frame["condition"]) == {"hand"}
    assert (frame["wall_seconds"] > 0).all()
    assert frame.set_index("scenario").loc["tiny_go_dining", "success"]  # an easy one
    assert (out / "fig7.png").stat().st_size > 1000
    assert all((out / f"{name}.json").is_file() for name in frame["scenario"])
    failed = frame.loc[~frame["success"], "scenario"]
    assert all((out / f"{name}.png").is_file() for name in failed)


def test_prints_table_3_beside_the_paper(tiny_run):
    _, text, _ = tiny_run
    assert "Go  Follow   Avoid    Meet   Bring Overall" in " ".join(text.split("\n")[0:1])
    assert "  paper" in text and "69%" in text and "60%" in text


def test_table3_by_hand():
    frame = pd.DataFrame(
        {
            "category": ["go", "go", "go", "bring", "compound", "compound"],
            "condition": "auto",
            "success": [True, True, False, True, False, True],
        }
    )
    rows = table3(frame)
    assert rows["Auto"]["go"] == pytest.approx(200 / 3, abs=0.1)
    assert rows["Auto"]["bring"] == 100.0 and rows["Auto"]["follow"] is None
    assert rows["Auto"]["overall"] == 75.0  # 3 of the 4 single-verb scenarios
    assert rows["Compound"]["overall"] == 50.0
    assert "Auto" in format_table3(frame)


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["evaluate", "--corpus", "/no/such/corpus"], "corpus folder not found"),
        (["evaluate", "--corpus", str(TINY), "--backend", "nope"], "unknown backend"),
    ],
)
def test_bad_input_exits_2_with_one_line(argv, needle, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and "\n" not in err
