"""``fgnl evaluate --scheduler``: a real Dask scheduler and two workers on 127.0.0.1.

The test starts them itself, and stops them however it ends; every wait is bounded.
Needs the ``cluster`` extra (``pip install -e '.[test,cluster]'``).
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

pytest.importorskip("distributed", reason="the cluster extra (dask[distributed]) is needed")

TINY = Path(__file__).resolve().parent / "tiny_corpus"
TIMINGS = ["wall_seconds", "cpu_seconds", "replan_mean_seconds"]
STARTUP_S = 90


def _start(args: list[str], folder: Path, name: str) -> subprocess.Popen:
    log = (folder / f"{name}.log").open("w")
    return subprocess.Popen(
        [sys.executable, "-m", *args], stdout=log, stderr=subprocess.STDOUT, cwd=folder
    )


def _stop(processes: list[subprocess.Popen]) -> None:
    for process in processes:
        if process.poll() is None:
            process.terminate()
    for process in processes:
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(timeout=20)


@pytest.fixture
def cluster(tmp_path):
    """The address of a scheduler with two single-threaded workers, all on 127.0.0.1."""
    info = tmp_path / "scheduler.json"
    processes = [
        _start(
            [
                "distributed.cli.dask_scheduler",
                "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                "--scheduler-file", str(info),
            ],
            tmp_path,
            "scheduler",
        )
    ]  # fmt: skip
    try:
        deadline = time.monotonic() + STARTUP_S
        while not info.is_file():
            assert processes[0].poll() is None, (tmp_path / "scheduler.log").read_text()
            assert time.monotonic() < deadline, "the scheduler did not start"
            time.sleep(0.1)
        for k in range(2):
            processes.append(
                _start(
                    [
                        "distributed.cli.dask_worker",
                        "--scheduler-file", str(info), "--host", "127.0.0.1",
                        "--nthreads", "1", "--no-nanny", "--no-dashboard",
                        "--memory-limit", "0", "--death-timeout", "60",
                        "--local-directory", str(tmp_path / f"worker{k}"),
                    ],
                    tmp_path,
                    f"worker{k}",
                )
            )  # fmt: skip
        from distributed import Client

        address = json.loads(info.read_text())["address"]
        with Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=STARTUP_S)
        yield address
    finally:
        _stop(processes[::-1])


def test_a_cluster_evaluation_gives_the_local_rows(cluster, tmp_path, run_evaluate):
    args = ["--corpus", str(TINY), "--no-demonstrators"]
    (tmp_path / "far").mkdir()
    (tmp_path / "here").mkdir()
    status, text = run_evaluate(
        [*args, "--scheduler", cluster, "--runs", str(tmp_path / "far"),
         "--out", str(tmp_path / "far.csv")]
    )  # fmt: skip
    assert status == 0
    assert f"on {cluster} (2 workers)" in text
    status, _ = run_evaluate(
        [
            *args,
            "--jobs",
            "1",
            "--runs",
            str(tmp_path / "here"),
            "--out",
            str(tmp_path / "here.csv"),
        ]
    )
    assert status == 0
    far = pd.read_csv(tmp_path / "far.csv")
    here = pd.read_csv(tmp_path / "here.csv")
    assert list(far["scenario"]) == ["tiny_go_dining", "tiny_meet_guest", "tiny_compound"]
    pd.testing.assert_frame_equal(far.drop(columns=TIMINGS), here.drop(columns=TIMINGS))
    # The workers returned the traces; this process wrote them, the same bytes as here.
    for name in far["scenario"]:
        assert (tmp_path / "far" / f"{name}.json").read_bytes() == (
            tmp_path / "here" / f"{name}.json"
        ).read_bytes()


def test_an_address_with_no_scheduler_exits_2_with_one_line(capsys, monkeypatch):
    from factorgraph_nl.cli import main
    from factorgraph_nl.evaluation import distributed

    monkeypatch.setattr(distributed, "CONNECT_TIMEOUT_S", 2.0)
    status = main(["evaluate", "--corpus", str(TINY), "--scheduler", "tcp://127.0.0.1:9"])
    err = capsys.readouterr().err.strip()
    assert status == 2
    assert "cannot reach the scheduler 'tcp://127.0.0.1:9'" in err and "fix:" in err
    assert len(err.splitlines()) == 1
