"""fgnl compare and fgnl bench from the command line."""

from __future__ import annotations

import json

from factorgraph_nl.cli import main


def test_compare_prints_one_row_per_backend(capsys) -> None:
    status = main(["compare", "Go to the kitchen.", "--backends", "enumerate,max_product"])
    out = capsys.readouterr().out
    assert status == 0
    lines = out.splitlines()
    assert lines[1].split()[:3] == ["backend", "cost", "groundings"]
    assert lines[2].startswith("enumerate") and lines[3].startswith("max_product")
    assert "kitchen" in lines[2]


def test_compare_shows_refusals(capsys, refusing_backend) -> None:
    status = main(
        ["compare", "Follow the person.", "--backends", f"max_product,{refusing_backend}"]
    )
    out = capsys.readouterr().out
    assert status == 0 and "refused: picky: no SDC decomposes" in out
    assert "refused: max_product" not in out  # it plans every built graph


def test_compare_unknown_backend_exits_2_with_the_names(capsys) -> None:
    status = main(["compare", "Go to the kitchen.", "--backends", "enumerate,bfs"])
    err = capsys.readouterr().err
    assert status == 2
    assert "unknown backend 'bfs'" in err and "beam" in err and "Traceback" not in err


def test_bench_quick_writes_json_with_the_expected_keys(tmp_path, capsys) -> None:
    out = tmp_path / "bench.json"
    plot = tmp_path / "bench.png"
    status = main(["bench", "--quick", "--json", str(out), "--plot", str(plot)])
    assert status == 0
    data = json.loads(out.read_text())
    assert data["schema"] == "factorgraph_nl/bench@1"
    for key in ("latency", "deep", "max_product_horizon_30", "features", "targets", "environment"):
        assert key in data
    row = data["latency"][0]
    for key in ("sdcs", "pairs", "enumerate_ms", "alg1_loop_ms", "loop_over_enumerate"):
        assert key in row
    assert row["same_optimum_loop"] is True
    # Inference alone against pgmpy at the sizes --quick reaches, every answer the same.
    assert {r["joint_target"] for r in data["pgmpy"]} == {10**3, 10**4}
    assert all(r["same_optimum_bp"] and r["same_optimum_ve"] for r in data["pgmpy"])
    assert plot.stat().st_size > 10_000
    measured = capsys.readouterr().out
    assert "issue" not in measured.lower() and "10^4" in measured
    # A saved run reports again, unchanged, without measuring: the docs draw from it.
    again = tmp_path / "again.png"
    assert main(["bench", "--from-json", str(out), "--plot", str(again)]) == 0
    replayed = capsys.readouterr().out
    assert replayed.split("wrote")[0] == measured.split("wrote")[0]
    assert again.stat().st_size > 10_000


def test_bench_from_json_rejects_bad_files_with_one_line(tmp_path, capsys) -> None:
    broken = tmp_path / "broken.json"
    broken.write_text("{not json")
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"schema": "something/else@1"}))
    partial = tmp_path / "partial.json"
    partial.write_text(json.dumps({"schema": "factorgraph_nl/bench@1", "latency": []}))
    cases = {
        str(tmp_path / "missing.json"): "no such benchmark result",
        str(broken): "cannot read the benchmark result",
        str(other): "not a benchmark result of this version",
        str(partial): "misses keys",
    }
    for path, message in cases.items():
        assert main(["bench", "--from-json", path]) == 2
        err = capsys.readouterr().err
        assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert main(["bench", "--from-json", str(partial), "--quick"]) == 2
    assert "--quick, --repeats and --closed-loop only apply" in capsys.readouterr().err
    assert main(["bench", "--from-json", str(partial), "--closed-loop"]) == 2
    assert "--closed-loop only apply" in capsys.readouterr().err


def test_bench_refuses_a_non_png_plot(capsys) -> None:
    assert main(["bench", "--quick", "--plot", "x.svg"]) == 2


def test_a_third_party_backend_appears_in_compare(capsys) -> None:
    from factorgraph_nl.inference.registry import UNLIMITED, backend, unregister

    @backend("loopback-cli")
    class Loopback:
        name = "loopback-cli"

        def plan(self, graph, *, budget=UNLIMITED):
            return graph.best_plan_exhaustive()

    try:
        status = main(["compare", "Go to the kitchen.", "--backends", "enumerate,loopback-cli"])
        out = capsys.readouterr().out.splitlines()
    finally:
        unregister("loopback-cli")
    assert status == 0
    rows = {line.split()[0]: line.split() for line in out[2:4]}
    assert float(rows["loopback-cli"][1]) == float(rows["enumerate"][1])
    assert rows["loopback-cli"][-2] == "-"  # it reports no candidate count
