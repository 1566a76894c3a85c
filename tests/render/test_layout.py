"""The matplotlib layout: layered, ordered, non-overlapping, inside the frames and the page."""

from __future__ import annotations

import itertools

import pytest

from factorgraph_nl.graph.spec import GraphSpec
from factorgraph_nl.render.matplotlib_graph import layout
from factorgraph_nl.render.style import layer_of, mathtext

KIND_ORDER = ("figure", "verb", "relation", "landmark")


def _box(placed, node_id):
    (x, y), (w, h) = placed.centres[node_id], placed.sizes[node_id]
    return x - w / 2, y - h / 2, x + w / 2, y + h / 2


def _overlap(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


@pytest.fixture
def six_sdc_spec(make) -> GraphSpec:
    words = [
        {"figure": "you", "verb": "go", "relation": "to", "landmark": "the kitchen"},
        {"figure": "you", "verb": "follow", "landmark": "the visitor"},
        {"figure": "you", "relation": "to", "landmark": "the elevators"},
        {"figure": "you", "verb": "meet", "landmark": "the nurse"},
        {"figure": "you", "relation": "at", "landmark": "the restroom"},
        {"figure": "you", "verb": "avoid", "landmark": "the man"},
    ]
    return make("six clauses", words, people=("visitor", "nurse", "man"))


def _check(spec: GraphSpec) -> None:
    placed = layout(spec)
    boxes = {node.id: _box(placed, node.id) for node in spec.nodes}
    for a, b in itertools.combinations(spec.nodes, 2):
        assert not _overlap(boxes[a.id], boxes[b.id]), f"{a.id} overlaps {b.id}"
    for box in boxes.values():  # on the page, above the legend band
        assert box[0] >= 0 and box[2] <= placed.width
        assert box[1] >= placed.legend_height and box[3] <= placed.height
    for node in spec.nodes:
        if node.sdc is not None:
            x0, y0, x1, y1 = placed.clusters[node.sdc]
            box = boxes[node.id]
            assert x0 <= box[0] and box[2] <= x1 and y0 <= box[1] and box[3] <= y1, node.id
    frames = [placed.clusters[k] for k in spec.sdc_indices]
    for left, right in itertools.pairwise(frames):
        assert left[2] < right[0], "SDC frames must run left to right without overlapping"
    # layers strictly top to bottom
    ys = {}
    for node in spec.nodes:
        ys.setdefault(layer_of(node), set()).add(round(placed.centres[node.id][1], 9))
    assert all(len(row) == 1 for row in ys.values())
    rows = [next(iter(ys[layer])) for layer in sorted(ys)]
    assert rows == sorted(rows, reverse=True)
    # factors of an SDC in the order of Eq. 4, left to right
    for sdc in spec.sdc_indices:
        factors = sorted(spec.factors_of(sdc), key=lambda n: placed.centres[n.id][0])
        assert [f.kind for f in factors] == list(KIND_ORDER)


def test_layout_is_clean(spec: GraphSpec) -> None:
    _check(spec)


def test_layout_degrades_gracefully_to_six_sdcs(six_sdc_spec: GraphSpec) -> None:
    _check(six_sdc_spec)
    placed = layout(six_sdc_spec)
    assert placed.width < 40  # inches; one row of six blocks


def test_shared_state_sits_under_the_factors_it_touches(three_sdc_spec: GraphSpec) -> None:
    placed = layout(three_sdc_spec)
    touching = [f.id for f in three_sdc_spec.factors_on("robot_path") if f.sdc is not None]
    xs = [placed.centres[f][0] for f in touching]
    assert min(xs) < placed.centres["robot_path"][0] < max(xs)


def test_layout_is_deterministic(three_sdc_spec: GraphSpec) -> None:
    assert layout(three_sdc_spec) == layout(three_sdc_spec)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("r_{1:T}", "$r_{1:T}$"),
        ("s_1..s_T", "$s_{1}$..$s_{T}$"),
        ("p(sr_2 | s_φ2)", "p($sr_{2}$ | $s_{φ2}$)"),
        ("φ_landmark", r"$φ_{\mathrm{landmark}}$"),
        ("p_{1:T} (person)", "$p_{1:T}$ (person)"),
        ("the kitchen", "the kitchen"),
        ("a_{}", "$a_{}$"),
        ("x_{a b}", r"$x_{a\ b}$"),
        # text holding $ or a backslash is left alone (and drawn with parse_math=False)
        ("costs $5 or $6", "costs $5 or $6"),
        ("r_1 \\ s_2", "r_1 \\ s_2"),
    ],
)
def test_mathtext(text: str, expected: str) -> None:
    assert mathtext(text) == expected
