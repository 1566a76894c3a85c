"""What the factor-graph renderers share: colours, layers and label text.

Both renderers (:mod:`factorgraph_nl.render.dot` and :mod:`factorgraph_nl.render.matplotlib_graph`)
draw
the same picture: variables as ellipses, factors as boxes coloured by kind, one cluster per
SDC. Nodes sit in four layers, top to bottom, so every edge joins adjacent layers:

0. the SDCs' own variables (correspondence variables Φ: which thing grounds a phrase,
   which part of the path grounds the SDC);
1. the SDCs' factors, Eq. 4, in the order figure, verb, relation, landmark;
2. the shared variables (the robot's and people's state sequences, s_1..s_T);
3. the shared factors (the prior p(s_1..s_T) of Eq. 3).
"""

from __future__ import annotations

import re

from factorgraph_nl.graph.spec import GraphSpec, SpecNode

__all__ = [
    "FACTOR_COLOURS",
    "FACTOR_EDGE_COLOURS",
    "VARIABLE_COLOURS",
    "display_label",
    "layer_of",
    "mathtext",
    "sdc_title",
]

#: Fill colour of each factor kind (light tints of the Okabe-Ito colour-blind-safe palette).
FACTOR_COLOURS: dict[str, str] = {
    "figure": "#f7d08a",
    "verb": "#a6d4f2",
    "relation": "#8fd6bf",
    "landmark": "#f3ea8c",
    "prior": "#d9d9d9",
    "condition": "#f5c6d8",
}
#: Outline (and edge line) colour of each factor kind: the full-strength palette colours.
FACTOR_EDGE_COLOURS: dict[str, str] = {
    "figure": "#c77f00",
    "verb": "#1f78b4",
    "relation": "#00795a",
    "landmark": "#a89a00",
    "prior": "#666666",
    "condition": "#cc3377",
}
#: Fill colour of each variable kind.
VARIABLE_COLOURS: dict[str, str] = {
    "state": "#ffffff",
    "correspondence": "#eadcf5",
    "event": "#fde0ea",
}
#: Outline colour of variables.
VARIABLE_EDGE_COLOUR = "#333333"
#: Fill and outline of the SDC clusters.
CLUSTER_FILL, CLUSTER_EDGE = "#f6f6f6", "#b0b0b0"

_EMPTY_LABELS = ("", "-", "None", "null")


def layer_of(node: SpecNode) -> int:
    """The layer (0 at the top) a node is drawn in; see the module docstring.

    Examples
    --------
    >>> layer_of(SpecNode("verb[0]", "factor", "verb", "go", sdc=0))
    1
    >>> layer_of(SpecNode("prior", "factor", "prior", "prior"))
    3
    """
    shared = node.sdc is None
    return (2 if shared else 0) + (1 if node.is_factor else 0)


def display_label(node: SpecNode) -> str:
    """The main line of a node's label: its words, "(you)" for an implicit figure.

    Examples
    --------
    >>> display_label(SpecNode("figure[0]", "factor", "figure", "you", sdc=0))
    '(you)'
    >>> display_label(SpecNode("relation[0]", "factor", "relation", "", sdc=0))
    '(none)'
    """
    label = node.label.strip()
    if label in _EMPTY_LABELS:
        return "(none)"
    if node.kind == "figure" and label.lower() == "you":
        return "(you)"
    return label


def sdc_title(spec: GraphSpec, sdc: int) -> str:
    """The cluster title "SDC k: words", numbered from 1 as in the paper.

    Examples
    --------
    >>> spec = GraphSpec("t", [SpecNode("verb[0]", "factor", "verb", "go", sdc=0)], [])
    >>> sdc_title(spec, 0)
    'SDC 1: go'
    """
    words = spec.sdc_words(sdc)
    return f"SDC {sdc + 1}: {words}" if words else f"SDC {sdc + 1}"


# A symbol with a subscript: "r_{1:T}", "v_1", "s_φ1", "φ_landmark". Only plain characters
# may appear in the subscript, so arbitrary text never becomes broken mathtext.
_SUBSCRIPTED = re.compile(
    r"(?<!\w)([A-Za-z\u0370-\u03ff]+)_"
    r"(\{[A-Za-z0-9:.,+\-*\u0370-\u03ff ]*\}|[A-Za-z0-9\u0370-\u03ff]+)"
)


def mathtext(text: str) -> str:
    """Turn subscripts in a label into matplotlib mathtext, or return the text unchanged.

    ``x_{abc}`` and ``x_abc`` become ``$x_{abc}$`` (words of three or more letters in upright
    type). Text that already holds a ``$`` or a backslash is returned as it is: draw it with
    ``parse_math=False``, as the renderer does whenever the result equals the input, so that
    no user text is ever read as mathtext.

    Examples
    --------
    >>> mathtext("r_{1:T}")
    '$r_{1:T}$'
    >>> mathtext("p(v_1 | s_φ1)")
    'p($v_{1}$ | $s_{φ1}$)'
    >>> mathtext("φ_landmark")
    '$φ_{\\\\mathrm{landmark}}$'
    >>> mathtext("costs $5 for r_1")
    'costs $5 for r_1'
    >>> mathtext("Φ_{_}")  # an underscore is never part of a subscript
    'Φ_{_}'
    """
    if "$" in text or "\\" in text:
        return text
    pieces, last = [], 0
    for match in _SUBSCRIPTED.finditer(text):
        pieces.append(text[last : match.start()])
        base, sub = match.group(1), match.group(2)
        sub = sub[1:-1] if sub.startswith("{") else sub
        if len(sub) >= 3 and sub.isalpha():
            sub = r"\mathrm{" + sub + "}"
        sub = sub.replace(" ", r"\ ")
        pieces.append(f"${base}_{{{sub}}}$")
        last = match.end()
    pieces.append(text[last:])
    return "".join(pieces)
