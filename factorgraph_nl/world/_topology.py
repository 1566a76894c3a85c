"""Clean up a traced skeleton graph: prune spurs, contract tiny edges, merge chain nodes.

Works in pixel coordinates on a small mutable multigraph; lengths are in pixels.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from factorgraph_nl.world.skeleton import PixelGraph

__all__ = ["Topology", "clean_topology"]


def _length(rc: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(rc.astype(np.float64), axis=0), axis=1).sum())


@dataclass
class Topology:
    """A mutable multigraph: nodes -> (row, col), edges -> (u, v, pixel chain from u to v).

    Examples
    --------
    >>> topo = Topology({0: (0, 0), 1: (0, 3)}, {})
    >>> key = topo.add_edge(0, 1, np.array([[0, 0], [0, 1], [0, 2], [0, 3]]))
    >>> topo.degree(0), topo.length(key)
    (1, 3.0)
    """

    nodes: dict[int, tuple[int, int]]
    edges: dict[int, tuple[int, int, np.ndarray]]
    incident: dict[int, set[int]] = field(default_factory=dict)
    _lengths: dict[int, float] = field(default_factory=dict)
    _next_key: int = 0

    def __post_init__(self) -> None:
        self.incident = {node: set() for node in self.nodes}
        for key, (u, v, rc) in self.edges.items():
            self.incident[u].add(key)
            self.incident[v].add(key)
            self._lengths[key] = _length(rc)
        self._next_key = max(self.edges, default=-1) + 1

    def add_edge(self, u: int, v: int, rc: np.ndarray) -> int:
        """Add an edge from ``u`` to ``v`` along pixel chain ``rc``; return its new key.

        Examples
        --------
        >>> topo = Topology({0: (0, 0), 1: (0, 3)}, {})
        >>> topo.add_edge(0, 1, np.array([[0, 0], [0, 1], [0, 2], [0, 3]]))
        0
        >>> topo.add_edge(1, 1, np.array([[0, 3], [1, 3], [0, 3]]))  # a self-loop
        1
        >>> topo.incident
        {0: {0}, 1: {0, 1}}
        """
        key = self._next_key
        self._next_key += 1
        self.edges[key] = (u, v, rc)
        self._lengths[key] = _length(rc)
        self.incident[u].add(key)
        self.incident[v].add(key)
        return key

    def remove_edge(self, key: int) -> None:
        """Remove edge ``key``; its end nodes stay.

        Examples
        --------
        >>> topo = Topology({0: (0, 0), 1: (0, 3), 2: (2, 3)}, {})
        >>> a = topo.add_edge(0, 1, np.array([[0, 0], [0, 1], [0, 2], [0, 3]]))
        >>> b = topo.add_edge(1, 2, np.array([[0, 3], [1, 3], [2, 3]]))
        >>> topo.remove_edge(a)
        >>> list(topo.edges), topo.degree(0), topo.degree(1)
        ([1], 0, 1)
        """
        u, v, _ = self.edges.pop(key)
        del self._lengths[key]
        self.incident[u].discard(key)
        self.incident[v].discard(key)

    def remove_node(self, node: int) -> None:
        """Remove ``node`` and every edge at it.

        Examples
        --------
        >>> topo = Topology({0: (0, 0), 1: (0, 3), 2: (2, 3)}, {})
        >>> a = topo.add_edge(0, 1, np.array([[0, 0], [0, 1], [0, 2], [0, 3]]))
        >>> b = topo.add_edge(1, 2, np.array([[0, 3], [1, 3], [2, 3]]))
        >>> topo.remove_node(1)
        >>> sorted(topo.nodes), topo.edges
        ([0, 2], {})
        """
        for key in list(self.incident[node]):
            self.remove_edge(key)
        del self.incident[node]
        del self.nodes[node]

    def degree(self, node: int) -> int:
        """How many edge ends meet at ``node`` (a self-loop counts twice).

        Examples
        --------
        >>> topo = Topology({0: (0, 0), 1: (0, 3), 2: (2, 3)}, {})
        >>> a = topo.add_edge(0, 1, np.array([[0, 0], [0, 1], [0, 2], [0, 3]]))
        >>> b = topo.add_edge(1, 2, np.array([[0, 3], [1, 3], [2, 3]]))
        >>> topo.degree(0), topo.degree(1)
        (1, 2)
        >>> loop = topo.add_edge(2, 2, np.array([[2, 3], [3, 3], [2, 3]]))
        >>> topo.degree(2)
        3
        """
        return sum(2 if self.edges[k][0] == self.edges[k][1] else 1 for k in self.incident[node])

    def length(self, key: int) -> float:
        """The length of edge ``key`` along its pixel chain, in pixels.

        Examples
        --------
        >>> topo = Topology({0: (0, 0), 1: (1, 1)}, {})
        >>> key = topo.add_edge(0, 1, np.array([[0, 0], [0, 1], [1, 1]]))
        >>> topo.length(key)
        2.0
        """
        return self._lengths[key]

    def chain_from(self, key: int, node: int) -> np.ndarray:
        """The edge's pixels oriented to start at ``node``.

        Examples
        --------
        >>> topo = Topology({0: (0, 0), 1: (0, 3), 2: (2, 3)}, {})
        >>> a = topo.add_edge(0, 1, np.array([[0, 0], [0, 1], [0, 2], [0, 3]]))
        >>> b = topo.add_edge(1, 2, np.array([[0, 3], [1, 3], [2, 3]]))
        >>> topo.chain_from(b, 1).tolist(), topo.chain_from(b, 2).tolist()
        ([[0, 3], [1, 3], [2, 3]], [[2, 3], [1, 3], [0, 3]])
        """
        u, _, rc = self.edges[key]
        return rc if u == node else rc[::-1]

    def other(self, key: int, node: int) -> int:
        """The node at the far end of edge ``key`` from ``node``.

        Examples
        --------
        >>> topo = Topology({0: (0, 0), 1: (0, 3), 2: (2, 3)}, {})
        >>> a = topo.add_edge(0, 1, np.array([[0, 0], [0, 1], [0, 2], [0, 3]]))
        >>> b = topo.add_edge(1, 2, np.array([[0, 3], [1, 3], [2, 3]]))
        >>> topo.other(b, 1), topo.other(b, 2)
        (2, 1)
        """
        u, v, _ = self.edges[key]
        return v if u == node else u


def _drop_tiny_cycles(topo: Topology, min_cycle: float) -> bool:
    """Self-loops and parallel pairs enclosing less than ``min_cycle`` of length: artefacts."""
    changed = False
    for key in list(topo.edges):
        u, v, _ = topo.edges[key]
        if u == v and topo.length(key) < min_cycle:
            topo.remove_edge(key)
            changed = True
    by_pair: dict[tuple[int, int], list[int]] = {}
    for key, (u, v, _) in topo.edges.items():
        if u != v:
            by_pair.setdefault((min(u, v), max(u, v)), []).append(key)
    for keys in by_pair.values():
        if len(keys) < 2:
            continue
        keys.sort(key=topo.length)
        shortest = topo.length(keys[0])
        for key in keys[1:]:
            if shortest + topo.length(key) < min_cycle:
                topo.remove_edge(key)
                changed = True
    return changed


def _contract_short_links(topo: Topology, max_link: float) -> bool:
    """Merge two junctions joined by a very short edge (split junction clusters)."""
    for key in sorted(topo.edges, key=topo.length):
        if key not in topo.edges or topo.length(key) > max_link:
            continue
        u, v, rc = topo.edges[key]
        if u == v or topo.degree(u) < 3 or topo.degree(v) < 3:
            continue
        topo.remove_edge(key)
        for other in list(topo.incident[v]):
            a, b, chain = topo.edges[other]
            topo.remove_edge(other)
            start = u if a == v else a
            end = u if b == v else b
            if a == v:
                chain = np.vstack([rc, chain[1:]])
            if b == v:
                chain = np.vstack([chain, rc[::-1][1:]])
            topo.add_edge(start, end, chain)
        topo.remove_node(v)
        return True
    return False


def _prune_spurs(topo: Topology, min_spur: float) -> bool:
    """Remove short dead ends hanging off junctions, shortest first."""
    changed = False
    candidates = [
        key
        for key, (u, v, _) in topo.edges.items()
        if u != v and (topo.degree(u) == 1 or topo.degree(v) == 1)
    ]
    for key in sorted(candidates, key=topo.length):
        if key not in topo.edges or topo.length(key) >= min_spur:
            continue
        u, v, _ = topo.edges[key]
        end, base = (u, v) if topo.degree(u) == 1 else (v, u)
        if topo.degree(end) != 1 or topo.degree(base) < 3:
            continue
        topo.remove_node(end)
        changed = True
    return changed


def _merge_chain_nodes(topo: Topology) -> bool:
    """A node with exactly two distinct edges is no junction: join its edges."""
    changed = False
    for node in list(topo.nodes):
        keys = list(topo.incident.get(node, ()))
        if len(keys) != 2 or any(topo.edges[k][0] == topo.edges[k][1] for k in keys):
            continue
        first, second = keys
        start = topo.other(first, node)
        end = topo.other(second, node)
        chain = np.vstack([topo.chain_from(first, start), topo.chain_from(second, node)[1:]])
        topo.remove_node(node)
        topo.add_edge(start, end, chain)
        changed = True
    return changed


def clean_topology(
    graph: PixelGraph, *, min_spur_px: float, min_cycle_px: float, max_link_px: float
) -> Topology:
    """Prune, contract and merge until nothing changes.

    Examples
    --------
    >>> chain = np.array([[0, c] for c in range(10)])
    >>> spur = np.array([[0, 5], [1, 5]])
    >>> graph = PixelGraph(np.array([[0, 0], [0, 9], [0, 5], [1, 5]]),
    ...                    [(0, 2, chain[:6]), (2, 1, chain[5:]), (2, 3, spur)])
    >>> topo = clean_topology(graph, min_spur_px=3, min_cycle_px=3, max_link_px=1.5)
    >>> [(u, v, len(rc)) for u, v, rc in topo.edges.values()]
    [(0, 1, 10)]
    """
    topo = Topology(
        {i: (int(r), int(c)) for i, (r, c) in enumerate(graph.node_rc)},
        {key: edge for key, edge in enumerate(graph.edges)},
    )
    changed = True
    while changed:
        changed = _drop_tiny_cycles(topo, min_cycle_px)
        while _contract_short_links(topo, max_link_px):
            changed = True
        changed |= _prune_spurs(topo, min_spur_px)
        changed |= _merge_chain_nodes(topo)
    return topo
