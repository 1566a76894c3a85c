"""Exact max-sum over a chain of pathlet variables, with "which SDCs are grounded" as state.

The robot's path is a chain x_0, x_1, ..., x_H: x_0 is the first move (onto the nearest
pathlet and along it to a node), each later x_t a directed pathlet leaving the node
x_{t-1} reached. The chain state after step t is (x_t, mask): mask is the set of
decomposable SDCs whose relation has been grounded on one of x_0..x_t. A step pays

- for each SDC it grounds on x_t: min over the SDC's landmarks of the relation's cost on
  x_t's piece plus the landmark phrase's cost (the paper's "min over objects and
  pathlets", Alg. 1), and
- :data:`~factorgraph_nl.models.prior.REVERSAL_COST` for turning back at a dead end.

An SDC decomposes when its figure can only be the robot and every landmark is a place,
an object or absent (a person's position is a whole path, not a pathlet). Max-sum over
this chain is exact for that objective: for every state (x_t, mask) and every depth t it
keeps the cheapest prefix (Viterbi, with back-pointers). Chains stop growing once the
prefix is longer than the robot can travel within the horizon (the length of a state's
cheapest prefix decides; a costlier but shorter prefix into the same state is dropped).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from factorgraph_nl.candidates.breadth_first import PathPrefix
from factorgraph_nl.inference import _pathlets
from factorgraph_nl.models.prior import REVERSAL_COST
from factorgraph_nl.models.registry import lookup
from factorgraph_nl.world.paths import arc_lengths, resample_polylines

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph

__all__ = ["ChainResult", "decomposable_sdcs", "solve_chain"]


def decomposable_sdcs(graph: GroundingGraph) -> list[int]:
    """SDCs whose relation factor decomposes over the robot's pathlets.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> decomposable_sdcs(example_graph())  # "go to the kitchen"; "follow" has no relation
    [1]
    """
    found = []
    for factor in graph.factors:
        if factor.kind != "relation" or factor.sdc is None or getattr(factor, "meeting", ""):
            continue  # (a meeting place is scored where the robot meets a person: no pathlet)
        k = factor.sdc
        if graph.variables[f"figure[{k}]"].labels != ("you",):
            continue
        landmark = f"landmark[{k}]"
        entities = graph.domain_entities(landmark) if landmark in graph.variables else []
        if any(e.region is None or e.moves for e in entities):
            continue
        found.append(k)
    return found


def _pieces(polylines: list[np.ndarray], points: int) -> np.ndarray:
    longest = max(len(p) for p in polylines)
    padded = np.empty((len(polylines), longest, 2))
    for i, poly in enumerate(polylines):
        padded[i, : len(poly)] = poly
        padded[i, len(poly) :] = poly[-1]
    cum = arc_lengths(padded)
    query = cum[:, -1:] * np.linspace(0.0, 1.0, points)[None, :]
    return resample_polylines(padded, cum, query)


def _grounding_costs(graph: GroundingGraph, sdcs: list[int], pieces: np.ndarray) -> np.ndarray:
    """(len(sdcs), P): each SDC's best relation + landmark cost on each piece."""
    context = graph.family_context
    out = np.empty((len(sdcs), len(pieces)))
    history = graph.evidence.history
    for row, k in enumerate(sdcs):
        relation = next(f for f in graph.factors if f.name == f"sdc{k}.relation")
        family = lookup("relation", relation.family)
        landmark = f"landmark[{k}]"
        if landmark in graph.variables:
            factor = next(f for f in graph.factors if f.name == f"sdc{k}.landmark")
            phrase = 0.0 - np.asarray(graph.log_table(factor), dtype=float)
            regions = [e.region for e in graph.domain_entities(landmark)]
        else:
            from factorgraph_nl.world.entities import Region

            phrase, regions = np.zeros(1), [Region.disc(history[-1], 1.0)]
        costs = [
            phrase[j] - np.asarray(family(pieces, region, **context), float)
            for j, region in enumerate(regions)
        ]
        out[row] = np.min(costs, axis=0)
    return out


@dataclass(frozen=True, eq=False)
class ChainResult:
    """The chain's Viterbi table: cost of the cheapest prefix into every (depth, state).

    ``cost[t]`` is (roots + moves, masks); ``paths(...)`` rebuilds prefixes as partial
    paths the graph's candidate construction understands.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> r = solve_chain(example_graph(), [1], horizon=4)
    >>> type(r).__name__, r.full_mask  # one decomposable SDC: mask bit 0
    ('ChainResult', 1)
    >>> r.cost[0].shape[1]  # masks: SDC 1 not yet grounded, grounded
    2
    """

    cost: list[np.ndarray]
    back: list[tuple[np.ndarray, np.ndarray]]
    roots: list[Any]
    moves: list[tuple[int, bool]]
    full_mask: int
    polylines: list[np.ndarray]
    lengths: np.ndarray
    ends: np.ndarray

    def best_states(self, count: int) -> list[tuple[int, int, int]]:
        """The ``count`` cheapest (depth, state, mask), all-grounded masks first.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> r = solve_chain(example_graph(), [1], horizon=4)
        >>> len(r.best_states(3))
        3
        """
        masks = self.cost[0].shape[1]
        missing_of = np.array([bin(self.full_mask & ~m).count("1") for m in range(masks)])
        rows = []
        for t, table in enumerate(self.cost):
            state, mask = np.nonzero(np.isfinite(table))
            rows.append(
                np.stack(
                    [missing_of[mask], table[state, mask], np.full(len(state), t), state, mask], 1
                )
            )
        flat = np.concatenate(rows) if rows else np.zeros((0, 5))
        order = np.lexsort((flat[:, 2], flat[:, 1], flat[:, 0]))[:count]
        return [(int(flat[i, 2]), int(flat[i, 3]), int(flat[i, 4])) for i in order]

    def path(self, graph: GroundingGraph, depth: int, state: int, mask: int) -> Any:
        """The cheapest prefix into (depth, state, mask) as a partial path.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> r = solve_chain(g, [1], horizon=3)
        >>> t, s, m = r.best_states(1)[0]
        >>> len(r.path(g, t, s, m).pieces) >= 1
        True
        """
        chosen = []
        for t in range(depth, 0, -1):
            chosen.append(state)
            prev_state, prev_mask = self.back[t - 1]
            state, mask = int(prev_state[state, mask]), int(prev_mask[state, mask])
        root = self.roots[state]
        if not chosen:
            return root
        moves = [index - len(self.roots) for index in reversed(chosen)]
        total = _pathlets.path_length(root)
        ends = list(root.ends)
        for m in moves:
            total += float(self.lengths[m])
            ends.append(total)
        return PathPrefix(
            (*root.pieces, *(self.moves[m] for m in moves)),
            (*root.parts, *(self.polylines[m] for m in moves)),
            tuple(ends),
            int(self.ends[moves[-1]]),
            self.moves[moves[-1]][0],
        )


_MOVES: weakref.WeakKeyDictionary[Any, tuple] = weakref.WeakKeyDictionary()


def _moves(roadmap: Any, points: int) -> tuple:
    """Per roadmap: every directed pathlet, its polyline, length, start and end node, piece."""
    known = _MOVES.get(roadmap)
    if known is None or known[0] != points:
        moves = [(p.id, fwd) for p in roadmap.pathlets for fwd in (True, False)]
        polys = [np.asarray(roadmap.pathlets[pid].polyline, float) for pid, _ in moves]
        polys = [poly if fwd else poly[::-1] for poly, (_, fwd) in zip(polys, moves, strict=True)]
        lengths = np.array(
            [float(np.linalg.norm(np.diff(p, axis=0), axis=-1).sum()) for p in polys]
        )
        starts = np.array(
            [int(roadmap.pathlets[pid].u if fwd else roadmap.pathlets[pid].v) for pid, fwd in moves]
        )
        ends = np.array(
            [int(roadmap.pathlets[pid].v if fwd else roadmap.pathlets[pid].u) for pid, fwd in moves]
        )
        known = (points, moves, polys, lengths, starts, ends, _pieces(polys, points))
        _MOVES[roadmap] = known
    return known[1:]


def solve_chain(
    graph: GroundingGraph,
    sdcs: list[int],
    *,
    horizon: int,
    roots: list[Any] | None = None,
    root_costs: Any = None,
    cache: dict | None = None,
) -> ChainResult:
    """Max-sum over the pathlet chain of ``graph``'s robot for the SDCs ``sdcs``.

    ``roots`` (default: the robot's first moves, :func:`~factorgraph_nl.inference.
    _pathlets.roots`) are where the chain starts; a root of several pieces (a path found
    already, to be continued) grounds nothing on its own pieces. ``cache`` keeps the SDCs'
    grounding costs on every directed pathlet between calls on the same graph; ``root_costs``
    (one per root, default 0) is what starting from each root already costs.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> r = solve_chain(example_graph(), [1], horizon=5)
    >>> len(r.cost) <= 6, r.full_mask  # the chain stops where the horizon ends
    (True, 1)
    """
    roadmap = graph.world.roadmap
    points = graph.config.segment_points
    limit = _pathlets.reach(graph)
    roots = _pathlets.roots(graph) if roots is None else list(roots)
    moves, polys, lengths, starts, ends, move_pieces = _moves(roadmap, points)
    n_roots, n_moves = len(roots), len(moves)
    # States: roots first, then directed pathlets. A root's piece is the graph's piece 0.
    single = [r for r in roots if len(r.pieces) == 1]
    root_set = _pathlets.to_path_set(graph, single, 1) if single else None
    root_pieces, j = [], 1
    for root in roots:
        if len(root.pieces) == 1:
            root_pieces.append(root_set.segments[j, 0])
            j += 1
        else:  # at a node already, or a path to continue: nothing new to ground on
            root_pieces.append(np.repeat(root.parts[-1][-1:], points, axis=0))
    key = ("chain grounding", tuple(sdcs), points)
    if cache is not None and key in cache:
        on_moves = cache[key]
    else:
        on_moves = _grounding_costs(graph, sdcs, move_pieces) if sdcs else np.zeros((0, n_moves))
        if cache is not None:
            cache[key] = on_moves
    on_roots = (
        _grounding_costs(graph, sdcs, np.stack(root_pieces)) if sdcs else np.zeros((0, n_roots))
    )
    ground = np.concatenate([on_roots, on_moves], axis=1)
    for i, root in enumerate(roots):
        if len(root.pieces) != 1:
            ground[:, i] = np.inf
    masks = 1 << len(sdcs)
    full = masks - 1
    # Every (mask, subset to ground now) pair and the cost of that subset on each piece.
    pairs = [(m, s) for m in range(masks) for s in range(masks) if not m & s]
    subset_cost = np.zeros((masks, n_roots + n_moves))
    for s in range(masks):
        for bit, _ in enumerate(sdcs):
            if s >> bit & 1:
                subset_cost[s] += ground[bit]
    state_len = np.concatenate([[_pathlets.path_length(r) for r in roots], lengths])
    tip = np.concatenate([[r.tip for r in roots], ends])
    last = [r.last for r in roots] + [pid for pid, _ in moves]
    # Transitions: state -> move leaving its tip (no straight reversal except at dead ends).
    by_node: dict[int, list[int]] = {}
    for i, node in enumerate(starts):
        by_node.setdefault(int(node), []).append(i)
    src, dst, extra = [], [], []
    for s in range(n_roots + n_moves):
        leaving = by_node.get(int(tip[s]), [])
        allowed = [m for m in leaving if moves[m][0] != last[s]] or leaving
        for m in allowed:
            src.append(s)
            dst.append(n_roots + m)
            extra.append(REVERSAL_COST if moves[m][0] == last[s] and last[s] is not None else 0.0)
    src, dst, extra = np.array(src, int), np.array(dst, int), np.array(extra)
    size = n_roots + n_moves

    def ground_step(arrive: np.ndarray, arrive_len: np.ndarray):
        cost = np.full((size, masks), np.inf)
        from_mask = np.zeros((size, masks), dtype=int)
        length = np.zeros((size, masks))
        for m, s in pairs:
            value = arrive[:, m] + subset_cost[s]
            better = value < cost[:, m | s]
            cost[:, m | s] = np.where(better, value, cost[:, m | s])
            from_mask[:, m | s] = np.where(better, m, from_mask[:, m | s])
            length[:, m | s] = np.where(better, arrive_len[:, m], length[:, m | s])
        return cost, from_mask, length

    start = np.full((size, masks), np.inf)
    start[:n_roots, 0] = 0.0 if root_costs is None else np.asarray(root_costs, float)
    start_len = np.zeros((size, masks))
    start_len[:n_roots] = state_len[:n_roots, None]
    cost, _, length = ground_step(start, start_len)
    table = [cost]
    back = []
    order = np.argsort(dst, kind="stable")
    src_o, dst_o, extra_o = src[order], dst[order], extra[order]
    bounds = (
        np.flatnonzero(np.r_[True, dst_o[1:] != dst_o[:-1]]) if len(dst_o) else np.array([], int)
    )
    targets = dst_o[bounds]
    for _ in range(horizon):
        grow = np.where(length[src_o] < limit, cost[src_o], np.inf) + extra_o[:, None]
        arrive = np.full((size, masks), np.inf)
        arrive_from = np.zeros((size, masks), dtype=int)
        arrive_len = np.zeros((size, masks))
        if len(grow):
            best = np.minimum.reduceat(grow, bounds, axis=0)
            arrive[targets] = best
            # First edge (in sorted order) attaining the minimum: the back-pointer.
            hit = grow == np.repeat(best, np.diff(np.r_[bounds, len(grow)]), axis=0)
            hit_rank = np.where(hit, np.arange(len(grow))[:, None], len(grow))
            first = np.minimum.reduceat(hit_rank, bounds, axis=0)
            first = np.minimum(first, len(grow) - 1)
            arrive_from[targets] = src_o[first]
            arrive_len[targets] = length[src_o[first], np.arange(masks)] + state_len[targets, None]
        cost, from_mask, length = ground_step(arrive, arrive_len)
        prev_state = np.take_along_axis(arrive_from, from_mask, axis=1)
        table.append(cost)
        back.append((prev_state, from_mask))
        if not np.isfinite(cost).any():
            table.pop()
            back.pop()
            break
    return ChainResult(table, back, roots, moves, full, polys, lengths, ends)
