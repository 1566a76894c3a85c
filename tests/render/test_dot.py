"""to_dot: parse the DOT text back with a small independent parser and compare with the spec."""

from __future__ import annotations

import itertools
import random
import shutil
import subprocess

import pytest

from factorgraph_nl.errors import GraphError
from factorgraph_nl.graph.spec import GraphSpec, SpecEdge, SpecNode
from factorgraph_nl.render.dot import to_dot

EXPECTED_CLUSTERS = {
    "one": {"cluster_sdc0": "SDC 1: (you) go to the kitchen"},
    "two": {
        "cluster_sdc0": "SDC 1: (you) meet the person",
        "cluster_sdc1": "SDC 2: (you) at the kitchen",
    },
    "three": {
        "cluster_sdc0": "SDC 1: (you) follow the person",
        "cluster_sdc1": "SDC 2: (you) to the kitchen",
        "cluster_sdc2": "SDC 3: (you) go to the restroom",
    },
}


def test_dot_round_trips_nodes_shapes_edges_and_clusters(spec: GraphSpec, parse_dot) -> None:
    parsed = parse_dot(to_dot(spec))
    assert parsed["name"] == "factor graph"
    assert parsed["attrs"]["label"] == spec.title
    assert set(parsed["nodes"]) == {node.id for node in spec.nodes}
    for node in spec.nodes:
        attrs = parsed["nodes"][node.id]
        assert attrs["shape"] == ("box" if node.is_factor else "ellipse")
        expected_label = node.label if node.label != "you" else "(you)"
        if not node.label:
            expected_label = "(none)"
        assert attrs["label"] == expected_label + (f"\n{node.symbol}" if node.symbol else "")
    assert {frozenset((a, b)) for a, b, _ in parsed["edges"]} == {
        frozenset((edge.factor, edge.variable)) for edge in spec.edges
    }
    assert len(parsed["edges"]) == len(spec.edges)
    for sdc in spec.sdc_indices:
        members = parsed["clusters"][f"cluster_sdc{sdc}"]["members"]
        assert sorted(members) == sorted(node.id for node in spec.nodes if node.sdc == sdc)
    clustered = {m for c in parsed["clusters"].values() for m in c["members"]}
    assert clustered.isdisjoint(node.id for node in spec.nodes if node.sdc is None)


def test_cluster_labels_name_the_sdc_words(specs: dict[str, GraphSpec], parse_dot) -> None:
    for name, expected in EXPECTED_CLUSTERS.items():
        parsed = parse_dot(to_dot(specs[name]))
        labels = {key: value["label"] for key, value in parsed["clusters"].items()}
        assert labels == expected


def test_factor_colours_differ_by_kind(three_sdc_spec: GraphSpec, parse_dot) -> None:
    parsed = parse_dot(to_dot(three_sdc_spec))
    colour_of_kind: dict[str, set[str]] = {}
    for node in three_sdc_spec.factors:
        colour_of_kind.setdefault(node.kind, set()).add(parsed["nodes"][node.id]["fillcolor"])
    assert all(len(colours) == 1 for colours in colour_of_kind.values())
    assert len({next(iter(c)) for c in colour_of_kind.values()}) == len(colour_of_kind) == 5


def test_edges_are_written_from_the_upper_layer_down(three_sdc_spec: GraphSpec, parse_dot) -> None:
    parsed = parse_dot(to_dot(three_sdc_spec))
    nodes = {node.id: node for node in three_sdc_spec.nodes}
    for a, b, _ in parsed["edges"]:
        upper, lower = nodes[a], nodes[b]
        if lower.sdc is not None:  # within an SDC: its Φ variable above its factor
            assert upper.is_variable and lower.is_factor
        elif upper.sdc is not None:  # an SDC factor above a shared state
            assert upper.is_factor and lower.is_variable
        else:  # shared state above the prior
            assert upper.is_variable and lower.kind == "prior"


def test_layout_hints_chain_each_sdc_row_in_reading_order(
    three_sdc_spec: GraphSpec, parse_dot
) -> None:
    parsed = parse_dot(to_dot(three_sdc_spec))
    factors = [f.id for f in three_sdc_spec.factors if f.sdc is not None]
    variables = [v.id for v in three_sdc_spec.variables if v.sdc is not None]
    expected = list(itertools.pairwise(variables)) + list(itertools.pairwise(factors))
    assert [(a, b) for a, b, _ in parsed["hints"]] == expected
    assert factors[:4] == ["figure[0]", "verb[0]", "relation[0]", "landmark[0]"]
    plain = parse_dot(to_dot(three_sdc_spec, layout_hints=False))
    assert plain["hints"] == [] and plain["edges"] == parsed["edges"]


def test_labels_are_escaped(parse_dot) -> None:
    tricky = 'the "big" room \\ φ Φ\nsecond line'
    spec = GraphSpec(
        'Say "hi" \\ now',
        [
            SpecNode('odd "id" \\', "variable", "state", tricky, "s_φ1"),
            SpecNode("f", "factor", "landmark", "a\\nb", sdc=0),
        ],
        [SpecEdge("f", 'odd "id" \\')],
    )
    text = to_dot(spec)
    parsed = parse_dot(text)
    assert parsed["attrs"]["label"] == 'Say "hi" \\ now'
    assert parsed["nodes"]['odd "id" \\']["label"] == tricky + "\ns_φ1"
    assert parsed["nodes"]["f"]["label"] == "a\\nb"  # a literal backslash-n, not a newline
    assert "φ Φ" in text  # unicode is written as is (DOT is UTF-8)


def test_same_spec_same_text(three_sdc_spec: GraphSpec) -> None:
    nodes, edges = list(three_sdc_spec.nodes), list(three_sdc_spec.edges)
    random.Random(1).shuffle(nodes)
    random.Random(2).shuffle(edges)
    assert to_dot(GraphSpec(three_sdc_spec.title, nodes, edges)) == to_dot(three_sdc_spec)


def test_invalid_spec_is_refused() -> None:
    spec = GraphSpec("t", [SpecNode("v", "variable", "state", "v")], [SpecEdge("v", "v")])
    with pytest.raises(GraphError, match="must join a factor to a variable"):
        to_dot(spec)


@pytest.mark.skipif(shutil.which("dot") is None, reason="graphviz is not installed")
def test_graphviz_accepts_the_text(three_sdc_spec: GraphSpec) -> None:
    done = subprocess.run(
        ["dot", "-Tsvg"], input=to_dot(three_sdc_spec).encode(), capture_output=True, timeout=60
    )
    assert done.returncode == 0, done.stderr.decode()
    assert b"<svg" in done.stdout
