"""The plain :class:`~factorgraph_nl.graph.spec.GraphSpec` of a grounding graph, for renderers."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.graph.spec import GraphSpec

__all__ = ["to_spec"]

_FACTOR_SYMBOLS = {
    "figure": "p(f_{k} | s_φ{k})",
    "verb": "p(v_{k} | s_φ{k})",
    "relation": "p(sr_{k} | s_φ{k})",
    "landmark": "p(l_{k} | s_φ{k})",
}


def _variable_text(name: str) -> tuple[str, str]:
    if name == "robot_path":
        return "r_{1:T}", "s_1..s_T"
    if name.startswith("person_path["):
        return f"p_{{1:T}} ({name[len('person_path[') : -1]})", "s_1..s_T"
    role = name.partition("[")[0]
    return f"φ_{role}", "Φ"


def to_spec(graph: GroundingGraph) -> GraphSpec:
    """Variables (state / correspondence) and factors of ``graph`` with their SDC and words.

    Factor labels are the SDC's words ("follow", "to", "the kitchen", "you" for an implicit
    figure; "prior" for priors); ids are the factor names ("sdc0.verb").

    Examples
    --------
    >>> from factorgraph_nl.graph.grounding_graph import GroundingGraph
    >>> from factorgraph_nl.control import build_graph
    >>> from factorgraph_nl.candidates.breadth_first import CandidateConfig
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> g = build_graph([sdc("go", "to", "the kitchen")], corridor_world(),
    ...     history=[2.0, 1.0], candidates=CandidateConfig(max_paths=10, horizon_seconds=5))
    >>> spec = g.to_spec().validate()
    >>> [(n.id, n.label) for n in spec.factors]  # doctest: +NORMALIZE_WHITESPACE
    [('clearance.robot_path', 'personal space'), ('prior.robot_path', 'prior'),
     ('sdc0.figure', 'you'), ('sdc0.verb', 'go'), ('sdc0.relation', 'to'),
     ('sdc0.landmark', 'the kitchen')]
    >>> spec.sdc_words(0)
    '(you) go to the kitchen'
    """
    from factorgraph_nl.graph.spec import GraphSpec, SpecEdge, SpecNode

    nodes = []
    for variable in graph.variables.values():
        label, symbol = _variable_text(variable.name)
        nodes.append(
            SpecNode(variable.name, "variable", variable.kind, label, symbol, variable.sdc)
        )
    edges = []
    for factor in graph.factors:
        if factor.family == "clearance":
            label, symbol = "personal space", "clear(s, people)"
        elif factor.kind == "prior":
            who = factor.variables[0]
            label = "prior" if who == "robot_path" else f"prior ({who[len('person_path[') : -1]})"
            symbol = "p(s_1..s_T)"
        else:
            label = factor.phrase or factor.family or factor.kind
            k = "" if factor.sdc is None else factor.sdc + 1
            symbol = _FACTOR_SYMBOLS.get(factor.kind, "").format(k=k)
        nodes.append(SpecNode(factor.name, "factor", factor.kind, label, symbol, factor.sdc))
        edges.extend(SpecEdge(factor.name, v) for v in factor.variables)
    from factorgraph_nl.graph.events import events_spec

    event_nodes, event_edges = events_spec(graph)  # clause conditions: their event variables
    return GraphSpec(graph.title, tuple(nodes + event_nodes), tuple(edges + event_edges))
