"""The plain, testable spec of a grounding factor graph: nodes, kinds, labels and edges.

A :class:`GraphSpec` is what a :class:`~factorgraph_nl.graph.grounding_graph.GroundingGraph` looks
like once
the numbers are stripped away: which variables there are (the robot's and people's state
sequences, the correspondence variables Φ), which factors join them (per SDC the figure,
verb, relation and landmark factors of Eq. 4, plus the prior p(s_1..s_T) of Eq. 3), and how
each should be labelled. Renderers (:mod:`factorgraph_nl.render.factor_graph`), tests and the docs
read
only this.

The spec is canonical: whatever order nodes and edges are given in, they are stored sorted
(shared nodes first, then SDC by SDC; variables before factors; factors in the paper's
figure, verb, relation, landmark order), so the same graph always gives the same spec, the
same DOT text and the same picture.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from factorgraph_nl.errors import GraphError, UnknownNameError

__all__ = [
    "FACTOR_KINDS",
    "ROLES",
    "SCHEMA",
    "VARIABLE_KINDS",
    "GraphSpec",
    "SpecEdge",
    "SpecNode",
]

#: Schema tag written by :meth:`GraphSpec.to_dict`.
SCHEMA = "factorgraph_nl/graphspec@1"
#: The two roles of a node in a bipartite factor graph.
ROLES: tuple[str, ...] = ("variable", "factor")
#: Variable kinds: state sequences (robot, people), correspondence variables (Φ), and the
#: events of clause conditions (:mod:`factorgraph_nl.graph.events`).
VARIABLE_KINDS: tuple[str, ...] = ("state", "correspondence", "event")
#: Factor kinds, in the order of Eq. 4, then the prior of Eq. 3, then a clause's condition.
FACTOR_KINDS: tuple[str, ...] = ("figure", "verb", "relation", "landmark", "prior", "condition")

_KINDS_BY_ROLE = {"variable": VARIABLE_KINDS, "factor": FACTOR_KINDS}
_NODE_FIELDS = ("id", "role", "kind", "label", "symbol", "sdc")


def _natural_key(text: str) -> tuple[Any, ...]:
    # "landmark[10]" sorts after "landmark[2]".
    return tuple(int(part) if part.isdigit() else part for part in re.split(r"(\d+)", text))


@dataclass(frozen=True)
class SpecNode:
    """One node of the factor graph: a variable or a factor.

    Parameters
    ----------
    id : str
        Unique within the spec, e.g. ``"robot_path"``, ``"landmark[0]"``, ``"verb[0]"``.
    role : str
        ``"variable"`` or ``"factor"``.
    kind : str
        For variables ``"state"`` or ``"correspondence"``; for factors ``"figure"``,
        ``"verb"``, ``"relation"``, ``"landmark"`` or ``"prior"``.
    label : str
        What to print: the SDC words for factors ("follow", "to", "the kitchen"), a name
        for variables ("r_{1:T}", "φ_landmark").
    symbol : str, optional
        The paper's symbol, e.g. ``"p(v_k | s_φk)"``, ``"Φ"``, ``"s_1..s_T"``.
    sdc : int or None, optional
        The index (from 0) of the SDC the node belongs to; ``None`` for shared nodes.

    Examples
    --------
    >>> node = SpecNode("verb[0]", "factor", "verb", "follow", "p(v_1 | s_φ1)", sdc=0)
    >>> node.is_factor, node.is_variable
    (True, False)
    >>> SpecNode.from_dict(node.to_dict()) == node
    True
    """

    id: str
    role: str
    kind: str
    label: str
    symbol: str = ""
    sdc: int | None = None

    @property
    def is_factor(self) -> bool:
        """Whether this node is a factor.

        Examples
        --------
        >>> SpecNode("verb[0]", "factor", "verb", "go").is_factor
        True
        >>> SpecNode("robot_path", "variable", "state", "r_{1:T}").is_factor
        False
        """
        return self.role == "factor"

    @property
    def is_variable(self) -> bool:
        """Whether this node is a variable.

        Examples
        --------
        >>> SpecNode("robot_path", "variable", "state", "r_{1:T}").is_variable
        True
        >>> SpecNode("verb[0]", "factor", "verb", "go").is_variable
        False
        """
        return self.role == "variable"

    def to_dict(self) -> dict[str, Any]:
        """A JSON-able dict of the six fields.

        Examples
        --------
        >>> SpecNode("robot_path", "variable", "state", "r_{1:T}").to_dict()["sdc"] is None
        True
        """
        return {name: getattr(self, name) for name in _NODE_FIELDS}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SpecNode:
        """Build a node from :meth:`to_dict` output; missing ``symbol``/``sdc`` default.

        Examples
        --------
        >>> SpecNode.from_dict({"id": "p", "role": "factor", "kind": "prior", "label": "prior"}).sdc
        """
        missing = [name for name in ("id", "role", "kind", "label") if name not in data]
        if missing:
            raise GraphError(
                "graph spec node lacks fields",
                value=", ".join(missing),
                fix="give every node id, role, kind and label",
            )
        sdc = data.get("sdc")
        return cls(
            id=str(data["id"]),
            role=str(data["role"]),
            kind=str(data["kind"]),
            label=str(data["label"]),
            symbol=str(data.get("symbol", "") or ""),
            sdc=None if sdc is None else int(sdc),
        )


@dataclass(frozen=True)
class SpecEdge:
    """An undirected edge between a factor and one of its variables.

    Examples
    --------
    >>> SpecEdge("verb[0]", "robot_path").to_dict()
    {'factor': 'verb[0]', 'variable': 'robot_path'}
    """

    factor: str
    variable: str

    def to_dict(self) -> dict[str, str]:
        """A JSON-able dict ``{"factor": ..., "variable": ...}``.

        Examples
        --------
        >>> SpecEdge.from_dict(SpecEdge("f", "v").to_dict())
        SpecEdge(factor='f', variable='v')
        """
        return {"factor": self.factor, "variable": self.variable}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SpecEdge:
        """Build an edge from :meth:`to_dict` output.

        Examples
        --------
        >>> SpecEdge.from_dict({"factor": "prior", "variable": "robot_path"}).factor
        'prior'
        """
        if "factor" not in data or "variable" not in data:
            raise GraphError(
                "graph spec edge lacks fields",
                value=dict(data),
                fix="give every edge a factor and a variable",
            )
        return cls(factor=str(data["factor"]), variable=str(data["variable"]))


def _node_order(node: SpecNode) -> tuple[Any, ...]:
    kinds = _KINDS_BY_ROLE.get(node.role, ())
    return (
        -1 if node.sdc is None else node.sdc,
        ROLES.index(node.role) if node.role in ROLES else len(ROLES),
        kinds.index(node.kind) if node.kind in kinds else len(kinds),
        _natural_key(node.id),
    )


@dataclass(frozen=True)
class GraphSpec:
    """A factor graph as plain data: a title, nodes and factor-variable edges.

    Nodes and edges are stored in canonical sorted order (see the module docstring), so
    two specs of the same graph compare equal however they were built. Construction does
    not check consistency; :meth:`validate` does, and the renderers call it.

    Parameters
    ----------
    title : str
        Usually the command, e.g. ``"Go to the kitchen."``.
    nodes : iterable of SpecNode
    edges : iterable of SpecEdge

    Examples
    --------
    >>> spec = GraphSpec("Go to the kitchen.", [
    ...     SpecNode("verb[0]", "factor", "verb", "go", sdc=0),
    ...     SpecNode("robot_path", "variable", "state", "r_{1:T}"),
    ... ], [SpecEdge("verb[0]", "robot_path")])
    >>> [node.id for node in spec.nodes]
    ['robot_path', 'verb[0]']
    >>> spec.validate() is spec
    True
    >>> GraphSpec.from_dict(spec.to_dict()) == spec
    True
    """

    title: str
    nodes: tuple[SpecNode, ...]
    edges: tuple[SpecEdge, ...]

    def __post_init__(self) -> None:
        # Canonical order, whatever the caller's order: the spec is fully determined by the graph.
        object.__setattr__(self, "title", str(self.title))
        object.__setattr__(self, "nodes", tuple(sorted(self.nodes, key=_node_order)))
        order = {node.id: i for i, node in enumerate(self.nodes)}
        edges = sorted(
            self.edges,
            key=lambda e: (
                order.get(e.factor, len(order)),
                order.get(e.variable, len(order)),
                e.factor,
                e.variable,
            ),
        )
        object.__setattr__(self, "edges", tuple(edges))

    # ----------------------------------------------------------------- checks
    def validate(self) -> GraphSpec:
        """Check ids are unique, kinds are known and every edge joins a factor to a variable.

        Returns
        -------
        GraphSpec
            ``self``, so calls chain.

        Raises
        ------
        GraphError
            On the first problem found, naming the node or edge and the valid choices.

        Examples
        --------
        >>> bad = GraphSpec("t", [SpecNode("x", "variable", "path", "x")], [])
        >>> bad.validate()
        Traceback (most recent call last):
        ...
        factorgraph_nl.errors.GraphError: node x has an unknown variable kind 'path'; ...
        """
        seen: dict[str, SpecNode] = {}
        for node in self.nodes:
            if node.id in seen:
                raise GraphError(
                    "duplicate node id", value=node.id, fix="give every node a unique id"
                )
            seen[node.id] = node
            if node.role not in ROLES:
                raise GraphError(
                    f"node {node.id} has an unknown role",
                    value=node.role,
                    choices=ROLES,
                    fix="use one of the valid roles",
                )
            kinds = _KINDS_BY_ROLE[node.role]
            if node.kind not in kinds:
                raise GraphError(
                    f"node {node.id} has an unknown {node.role} kind",
                    value=node.kind,
                    choices=kinds,
                    fix=f"use one of the valid {node.role} kinds",
                )
            if node.sdc is not None and (not isinstance(node.sdc, int) or node.sdc < 0):
                raise GraphError(
                    f"node {node.id} has a bad SDC index",
                    value=node.sdc,
                    fix="use None for shared nodes or an SDC index counted from 0",
                )
        pairs: set[tuple[str, str]] = set()
        for edge in self.edges:
            for end, want in ((edge.factor, "factor"), (edge.variable, "variable")):
                if end not in seen:
                    raise GraphError(
                        f"edge {edge.factor} -- {edge.variable} names an unknown node",
                        value=end,
                        choices=seen,
                        fix="add the node or drop the edge",
                    )
                if seen[end].role != want:
                    raise GraphError(
                        f"edge {edge.factor} -- {edge.variable} must join a factor to a variable,"
                        f" but its {want} end is a {seen[end].role}",
                        value=end,
                        fix="put the factor id in 'factor' and the variable id in 'variable'",
                    )
            if (edge.factor, edge.variable) in pairs:
                raise GraphError(
                    "duplicate edge", value=f"{edge.factor} -- {edge.variable}", fix="list it once"
                )
            pairs.add((edge.factor, edge.variable))
        return self

    # ---------------------------------------------------------------- queries
    @property
    def variables(self) -> tuple[SpecNode, ...]:
        """The variable nodes, in canonical order.

        Examples
        --------
        >>> GraphSpec("t", [SpecNode("r", "variable", "state", "r")], []).variables[0].id
        'r'
        """
        return tuple(node for node in self.nodes if node.is_variable)

    @property
    def factors(self) -> tuple[SpecNode, ...]:
        """The factor nodes, in canonical order.

        Examples
        --------
        >>> GraphSpec("t", [SpecNode("r", "variable", "state", "r")], []).factors
        ()
        """
        return tuple(node for node in self.nodes if node.is_factor)

    @property
    def sdc_indices(self) -> tuple[int, ...]:
        """The SDC indices that own at least one node, ascending.

        Examples
        --------
        >>> GraphSpec("t", [SpecNode("v1", "factor", "verb", "go", sdc=1),
        ...                 SpecNode("v0", "factor", "verb", "follow", sdc=0)], []).sdc_indices
        (0, 1)
        """
        return tuple(sorted({node.sdc for node in self.nodes if node.sdc is not None}))

    def node(self, node_id: str) -> SpecNode:
        """The node with this id; :class:`UnknownNameError` listing the ids otherwise.

        Examples
        --------
        >>> GraphSpec("t", [SpecNode("r", "variable", "state", "r_{1:T}")], []).node("r").label
        'r_{1:T}'
        """
        for node in self.nodes:
            if node.id == node_id:
                return node
        raise UnknownNameError(
            "unknown node id",
            value=node_id,
            choices=[node.id for node in self.nodes],
            fix="use the id of a node in this spec",
        )

    def factors_of(self, sdc: int | None) -> tuple[SpecNode, ...]:
        """The factors of one SDC (``None``: the shared factors such as the prior).

        Examples
        --------
        >>> spec = GraphSpec("t", [SpecNode("verb[0]", "factor", "verb", "go", sdc=0),
        ...                        SpecNode("prior", "factor", "prior", "prior")], [])
        >>> [f.id for f in spec.factors_of(0)], [f.id for f in spec.factors_of(None)]
        (['verb[0]'], ['prior'])
        """
        return tuple(node for node in self.factors if node.sdc == sdc)

    def variables_of(self, factor: str) -> tuple[SpecNode, ...]:
        """The variables a factor touches, in canonical order.

        Examples
        --------
        >>> spec = GraphSpec("t", [SpecNode("verb[0]", "factor", "verb", "go", sdc=0),
        ...                        SpecNode("r", "variable", "state", "r")],
        ...                  [SpecEdge("verb[0]", "r")])
        >>> [v.id for v in spec.variables_of("verb[0]")]
        ['r']
        """
        node = self.node(factor)
        if not node.is_factor:
            raise GraphError(
                "not a factor",
                value=factor,
                choices=[f.id for f in self.factors],
                fix="pass a factor id",
            )
        wanted = {edge.variable for edge in self.edges if edge.factor == factor}
        return tuple(v for v in self.variables if v.id in wanted)

    def factors_on(self, variable: str) -> tuple[SpecNode, ...]:
        """The factors that touch a variable, in canonical order.

        Examples
        --------
        >>> spec = GraphSpec("t", [SpecNode("verb[0]", "factor", "verb", "go", sdc=0),
        ...                        SpecNode("r", "variable", "state", "r")],
        ...                  [SpecEdge("verb[0]", "r")])
        >>> [f.id for f in spec.factors_on("r")]
        ['verb[0]']
        """
        self.node(variable)
        wanted = {edge.factor for edge in self.edges if edge.variable == variable}
        return tuple(f for f in self.factors if f.id in wanted)

    def sdc_words(self, sdc: int) -> str:
        """The words of one SDC, read off its factor labels (figure, verb, relation, landmark).

        An implicit figure ("you") is shown in brackets, as in the paper's "(you)".

        Examples
        --------
        >>> spec = GraphSpec("t", [SpecNode("figure[0]", "factor", "figure", "you", sdc=0),
        ...                        SpecNode("verb[0]", "factor", "verb", "follow", sdc=0),
        ...                        SpecNode("landmark[0]", "factor", "landmark", "the person",
        ...                                 sdc=0)], [])
        >>> spec.sdc_words(0)
        '(you) follow the person'
        """
        words = []
        for factor in self.factors_of(sdc):
            label = factor.label.strip()
            if not label or label in ("-", "∅", "None"):
                continue
            if factor.kind == "figure" and label.lower() in ("you", "(you)"):
                label = "(you)"
            words.append(label)
        return " ".join(words)

    # ------------------------------------------------------------ conversion
    def to_dict(self) -> dict[str, Any]:
        """A JSON-able dict with a schema tag; :meth:`from_dict` inverts it exactly.

        Examples
        --------
        >>> import json
        >>> spec = GraphSpec("Φ", [SpecNode("r", "variable", "state", "r_{1:T}")], [])
        >>> GraphSpec.from_dict(json.loads(json.dumps(spec.to_dict()))) == spec
        True
        """
        return {
            "schema": SCHEMA,
            "title": self.title,
            "nodes": [node.to_dict() for node in self.nodes],
            "edges": [edge.to_dict() for edge in self.edges],
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> GraphSpec:
        """Build and validate a spec from :meth:`to_dict` output.

        Examples
        --------
        >>> GraphSpec.from_dict({"schema": "other@1", "title": "", "nodes": [], "edges": []})
        Traceback (most recent call last):
        ...
        factorgraph_nl.errors.GraphError: unknown graph spec schema 'other@1'; ...
        """
        schema = data.get("schema", SCHEMA)
        if schema != SCHEMA:
            raise GraphError(
                "unknown graph spec schema",
                value=schema,
                choices=[SCHEMA],
                fix="write the spec with GraphSpec.to_dict",
            )
        nodes: Iterable[Mapping[str, Any]] = data.get("nodes", ())
        edges: Iterable[Mapping[str, Any]] = data.get("edges", ())
        spec = cls(
            title=str(data.get("title", "")),
            nodes=tuple(SpecNode.from_dict(node) for node in nodes),
            edges=tuple(SpecEdge.from_dict(edge) for edge in edges),
        )
        return spec.validate()
