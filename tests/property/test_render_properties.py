"""Properties of graph specs and their layout, on random factor graphs."""

from __future__ import annotations

import itertools
import json

from hypothesis import given, settings
from hypothesis import strategies as st

from factorgraph_nl.graph.spec import FACTOR_KINDS, VARIABLE_KINDS, GraphSpec, SpecEdge, SpecNode
from factorgraph_nl.render.dot import to_dot
from factorgraph_nl.render.matplotlib_graph import layout

WORDS = st.text(alphabet="abcφΦ _{}:\"\\$'", min_size=0, max_size=12)


@st.composite
def specs(draw) -> GraphSpec:
    n_sdcs = draw(st.integers(0, 4))
    nodes = [SpecNode("robot_path", "variable", "state", "r_{1:T}")]
    for k in range(n_sdcs):
        for j in range(draw(st.integers(0, 3))):
            kind = draw(st.sampled_from(VARIABLE_KINDS))
            nodes.append(SpecNode(f"phi[{k}][{j}]", "variable", kind, draw(WORDS), sdc=k))
        for kind in draw(st.lists(st.sampled_from(FACTOR_KINDS[:4]), unique=True, max_size=4)):
            nodes.append(SpecNode(f"{kind}[{k}]", "factor", kind, draw(WORDS), draw(WORDS), k))
    if draw(st.booleans()):
        nodes.append(SpecNode("prior", "factor", "prior", "prior", "p(s_1..s_T)"))
    variables = [n.id for n in nodes if n.is_variable]
    edges = []
    for factor in (n.id for n in nodes if n.is_factor):
        for variable in draw(st.lists(st.sampled_from(variables), unique=True, max_size=3)):
            edges.append(SpecEdge(factor, variable))
    order = draw(st.permutations(range(len(nodes))))
    return GraphSpec(draw(WORDS), [nodes[i] for i in order], edges)


@settings(max_examples=40, deadline=None)
@given(specs())
def test_json_round_trip_and_canonical_order(spec: GraphSpec) -> None:
    spec.validate()
    assert GraphSpec.from_dict(json.loads(json.dumps(spec.to_dict()))) == spec
    assert GraphSpec(spec.title, reversed(spec.nodes), reversed(spec.edges)) == spec
    text = to_dot(spec, layout_hints=False)
    assert text.startswith('graph "factor graph" {') and text.endswith("}\n")
    assert text.count(" -- ") == len(spec.edges)
    assert to_dot(spec).startswith(text[: text.rindex("}")])  # hints only add lines at the end


@settings(max_examples=15, deadline=None)
@given(specs())
def test_layout_never_overlaps_and_keeps_sdc_nodes_in_their_frames(spec: GraphSpec) -> None:
    placed = layout(spec)

    def box(node_id):
        (x, y), (w, h) = placed.centres[node_id], placed.sizes[node_id]
        return x - w / 2, y - h / 2, x + w / 2, y + h / 2

    for a, b in itertools.combinations([n.id for n in spec.nodes], 2):
        p, q = box(a), box(b)
        assert not (p[0] < q[2] and q[0] < p[2] and p[1] < q[3] and q[1] < p[3]), (a, b)
    for node in spec.nodes:
        p = box(node.id)
        assert p[0] >= 0 and p[2] <= placed.width and p[1] >= 0 and p[3] <= placed.height
        if node.sdc is not None:
            x0, y0, x1, y1 = placed.clusters[node.sdc]
            assert x0 <= p[0] and p[2] <= x1 and y0 <= p[1] and p[3] <= y1
