"""GraphSpec: canonical order, exact JSON round trip, validation and queries."""

from __future__ import annotations

import json
import random

import pytest

from factorgraph_nl.errors import GraphError, UnknownNameError
from factorgraph_nl.graph.spec import GraphSpec, SpecEdge, SpecNode


def test_round_trip_through_json_is_exact(spec: GraphSpec) -> None:
    text = json.dumps(spec.to_dict(), ensure_ascii=False)
    again = GraphSpec.from_dict(json.loads(text))
    assert again == spec
    assert json.dumps(again.to_dict(), ensure_ascii=False) == text


def test_order_does_not_depend_on_input_order(three_sdc_spec: GraphSpec) -> None:
    nodes, edges = list(three_sdc_spec.nodes), list(three_sdc_spec.edges)
    rng = random.Random(0)
    for _ in range(5):
        rng.shuffle(nodes)
        rng.shuffle(edges)
        assert GraphSpec(three_sdc_spec.title, nodes, edges) == three_sdc_spec


def test_canonical_order_is_shared_then_per_sdc(three_sdc_spec: GraphSpec) -> None:
    ids = [node.id for node in three_sdc_spec.nodes]
    # shared variables, shared factor, then SDC 0's variables and its factors in Eq. 4 order
    assert ids[:3] == ["person_path[person]", "robot_path", "prior"]
    assert ids[3:9] == [
        "grounding[0]",
        "segment[0]",
        "figure[0]",
        "verb[0]",
        "relation[0]",
        "landmark[0]",
    ]
    assert ids[-1] == "landmark[2]"


def test_natural_sort_of_numbered_ids() -> None:
    nodes = [SpecNode(f"v[{i}]", "variable", "state", "x") for i in (10, 2, 1)]
    assert [n.id for n in GraphSpec("t", nodes, []).nodes] == ["v[1]", "v[2]", "v[10]"]


def test_counts_and_queries(three_sdc_spec: GraphSpec) -> None:
    spec = three_sdc_spec.validate()
    assert len(spec.factors) == 3 * 4 + 1
    assert len(spec.variables) == 2 + 3 * 2
    assert spec.sdc_indices == (0, 1, 2)
    assert [f.kind for f in spec.factors_of(1)] == ["figure", "verb", "relation", "landmark"]
    assert [f.id for f in spec.factors_of(None)] == ["prior"]
    assert [v.id for v in spec.variables_of("verb[0]")] == [
        "person_path[person]",
        "robot_path",
        "grounding[0]",
        "segment[0]",
    ]
    assert [f.id for f in spec.factors_on("segment[2]")] == [
        "figure[2]",
        "verb[2]",
        "relation[2]",
        "landmark[2]",
    ]
    assert spec.sdc_words(0) == "(you) follow the person"
    assert spec.sdc_words(2) == "(you) go to the restroom"


def test_unknown_node_lists_choices(three_sdc_spec: GraphSpec) -> None:
    with pytest.raises(UnknownNameError, match=r"valid choices: .*robot_path"):
        three_sdc_spec.node("nope")
    with pytest.raises(GraphError, match="not a factor"):
        three_sdc_spec.variables_of("robot_path")


def _one(nodes, edges):
    return GraphSpec("t", nodes, edges)


V = SpecNode("r", "variable", "state", "r")
F = SpecNode("f", "factor", "verb", "go", sdc=0)


@pytest.mark.parametrize(
    ("nodes", "edges", "message"),
    [
        ([V, SpecNode("r", "variable", "state", "again")], [], "duplicate node id 'r'"),
        ([SpecNode("x", "edge", "state", "x")], [], "unknown role 'edge'.*factor, variable"),
        (
            [SpecNode("x", "variable", "verb", "x")],
            [],
            "unknown variable kind 'verb'.*correspondence, event, state",
        ),
        (
            [SpecNode("x", "factor", "state", "x")],
            [],
            "unknown factor kind 'state'.*figure, landmark, prior, relation, verb",
        ),
        ([V, F], [SpecEdge("r", "f")], "must join a factor to a variable"),
        ([V, F], [SpecEdge("f", "ghost")], "unknown node 'ghost'"),
        ([V, F], [SpecEdge("f", "r"), SpecEdge("f", "r")], "duplicate edge"),
        ([SpecNode("x", "variable", "state", "x", sdc=-1)], [], "bad SDC index"),
    ],
)
def test_validate_rejects(nodes, edges, message) -> None:
    with pytest.raises(GraphError, match=message) as info:
        _one(nodes, edges).validate()
    assert "\n" not in str(info.value)


def test_from_dict_rejects_missing_fields() -> None:
    with pytest.raises(GraphError, match="lacks fields 'role, kind, label'"):
        GraphSpec.from_dict({"title": "t", "nodes": [{"id": "x"}], "edges": []})
    with pytest.raises(GraphError, match="edge lacks fields"):
        GraphSpec.from_dict({"title": "t", "nodes": [], "edges": [{"factor": "x"}]})
