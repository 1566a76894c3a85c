"""A killed evaluation, run again, gives the table an uninterrupted one gives."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from factorgraph_nl.evaluation.resume import RECORDS_FOLDER, RunStore, run_key

TINY = Path(__file__).resolve().parent / "tiny_corpus"
#: Columns that measure this machine, not the run: they differ between any two runs.
TIMINGS = ["wall_seconds", "cpu_seconds", "replan_mean_seconds"]
RUNS = 9  # the three tiny scenarios, three perturbed copies each
ARGS = ["--corpus", str(TINY), "--perturb", "3", "--jobs", "1", "--no-demonstrators"]


def _records(folder: Path) -> list[Path]:
    return sorted((folder / RECORDS_FOLDER).glob("*.json"))


def _kill_halfway(folder: Path) -> int:
    """Start ``fgnl evaluate --runs folder``, kill it once 3 runs are recorded; how many are."""
    process = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "from factorgraph_nl.cli import entry_point; entry_point()",
            "evaluate",
            *ARGS,
            "--runs",
            str(folder),
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 240
        while len(_records(folder)) < 3 and process.poll() is None:
            assert time.monotonic() < deadline, "no 3 runs recorded within 240 s"
            time.sleep(0.05)
        assert process.poll() is None, "the evaluation ended before it could be killed"
        process.send_signal(signal.SIGKILL)
        process.wait(timeout=30)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait(timeout=30)
    return len(_records(folder))


def test_a_killed_evaluation_resumes_to_the_uninterrupted_table(tmp_path, run_evaluate):
    killed, whole = tmp_path / "killed", tmp_path / "whole"
    killed.mkdir()
    whole.mkdir()
    done = _kill_halfway(killed)
    assert 3 <= done < RUNS
    before = {p.name: p.stat().st_mtime_ns for p in _records(killed)}

    status, text = run_evaluate([*ARGS, "--runs", str(killed), "--out", str(tmp_path / "a.csv")])
    assert status == 0
    assert f"resumed {done} of {RUNS} runs" in text
    # The recorded runs were not run again: their records are untouched.
    assert {p.name: p.stat().st_mtime_ns for p in _records(killed)}.items() >= before.items()
    assert len(_records(killed)) == RUNS

    status, text = run_evaluate([*ARGS, "--runs", str(whole), "--out", str(tmp_path / "b.csv")])
    assert status == 0 and "resumed" not in text
    resumed = pd.read_csv(tmp_path / "a.csv")
    uninterrupted = pd.read_csv(tmp_path / "b.csv")
    assert len(resumed) == RUNS
    pd.testing.assert_frame_equal(
        resumed.drop(columns=TIMINGS), uninterrupted.drop(columns=TIMINGS)
    )
    traces = sorted(p.name for p in whole.glob("*.json"))
    assert len(traces) == RUNS
    for name in traces:
        assert (killed / name).read_bytes() == (whole / name).read_bytes(), name


def test_a_changed_setting_or_scenario_is_a_different_run(tmp_path):
    from factorgraph_nl.evaluation.corpus import load_corpus

    entry = load_corpus(TINY)[0]
    key = run_key(entry, {"condition": "hand", "backend": None})
    assert key != run_key(entry, {"condition": "hand", "backend": "beam"})
    copy = tmp_path / "corpus"
    copy.mkdir()
    for path in TINY.iterdir():
        (copy / path.name).write_bytes(path.read_bytes())
    moved = load_corpus(copy)[0]
    assert run_key(moved, {"condition": "hand", "backend": None}) == key
    scenario = copy / "tiny_go_dining.yaml"
    scenario.write_text(scenario.read_text() + "\n# edited\n")
    assert run_key(moved, {"condition": "hand", "backend": None}) != key


def test_a_half_written_record_is_not_a_finished_run(tmp_path):
    store = RunStore(tmp_path)
    store.put("done", {"scenario": "x"}, {"x.json": b'{"steps": []}'})
    (tmp_path / RECORDS_FOLDER / "cut.json").write_text('{"schema": "factorgraph_nl/eval')
    assert store.get("cut") is None
    assert store.get("done")["row"] == {"scenario": "x"}
    assert not (tmp_path / "x.json").exists()
    assert store.restore_files(store.get("done")) == ["x.json"]
    assert (tmp_path / "x.json").read_bytes() == b'{"steps": []}'


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        (["--scheduler", "local:0"], "bad --scheduler 'local:0'"),
        (["--scheduler", "not an address"], "bad --scheduler"),
        (["--scheduler", "local:2", "--jobs", "2"], "--jobs sets the local processes"),
    ],
)
def test_bad_scheduler_exits_2_with_one_line(extra, needle, capsys):
    from factorgraph_nl.cli import main

    status = main(["evaluate", "--corpus", str(TINY), *extra])
    err = capsys.readouterr().err.strip()
    assert status == 2
    assert needle in err and "fix:" in err and len(err.splitlines()) == 1
