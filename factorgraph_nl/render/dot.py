"""DOT text of a factor graph, for graphviz or for reading.

Variables are ellipses, factors boxes (``shape=box``) filled by kind, and each SDC's own
nodes sit in a ``subgraph cluster_sdc<k>`` labelled "SDC k+1: words". Shared nodes (the
state sequences and the priors) are outside every cluster. Each layer (see
:mod:`factorgraph_nl.render.style`) is one ``rank=same`` group and edges are written from the
upper layer to the lower one, so ``dot`` puts the correspondence variables above their
factors and the shared states below them; optional invisible edges keep reading order.
"""

from __future__ import annotations

from factorgraph_nl.graph.spec import GraphSpec, SpecNode
from factorgraph_nl.render.style import (
    CLUSTER_EDGE,
    CLUSTER_FILL,
    FACTOR_COLOURS,
    FACTOR_EDGE_COLOURS,
    VARIABLE_COLOURS,
    VARIABLE_EDGE_COLOUR,
    display_label,
    layer_of,
    sdc_title,
)

__all__ = ["dot_quote", "to_dot"]

_FONT = "Helvetica"


def dot_quote(text: str) -> str:
    """A DOT double-quoted string: backslashes doubled, quotes escaped, newlines as ``\\n``.

    Examples
    --------
    >>> print(dot_quote('say "hi"'))
    "say \\"hi\\""
    >>> print(dot_quote("a\\\\b\\nc"))
    "a\\\\b\\nc"
    """
    escaped = text.replace("\\", "\\\\").replace('"', '\\"')
    escaped = escaped.replace("\r\n", "\n").replace("\r", "\n").replace("\n", "\\n")
    return f'"{escaped}"'


def _attributes(pairs: dict[str, str]) -> str:
    return "[" + ", ".join(f"{key}={dot_quote(value)}" for key, value in pairs.items()) + "]"


def _node_statement(node: SpecNode) -> str:
    text = display_label(node)
    if node.symbol:
        text += "\n" + node.symbol
    if node.is_factor:
        style = {
            "shape": "box",
            "style": "filled",
            "fillcolor": FACTOR_COLOURS[node.kind],
            "color": FACTOR_EDGE_COLOURS[node.kind],
        }
    else:
        style = {
            "shape": "ellipse",
            "style": "filled",
            "fillcolor": VARIABLE_COLOURS[node.kind],
            "color": VARIABLE_EDGE_COLOUR,
        }
    attributes = {"label": text, **style, "tooltip": f"{node.role} {node.kind}: {node.id}"}
    return f"{dot_quote(node.id)} {_attributes(attributes)};"


def to_dot(spec: GraphSpec, *, layout_hints: bool = True) -> str:
    """The DOT text of a spec: ``graph "factor graph" { ... }``, validated first.

    Parameters
    ----------
    spec : GraphSpec
    layout_hints : bool
        Add invisible edges (``style="invis"``, after a comment saying so) that make graphviz
        keep the SDCs, and the fields within each, in reading order. Every visible edge is
        an edge of the spec, and vice versa.

    Returns
    -------
    str
        Deterministic DOT text (same spec, same text), ending with a newline.

    Examples
    --------
    >>> from factorgraph_nl.graph.spec import SpecEdge
    >>> spec = GraphSpec("Go to the kitchen.", [
    ...     SpecNode("robot_path", "variable", "state", "r_{1:T}"),
    ...     SpecNode("verb[0]", "factor", "verb", "go", "p(v_1 | s_φ1)", sdc=0),
    ... ], [SpecEdge("verb[0]", "robot_path")])
    >>> text = to_dot(spec)
    >>> text.splitlines()[0]
    'graph "factor graph" {'
    >>> 'subgraph "cluster_sdc0"' in text and 'shape="box"' in text
    True
    >>> '"verb[0]" -- "robot_path" [' in text
    True
    """
    spec.validate()
    nodes = {node.id: node for node in spec.nodes}
    lines = [
        'graph "factor graph" {',
        f"  graph {_attributes({'label': spec.title, 'labelloc': 't', 'fontname': _FONT})};",
        f"  graph {_attributes({'fontsize': '16', 'nodesep': '0.25', 'ranksep': '0.6'})};",
        # newrank lets one rank=same group span several clusters
        f"  graph {_attributes({'newrank': 'true'})};",
        f"  node {_attributes({'fontname': _FONT, 'fontsize': '11', 'penwidth': '1.3'})};",
        f"  edge {_attributes({'color': '#777777', 'penwidth': '1.0'})};",
    ]
    # SDC clusters first: graphviz then keeps them left to right in sentence order
    for sdc in spec.sdc_indices:
        cluster = {
            "label": sdc_title(spec, sdc),
            "style": "rounded,filled",
            "fillcolor": CLUSTER_FILL,
            "color": CLUSTER_EDGE,
            "fontname": _FONT,
            "fontsize": "13",
        }
        lines += ["", f"  subgraph {dot_quote(f'cluster_sdc{sdc}')} {{"]
        lines += [f"    {key}={dot_quote(value)};" for key, value in cluster.items()]
        lines += ["    " + _node_statement(node) for node in spec.nodes if node.sdc == sdc]
        lines.append("  }")
    lines += ["", "  // shared variables and factors: the state sequences and the prior (Eq. 3)"]
    lines += ["  " + _node_statement(node) for node in spec.nodes if node.sdc is None]
    lines += ["", "  // one rank per layer: SDC variables, SDC factors, shared states, priors"]
    layers = {}
    for node in spec.nodes:
        layers.setdefault(layer_of(node), []).append(node)
    for layer in sorted(layers):
        ids = "; ".join(dot_quote(node.id) for node in layers[layer])
        lines.append(f"  {{ rank=same; {ids}; }}")
    lines += ["", "  // edges join a factor to a variable, written from the upper layer down"]
    for edge in spec.edges:
        factor, variable = nodes[edge.factor], nodes[edge.variable]
        upper, lower = sorted((factor, variable), key=layer_of)
        colour = FACTOR_EDGE_COLOURS[factor.kind]
        lines.append(
            f"  {dot_quote(upper.id)} -- {dot_quote(lower.id)} {_attributes({'color': colour})};"
        )
    hints = [layers[layer] for layer in (0, 1) if len(layers.get(layer, ())) > 1]
    if layout_hints and hints:
        lines += ["", "  // layout hints, not graph edges: keep SDCs and fields in reading order"]
        for row in hints:
            chain = " -- ".join(dot_quote(node.id) for node in row)
            lines.append(f"  {chain} {_attributes({'style': 'invis'})};")
    lines.append("}")
    return "\n".join(lines) + "\n"
