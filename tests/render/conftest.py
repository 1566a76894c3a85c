"""Hand-made specs of 1-, 2- and 3-SDC commands, shaped as a grounding graph's to_spec would be.

Built by hand from the paper (Eq. 3-4, Fig. 2), not by the code under test: a robot path and
a person path (shared, with the prior), and per SDC a path-part variable φ_k, a grounding
variable for its landmark, and its four factors.
"""

from __future__ import annotations

import itertools
import re

import pytest

from factorgraph_nl.graph.spec import GraphSpec, SpecEdge, SpecNode

KINDS = ("figure", "verb", "relation", "landmark")
LETTER = {"figure": "f", "verb": "v", "relation": "sr", "landmark": "l"}


def make_spec(title: str, sdcs: list[dict[str, str]], people: tuple[str, ...] = ("person",)):
    nodes = [
        SpecNode("robot_path", "variable", "state", "r_{1:T}", "s_1..s_T"),
        SpecNode("prior", "factor", "prior", "prior", "p(s_1..s_T)"),
    ]
    edges = [SpecEdge("prior", "robot_path")]
    for name in people:
        nodes.append(SpecNode(f"person_path[{name}]", "variable", "state", f"p_{{1:T}} ({name})"))
        edges.append(SpecEdge("prior", f"person_path[{name}]"))
    for k, sdc in enumerate(sdcs):
        segment, grounding = f"segment[{k}]", f"grounding[{k}]"
        nodes.append(SpecNode(segment, "variable", "correspondence", f"φ_{k + 1}", "Φ", sdc=k))
        nodes.append(SpecNode(grounding, "variable", "correspondence", "φ_landmark", "Φ", sdc=k))
        for kind in KINDS:
            factor = f"{kind}[{k}]"
            symbol = f"p({LETTER[kind]}_{k + 1} | s_φ{k + 1})"
            nodes.append(SpecNode(factor, "factor", kind, sdc.get(kind, ""), symbol, sdc=k))
            edges += [SpecEdge(factor, "robot_path"), SpecEdge(factor, segment)]
            if kind != "figure":
                edges.append(SpecEdge(factor, grounding))
            if kind == "verb":
                edges += [SpecEdge(factor, f"person_path[{name}]") for name in people]
    return GraphSpec(title, nodes, edges)


ONE = make_spec(
    "Go to the kitchen.",
    [{"figure": "you", "verb": "go", "relation": "to", "landmark": "the kitchen"}],
)
TWO = make_spec(
    "Meet the person at the kitchen.",
    [
        {"figure": "you", "verb": "meet", "landmark": "the person"},
        {"figure": "you", "relation": "at", "landmark": "the kitchen"},
    ],
)
THREE = make_spec(
    "Follow the person to the kitchen, then go to the restroom.",
    [
        {"figure": "you", "verb": "follow", "landmark": "the person"},
        {"figure": "you", "relation": "to", "landmark": "the kitchen"},
        {"figure": "you", "verb": "go", "relation": "to", "landmark": "the restroom"},
    ],
)
SPECS = {"one": ONE, "two": TWO, "three": THREE}


@pytest.fixture(params=sorted(SPECS))
def spec(request) -> GraphSpec:
    return SPECS[request.param]


@pytest.fixture
def three_sdc_spec() -> GraphSpec:
    return THREE


@pytest.fixture
def make():
    return make_spec


@pytest.fixture
def specs() -> dict[str, GraphSpec]:
    return dict(SPECS)


# A small DOT reader, independent of the code under test, for checking to_dot output.
_TOKEN = re.compile(r'\s*(?:(//[^\n]*)|("(?:[^"\\]|\\.)*")|(--|[{}\[\];,=])|([A-Za-z_][\w.]*))')


def _tokens(text: str) -> list[str]:
    out, position = [], 0
    while position < len(text):
        match = _TOKEN.match(text, position)
        if match is None:
            if text[position:].strip():
                raise AssertionError(f"cannot tokenise DOT at {text[position : position + 30]!r}")
            break
        position = match.end()
        if match.group(1):  # a comment
            continue
        token = match.group(2) or match.group(3) or match.group(4)
        if token:
            out.append(token)
    return out


def _unquote(token: str) -> str:
    if not token.startswith('"'):
        return token
    # DOT keeps backslashes except before a quote; graphviz labels then read \\ and \n.
    return re.sub(r"\\(.)", lambda m: {"n": "\n"}.get(m.group(1), m.group(1)), token[1:-1])


def read_dot(text: str) -> dict:
    """Nodes {id: attrs}, edges and invisible hint edges [(a, b, attrs)], clusters."""
    tokens = _tokens(text)
    graph = {"nodes": {}, "edges": [], "hints": [], "clusters": {}, "name": None, "attrs": {}}
    assert tokens[0] == "graph", "must be an undirected graph"
    graph["name"] = _unquote(tokens[1])
    assert tokens[2] == "{"
    position = 3

    def attributes(i: int) -> tuple[dict, int]:
        attrs = {}
        assert tokens[i] == "["
        i += 1
        while tokens[i] != "]":
            key, eq, value = tokens[i], tokens[i + 1], tokens[i + 2]
            assert eq == "="
            attrs[_unquote(key)] = _unquote(value)
            i += 3
            if tokens[i] == ",":
                i += 1
        return attrs, i + 1

    def block(i: int, cluster: str | None) -> int:
        while tokens[i] != "}":
            token = tokens[i]
            if token == ";":
                i += 1
            elif token in ("graph", "node", "edge"):
                attrs, i = attributes(i + 1)
                if token == "graph" and cluster is None:
                    graph["attrs"].update(attrs)
            elif token == "subgraph":
                name = _unquote(tokens[i + 1])
                assert tokens[i + 2] == "{"
                graph["clusters"][name] = {"label": None, "members": []}
                i = block(i + 3, name)
            elif token == "{":  # anonymous subgraph, e.g. { rank=same; ... }
                i = block(i + 1, cluster)
            elif tokens[i + 1] == "=":
                if cluster is not None and token == "label":
                    graph["clusters"][cluster]["label"] = _unquote(tokens[i + 2])
                i += 3
            elif tokens[i + 1] == "--":  # an edge statement, possibly a chain a -- b -- c
                chain = [_unquote(token)]
                while tokens[i + 1] == "--":
                    chain.append(_unquote(tokens[i + 2]))
                    i += 2
                i += 1
                attrs = {}
                if tokens[i] == "[":
                    attrs, i = attributes(i)
                for a, b in itertools.pairwise(chain):
                    key = "hints" if attrs.get("style") == "invis" else "edges"
                    graph[key].append((a, b, attrs))
            else:
                node = _unquote(token)
                i += 1
                if tokens[i] == "[":
                    attrs, i = attributes(i)
                    assert node not in graph["nodes"], f"node {node} declared twice"
                    graph["nodes"][node] = attrs
                    if cluster is not None:
                        graph["clusters"][cluster]["members"].append(node)
        return i + 1

    end = block(position, None)
    assert end == len(tokens), "text after the closing brace"
    return graph


@pytest.fixture
def parse_dot():
    return read_dot
