"""``fgnl graph`` end to end, through factorgraph_nl.cli.main."""

from __future__ import annotations

import pytest

from factorgraph_nl.cli import main
from factorgraph_nl.render import factor_graph as render_module

DONE_WHEN = "Follow the person to the kitchen, then go to the restroom."


@pytest.fixture(scope="module")
def done_when_dot(tmp_path_factory) -> str:
    out = tmp_path_factory.mktemp("graph") / "g.dot"
    assert main(["graph", DONE_WHEN, "--out", str(out)]) == 0
    return out.read_text(encoding="utf-8")


def test_done_when_dot_is_the_papers_factor_graph(done_when_dot, parse_dot) -> None:
    parsed = parse_dot(done_when_dot)
    # Fig. 2-style parse: three SDCs, each with the fields the sentence gives it
    labels = {name: c["label"] for name, c in parsed["clusters"].items()}
    assert labels == {
        "cluster_sdc0": "SDC 1: (you) follow the person",
        "cluster_sdc1": "SDC 2: (you) to the kitchen",
        "cluster_sdc2": "SDC 3: (you) go to the restroom",
    }
    kinds = {}
    for name, cluster in parsed["clusters"].items():
        boxes = [
            parsed["nodes"][m] for m in cluster["members"] if parsed["nodes"][m]["shape"] == "box"
        ]
        kinds[name] = sorted(box["label"].split("\n")[0] for box in boxes)
    assert kinds == {
        "cluster_sdc0": ["(you)", "follow", "the person"],
        "cluster_sdc1": ["(you)", "the kitchen", "to"],
        "cluster_sdc2": ["(you)", "go", "the restroom", "to"],
    }
    shapes = {node: attrs["shape"] for node, attrs in parsed["nodes"].items()}
    for a, b, _ in parsed["edges"]:  # bipartite: every edge joins a box and an ellipse
        assert {shapes[a], shapes[b]} == {"box", "ellipse"}
    # "follow" needs both the robot's and the person's paths (Sec. 3); both are shared
    follow = next(n for n, a in parsed["nodes"].items() if a["label"].startswith("follow\n"))
    touching = {b if a == follow else a for a, b, _ in parsed["edges"] if follow in (a, b)}
    assert {"robot_path", "person_path[person]"} <= touching
    clustered = {m for c in parsed["clusters"].values() for m in c["members"]}
    assert "robot_path" not in clustered and "person_path[person]" not in clustered
    priors = [a for n, a in parsed["nodes"].items() if a["label"].startswith("prior")]
    assert priors and all(a["shape"] == "box" for a in priors)


@pytest.mark.parametrize("suffix", [".svg", ".png"])
def test_done_when_pictures_without_graphviz(tmp_path, monkeypatch, capsys, suffix) -> None:
    monkeypatch.setattr(render_module.shutil, "which", lambda name: None)
    out = tmp_path / f"g{suffix}"
    assert main(["graph", DONE_WHEN, "--out", str(out)]) == 0
    stdout = capsys.readouterr().out
    assert "3 SDC(s)" in stdout and "(matplotlib)" in stdout
    head = out.read_bytes()[:200]
    assert head.startswith(b"\x89PNG") if suffix == ".png" else b"<svg" in out.read_bytes()


def test_scenario_people_become_state_variables(tmp_path, parse_dot) -> None:
    scenario = tmp_path / "visit.yaml"
    scenario.write_text(
        "schema: factorgraph_nl/scenario@1\n"
        "map: willow\n"
        "command: Follow the visitor to the kitchen.\n"
        "robot: {at: lounge}\n"
        "people:\n"
        "  - name: visitor\n"
        "    at: elevators\n"
        "    behavior: {kind: walk_to, goal: kitchen}\n"
    )
    out = tmp_path / "g.dot"
    assert (
        main(["graph", "Follow the visitor.", "--scenario", str(scenario), "--out", str(out)]) == 0
    )
    parsed = parse_dot(out.read_text(encoding="utf-8"))
    assert "person_path[visitor]" in parsed["nodes"]
    assert len(parsed["clusters"]) == 1


@pytest.mark.parametrize(
    ("command", "out_name", "message"),
    [
        ("", "g.svg", "empty command"),
        ("Go to the zoo.", "g.svg", "nothing in the world matches 'the zoo'; valid choices: "),
        ("Go to the kitchen.", "g.jpg", "unsupported output suffix '.jpg'; valid choices: .dot"),
        ("Go to the kitchen.", "missing/g.svg", "output folder does not exist"),
        ("Go to the kitchen.", "taken.svg", "cannot write output file"),
    ],
)
def test_bad_input_is_one_line_exit_2_and_no_file(tmp_path, capsys, command, out_name, message):
    (tmp_path / "taken.svg").mkdir()
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main(["graph", command, "--out", str(tmp_path / out_name)]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err
    assert "\n" not in err and "Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_missing_scenario_is_exit_2(tmp_path, capsys) -> None:
    code = main(
        [
            "graph",
            "Go to the kitchen.",
            "--scenario",
            str(tmp_path / "no.yaml"),
            "--out",
            str(tmp_path / "g.dot"),
        ]
    )
    assert code == 2
    assert "scenario file not found" in capsys.readouterr().err
    assert not (tmp_path / "g.dot").exists()


def test_graphviz_engine_without_graphviz_fails_fast(tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.setattr(render_module.shutil, "which", lambda name: None)
    out = tmp_path / "g.svg"
    assert main(["graph", "Go to the kitchen.", "--engine", "graphviz", "--out", str(out)]) == 2
    assert "needs graphviz's 'dot' program" in capsys.readouterr().err
    assert not out.exists()
