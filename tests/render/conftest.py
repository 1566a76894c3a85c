"""Hand-made specs of 1-, 2- and 3-SDC commands, shaped as a grounding graph's to_spec would be.

Built by hand from the paper (Eq. 3-4, Fig. 2), not by the code under test: a robot path and
a person path (shared, with the prior), and per SDC a path-part variable φ_k, a grounding
variable for its landmark, and its four factors.
"""

from __future__ import annotations

import pytest

from factorgraph_nl.spec import GraphSpec, SpecEdge, SpecNode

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
