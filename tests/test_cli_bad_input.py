"""Bad input to every `fgnl` command: exit 2, one line on stderr, nothing written (docs/formats.md).

The slow parts (simulation, corpus runs, benchmark, ROC scoring) are replaced by functions
that fail the test if reached: every check here must happen before the work starts.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from factorgraph_nl.cli import main

REPO = Path(__file__).resolve().parents[1]
SAVED_BENCH = REPO / "docs" / "bench.json"


def _one_line_error(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert err.startswith("fgnl: error: "), err
    assert "\n" not in err and "\\n" not in err, err
    assert "Traceback" not in err and "internal error" not in err, err
    assert "fix: " in err, err
    return err


def _never(*args, **kwargs):
    raise AssertionError("the work started although the input was bad")


@pytest.fixture
def no_work(monkeypatch):
    """Every slow entry point the CLI calls fails the test if it is reached."""
    monkeypatch.setattr("factorgraph_nl.sim.run.run_scenario", _never)
    monkeypatch.setattr("factorgraph_nl.evaluation.runner.evaluate_corpus", _never)
    monkeypatch.setattr("factorgraph_nl.evaluation.bench.run_benchmark", _never)
    monkeypatch.setattr("factorgraph_nl.models.training.held_out_scores", _never)


@pytest.fixture
def here(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("a file, not a folder")
    (tmp_path / "taken.png").mkdir()
    return tmp_path


def _files(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


# Finding 1: --seed is validated as the YAML seed: is.


def test_negative_seed_is_bad_input(no_work, capsys) -> None:
    assert main(["run", "Go to the kitchen.", "--seed", "-1"]) == 2
    err = _one_line_error(capsys)
    assert "seed must be a non-negative integer -1" in err and "--seed" in err


# Findings 2 and 5: destinations that cannot be written, checked before the work, naming
# the option at fault.

UNWRITABLE = {
    "map into a file's folder": (["map", "--out", "afile/x.png"], "output folder is a file"),
    "map onto a folder": (["map", "--out", "taken.png"], "the path is a folder 'taken.png'"),
    "run trace in a missing folder": (
        ["run", "Go to the kitchen.", "--trace", "nodir/t.json"],
        "choose another --trace path",
    ),
    "run trace onto a folder": (
        ["run", "Go to the kitchen.", "--trace", "taken.png"],
        "give --trace a file name",
    ),
    "run trace as only a suffix": (
        ["run", "Go to the kitchen.", "--trace", ".json"],
        "nothing before its suffix '.json'",
    ),
    "demo picture in a missing folder": (
        ["demo", "--out", "nodir/x.png"],
        "choose another --out path",
    ),
    "evaluate csv in a missing folder": (
        ["evaluate", "--out", "nodir/r.csv"],
        "choose another --out path",
    ),
    "evaluate csv suffix": (["evaluate", "--out", "r.txt"], "valid choices: .csv"),
    "evaluate runs folder is a file": (["evaluate", "--runs", "afile"], "--runs folder is a file"),
    "bench json in a missing folder": (
        ["bench", "--quick", "--json", "nodir/b.json"],
        "choose another --json path",
    ),
    "bench markdown missing": (
        ["bench", "--quick", "--markdown", "nope/x.md"],
        "Markdown file not found 'nope/x.md'",
    ),
    "bench markdown without markers": (
        ["bench", "--quick", "--markdown", "afile"],
        "no generated section",
    ),
    "roc in a missing folder": (["roc", "--out", "nodir/x.png"], "choose another --out path"),
    "graph onto a folder": (["graph", "Go.", "--out", "taken.png"], "the path is a folder"),
    "graph only a suffix": (["graph", "Go.", "--out", ".svg"], "nothing before its suffix"),
}


@pytest.mark.parametrize("case", sorted(UNWRITABLE))
def test_unwritable_destinations_fail_first(case, here, no_work, capsys) -> None:
    args, message = UNWRITABLE[case]
    before = _files(here)
    assert main(args) == 2
    assert message in _one_line_error(capsys)
    assert _files(here) == before


@pytest.mark.skipif(not Path("/proc/self").is_dir(), reason="needs /proc")
@pytest.mark.parametrize(
    ("args", "option"),
    [
        (["run", "Go to the kitchen.", "--trace", "/proc/x.json"], "--trace"),
        (["demo", "--out", "/proc/x.png"], "--out"),
        (["map", "--out", "/proc/x.png"], "--out"),
    ],
)
def test_a_folder_nobody_can_write_to(args, option, no_work, capsys) -> None:
    assert main(args) == 2
    err = _one_line_error(capsys)
    assert "cannot write output file '/proc/x." in err and f"writable {option} path" in err


def test_run_leaves_no_trace_when_the_picture_cannot_be_written(here, no_work, capsys) -> None:
    scenario = REPO / "factorgraph_nl" / "data" / "scenarios" / "willow_go.yaml"
    args = ["run", "--scenario", str(scenario), "--trace", "ok.json", "--out", "nodir/x.png"]
    assert main(args) == 2
    assert "choose another --out path" in _one_line_error(capsys)
    assert not (here / "ok.json").exists()


def test_demo_leaves_no_trace_when_the_picture_cannot_be_written(here, no_work, capsys) -> None:
    assert main(["demo", "--out", "nodir/x.png"]) == 2
    _one_line_error(capsys)
    assert not (here / "demo.json").exists()


def test_bench_repeats_must_be_positive(no_work, capsys) -> None:
    for repeats in ("-2", "0"):
        assert main(["bench", "--quick", "--repeats", repeats]) == 2
        assert f"--repeats must be at least 1 {repeats}" in _one_line_error(capsys)


@pytest.mark.skipif(not SAVED_BENCH.is_file(), reason="needs docs/bench.json")
def test_bench_from_json_markdown_in_a_missing_folder(here, capsys) -> None:
    assert main(["bench", "--from-json", str(SAVED_BENCH), "--markdown", "nope/x.md"]) == 2
    assert "Markdown file not found 'nope/x.md'" in _one_line_error(capsys)


@pytest.mark.skipif(not SAVED_BENCH.is_file(), reason="needs docs/bench.json")
def test_bench_writes_all_its_files_or_none(here, capsys, monkeypatch) -> None:
    from factorgraph_nl.errors import FgnlError

    def broken_plot(result, out_path):
        Path(out_path).write_bytes(b"half a picture")
        raise FgnlError("the plot failed half-way", fix="none needed")

    monkeypatch.setattr("factorgraph_nl.evaluation.bench.plot", broken_plot)
    args = ["bench", "--from-json", str(SAVED_BENCH), "--json", "b.json", "--plot", "b.png"]
    assert main(args) == 2
    assert "half-way" in _one_line_error(capsys)
    assert not (here / "b.json").exists() and not (here / "b.png").exists()
    assert [p.name for p in here.iterdir() if p.name.startswith(".")] == []


# Finding 4: a plugin that fails to import is bad input, named, before any work.


@pytest.mark.parametrize(
    ("source", "reason"),
    [("def broken(:\n", "SyntaxError"), ("raise RuntimeError('boom')\n", "boom")],
)
def test_a_broken_plugin_is_bad_input(source, reason, tmp_path, monkeypatch, capsys) -> None:
    plugin = tmp_path / "my_plugin.py"
    plugin.write_text(source)
    monkeypatch.setenv("FGNL_PLUGINS", str(plugin))
    assert main(["parse", "Go to the kitchen."]) == 2
    err = _one_line_error(capsys)
    assert "my_plugin.py" in err and reason in err and "FGNL_PLUGINS" in err


# Finding 6


def test_perturb_seed_needs_perturb(no_work, capsys) -> None:
    assert main(["evaluate", "--perturb-seed", "3"]) == 2
    err = _one_line_error(capsys)
    assert "--perturb-seed" in err and "add --perturb N" in err


# Finding 7: messages that say what, the value as given, and the fix.


@pytest.mark.parametrize(("given", "shown"), [("0", "'0'"), ("-5", "'-5'")])
def test_compare_max_ms_message(given, shown, capsys) -> None:
    assert main(["compare", "Go to the kitchen.", "--max-ms", given]) == 2
    err = _one_line_error(capsys)
    assert f"--max-ms must be positive {shown}" in err and "max_seconds" not in err


def test_graph_onto_a_folder_without_suffix_names_the_folder(here, capsys) -> None:
    (here / "badout").mkdir()
    assert main(["graph", "Go to the kitchen.", "--out", "badout"]) == 2
    err = _one_line_error(capsys)
    assert "the path is a folder 'badout'" in err and "suffix" not in err


SCENARIO_HEAD = "schema: factorgraph_nl/scenario@1\nmap: willow\n"
BROKEN_SCENARIOS = {
    "not a mapping": ("- a\n", "scenario must be a YAML mapping"),
    "negative seed": (SCENARIO_HEAD + "robot: {at: lounge}\nseed: -3\n", "seed must be"),
    "people not a list": (SCENARIO_HEAD + "robot: {at: lounge}\npeople: bob\n", "people must"),
    "robot not a mapping": (SCENARIO_HEAD + "robot: lounge\n", "robot must be a mapping"),
    "goal not a point": (
        SCENARIO_HEAD + "robot: {at: lounge}\npeople:\n  - name: bob\n    at: lounge\n"
        "    behavior: {kind: walk_to, goal: [1, 2, 3]}\n",
        "goal must be a place name or [x, y]",
    ),
}


@pytest.mark.parametrize("case", sorted(BROKEN_SCENARIOS))
def test_scenario_messages_say_how_to_fix(case, tmp_path, no_work, capsys) -> None:
    text, message = BROKEN_SCENARIOS[case]
    path = tmp_path / "s.yaml"
    path.write_text(text)
    assert main(["run", "Go to the kitchen.", "--scenario", str(path)]) == 2
    assert message in _one_line_error(capsys)


def test_exponent_numbers_yaml_1_1_reads_as_strings(tmp_path) -> None:
    from factorgraph_nl.sim.scenario import load_scenario

    path = tmp_path / "s.yaml"
    path.write_text(SCENARIO_HEAD + "robot: {xy: [1E1, 2]}\nlimits: {max_time: 1e9}\n")
    scenario = load_scenario(path, check_world=False)
    assert scenario.limits.max_time == 1_000_000_000.0
    assert scenario.robot_at == (10.0, 2.0)


def test_a_broken_map_image_is_one_line_naming_the_image(tmp_path, no_work, capsys) -> None:
    (tmp_path / "box.pgm").write_bytes(b"P5\n50 30\n255\n" + bytes(10))  # cut short
    (tmp_path / "box.yaml").write_text(
        "image: box.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    scenario = tmp_path / "s.yaml"
    scenario.write_text("schema: factorgraph_nl/scenario@1\nmap: box.yaml\nrobot: {xy: [1, 1]}\n")
    assert main(["run", "Go.", "--scenario", str(scenario)]) == 2
    err = _one_line_error(capsys)
    assert "cannot read map image" in err and "box.pgm'" in err and "s.yaml" in err
    assert '"' not in err  # not one message quoted inside another


CORPUS_HEAD = "schema: factorgraph_nl/evaluation-corpus@1\nscenarios:\n"
BROKEN_CORPORA = {
    "broken YAML": (CORPUS_HEAD + "  - id: [x\n", "corpus.yaml is not valid YAML at line"),
    "missing file": (
        CORPUS_HEAD + "  - {id: a, file: nope.yaml, category: go, expected: []}\n",
        "scenario file not found 'nope.yaml'",
    ),
    "unknown category": (
        CORPUS_HEAD + "  - {id: a, file: nope.yaml, category: dance, expected: []}\n",
        "unknown category 'dance'",
    ),
}


@pytest.mark.parametrize("case", sorted(BROKEN_CORPORA))
def test_corpus_messages_are_one_clean_line(case, tmp_path, no_work, capsys) -> None:
    text, message = BROKEN_CORPORA[case]
    (tmp_path / "corpus.yaml").write_text(text)
    assert main(["evaluate", "--corpus", str(tmp_path)]) == 2
    assert message in _one_line_error(capsys)


def test_an_error_during_the_run_starts_its_own_line(monkeypatch, capsys) -> None:
    from factorgraph_nl.errors import FgnlError

    def fails_half_way(scenario, command, *, progress, **kwargs):
        progress(5.0)
        raise FgnlError("something went wrong", fix="none needed")

    monkeypatch.setattr("factorgraph_nl.sim.run.run_scenario", fails_half_way)
    assert main(["run", "Go to the kitchen."]) == 2
    err = capsys.readouterr().err
    assert err.split("\n")[-2].startswith("fgnl: error: something went wrong")


def test_plain_fgnl_prints_the_help(capsys) -> None:
    assert main([]) == 0
    captured = capsys.readouterr()
    assert captured.out.startswith("Usage: fgnl") and "error" not in captured.err


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["parse"], "Missing argument 'COMMAND'; fix: run 'fgnl parse --help'"),
        (["run", "--nope"], "No such option '--nope'; fix: run 'fgnl run --help'"),
    ],
)
def test_usage_errors_say_how_to_get_help(args, message, capsys) -> None:
    assert main(args) == 2
    assert message in _one_line_error(capsys)


# Finding 8: an unknown person or place is bad input before the run, as in graph/compare.


def test_run_rejects_an_unknown_person_before_simulating(no_work, capsys) -> None:
    assert main(["run", "Follow Bob."]) == 2
    err = _one_line_error(capsys)
    assert "nothing in the world matches 'bob'" in err
    for name in ("person", "kitchen", "lounge"):
        assert name in err


def test_me_without_a_speaker_says_to_mark_one(no_work, capsys) -> None:
    assert main(["run", "Come to me."]) == 2
    assert "speaker: true" in _one_line_error(capsys)


def _shipped_scenarios() -> list[Path]:
    return sorted((REPO / "factorgraph_nl" / "data" / "scenarios").glob("*.yaml"))


@pytest.mark.parametrize("path", _shipped_scenarios(), ids=lambda p: p.stem)
def test_shipped_scenarios_pass_the_check(path) -> None:
    from factorgraph_nl._cli.run import check_run_input
    from factorgraph_nl.sim.scenario import load_scenario

    check_run_input(load_scenario(path), None, None)


@pytest.mark.parametrize(
    "command",
    ["Go to the fridge.", "Follow the man.", "Bring the person to the kitchen.", "Follow him."],
)
def test_objects_role_nouns_and_anyone_are_not_rejected(command) -> None:
    from factorgraph_nl._cli.run import check_run_input
    from factorgraph_nl.sim.scenario import default_scenario

    check_run_input(default_scenario(), command, None)


def test_valid_run_still_writes_both_files(here, capsys) -> None:
    scenario = here / "s.yaml"
    scenario.write_text(
        SCENARIO_HEAD + 'command: "Go to the copy room."\nrobot: {at: kitchen}\n'
        "limits: {max_time: 30}\n"
    )
    args = ["run", "--scenario", str(scenario), "--trace", "t.json", "--out", "run.svg"]
    assert main(args) in (0, 1)
    assert json.loads((here / "t.json").read_text())["schema"] == "factorgraph_nl/trace@1"
    assert (here / "run.svg").read_bytes().startswith(b"<?xml")
    assert [p.name for p in here.iterdir() if p.name.startswith(".")] == []


@pytest.mark.parametrize(
    ("out_dir", "message"),
    [("afile", "--out-dir folder is a file"), ("afile/params", "--out-dir lies inside a file")],
)
def test_train_out_dir_is_checked_before_training(out_dir, message, here, monkeypatch, capsys):
    monkeypatch.setattr("factorgraph_nl._cli.train.load_trainer", lambda name: _never)
    assert main(["train", "--out-dir", out_dir]) == 2
    assert message in _one_line_error(capsys)


def test_a_missing_output_folder_is_created(tmp_path) -> None:
    # `fgnl evaluate --runs DIR` and `--figures DIR` make the folder, as mkdir -p would.
    from factorgraph_nl.fileio.outputs import check_output_folder

    target = tmp_path / "runs" / "today"
    assert check_output_folder(target, option="--runs") == target
    assert target.is_dir()
