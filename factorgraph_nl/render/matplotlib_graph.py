"""Draw a factor graph with matplotlib alone: a deterministic layered layout.

No graphviz is needed. The layout works in inches, top to bottom (layers as in
:mod:`factorgraph_nl.render.style`):

- one column block per SDC, in sentence order, framed and titled "SDC k: words"; inside it
  the SDC's correspondence variables Φ on top and its four factors (figure, verb, relation,
  landmark) in a row below;
- below all blocks, the shared state sequences (robot, people), each placed under the
  mean position of the factors it touches; below them the prior;
- a legend of factor and variable kinds at the bottom.

Nodes in a row keep their canonical order and are pushed apart until they do not overlap,
so the same spec always gives the same picture. Edges are straight lines in the colour of
their factor's kind.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from factorgraph_nl.graph.spec import FACTOR_KINDS, VARIABLE_KINDS, GraphSpec
from factorgraph_nl.render.style import (
    CLUSTER_EDGE,
    CLUSTER_FILL,
    FACTOR_COLOURS,
    FACTOR_EDGE_COLOURS,
    VARIABLE_COLOURS,
    VARIABLE_EDGE_COLOUR,
    display_label,
    layer_of,
    mathtext,
    sdc_title,
)

__all__ = ["Layout", "draw_matplotlib", "layout"]

LABEL_SIZE, SYMBOL_SIZE, CLUSTER_SIZE, TITLE_SIZE = 10.5, 9.0, 10.5, 13.0
GAP_X = 0.22  # between nodes of a row, inches
BLOCK_GAP = 0.4  # between SDC blocks
BLOCK_PAD = 0.18  # inside an SDC frame
ROW_GAP = 0.5  # between the Φ row and the factor row
FAN_GAP = (1.25, 3.0)  # factor row to shared states, grows with the width: room for the fan
MARGIN = 0.3

_KIND_NAMES = {
    "figure": "figure  p(f_k | s_φk)",
    "verb": "verb  p(v_k | s_φk)",
    "relation": "relation  p(sr_k | s_φk)",
    "landmark": "landmark  p(l_k | s_φk)",
    "prior": "prior  p(s_1..s_T)",
    "state": "state sequence",
    "correspondence": "correspondence Φ",
    "condition": "condition  gate(t_e, s_φk)",
    "event": "event t_e",
}


@dataclass(frozen=True)
class Layout:
    """Where everything goes, in inches from the lower-left corner of the figure.

    Attributes
    ----------
    width, height : float
        Figure size.
    centres : dict
        Node id to ``(x, y)`` centre.
    sizes : dict
        Node id to ``(width, height)``.
    clusters : dict
        SDC index to the frame ``(x0, y0, x1, y1)``.
    legend_height : float
        Height of the legend band at the bottom.
    legend_columns : int
        Legend entries per row.

    Examples
    --------
    >>> Layout(1.0, 1.0, {}, {}, {}, 0.0, 1).width
    1.0
    """

    width: float
    height: float
    centres: dict[str, tuple[float, float]]
    sizes: dict[str, tuple[float, float]]
    clusters: dict[int, tuple[float, float, float, float]]
    legend_height: float
    legend_columns: int


def _text(where, x: float, y: float, raw: str, **style):
    """Draw a label with its subscripts as mathtext; any other text is drawn literally."""
    shown = mathtext(raw)
    return where.text(x, y, shown, parse_math=shown != raw, **style)


class _Measure:
    """Text extents in inches, from a scratch figure at 72 dpi (1 pixel = 1 point)."""

    def __init__(self) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.figure = Figure(figsize=(4, 4), dpi=72)
        self.renderer = FigureCanvasAgg(self.figure).get_renderer()

    def __call__(self, text: str, size: float, weight: str = "normal") -> tuple[float, float]:
        if not text:
            return 0.0, 0.0
        artist = _text(self.figure, 0, 0, text, fontsize=size, fontweight=weight)
        box = artist.get_window_extent(self.renderer)
        artist.remove()
        return float(box.width) / 72.0, float(box.height) / 72.0


def _spread(
    desired: list[float],
    widths: list[float],
    gap: float,
    bounds: tuple[float, float] | None = None,
) -> list[float]:
    """Positions in the given order, near ``desired``, never overlapping, inside ``bounds``.

    Without bounds the row keeps the mean of ``desired``; with bounds (wide enough for the
    row) every node is clamped into them and the row is swept right, then left.
    """
    if not desired:
        return []
    positions = list(desired)
    if bounds is not None:
        positions = [
            min(max(x, bounds[0] + w / 2), bounds[1] - w / 2)
            for x, w in zip(desired, widths, strict=True)
        ]
    for i in range(1, len(positions)):
        least = positions[i - 1] + (widths[i - 1] + widths[i]) / 2 + gap
        positions[i] = max(positions[i], least)
    if bounds is None:
        shift = sum(desired) / len(desired) - sum(positions) / len(positions)
        return [x + shift for x in positions]
    positions[-1] = min(positions[-1], bounds[1] - widths[-1] / 2)
    for i in range(len(positions) - 2, -1, -1):
        most = positions[i + 1] - (widths[i] + widths[i + 1]) / 2 - gap
        positions[i] = min(positions[i], most)
    return positions


def _row_order(desired: list[float]) -> list[int]:
    # left to right by desired position; ties keep canonical order
    return sorted(range(len(desired)), key=lambda i: (round(desired[i], 6), i))


def layout(spec: GraphSpec) -> Layout:
    """Compute the deterministic layered layout of a (validated) spec.

    Examples
    --------
    >>> from factorgraph_nl.graph.spec import SpecEdge, SpecNode
    >>> spec = GraphSpec("Go.", [SpecNode("r", "variable", "state", "r_{1:T}"),
    ...                          SpecNode("verb[0]", "factor", "verb", "go", sdc=0)],
    ...                  [SpecEdge("verb[0]", "r")])
    >>> placed = layout(spec)
    >>> placed.centres["verb[0]"][1] > placed.centres["r"][1]   # factors above shared states
    True
    """
    measure = _Measure()
    sizes: dict[str, tuple[float, float]] = {}
    for node in spec.nodes:
        label_w, label_h = measure(display_label(node), LABEL_SIZE, "bold")
        symbol_w, symbol_h = measure(node.symbol, SYMBOL_SIZE)
        text_w, text_h = max(label_w, symbol_w), label_h + symbol_h + (0.05 if symbol_h else 0)
        if node.is_factor:
            sizes[node.id] = (text_w + 0.24, text_h + 0.2)
        else:
            height = max(text_h * 1.45 + 0.1, 0.5)
            sizes[node.id] = (max(text_w * 1.25 + 0.25, height), height)

    neighbours: dict[str, list[str]] = {node.id: [] for node in spec.nodes}
    for edge in spec.edges:
        neighbours[edge.factor].append(edge.variable)
        neighbours[edge.variable].append(edge.factor)
    rows = {layer: [n for n in spec.nodes if layer_of(n) == layer] for layer in range(4)}

    def row_height(layer: int) -> float:
        return max((sizes[n.id][1] for n in rows[layer]), default=0.0)

    # Horizontal positions first: one block per SDC, left to right.
    x_of: dict[str, float] = {}
    block_spans: dict[int, tuple[float, float]] = {}
    left = 0.0
    for sdc in spec.sdc_indices:
        factors = [n for n in rows[1] if n.sdc == sdc]
        variables = [n for n in rows[0] if n.sdc == sdc]
        factor_w = sum(sizes[n.id][0] for n in factors) + GAP_X * max(len(factors) - 1, 0)
        variable_w = sum(sizes[n.id][0] for n in variables) + GAP_X * max(len(variables) - 1, 0)
        title_w = measure(sdc_title(spec, sdc), CLUSTER_SIZE)[0]
        block_w = max(factor_w, variable_w, title_w) + 2 * BLOCK_PAD
        centre = left + block_w / 2
        x = centre - factor_w / 2
        for node in factors:
            x_of[node.id] = x + sizes[node.id][0] / 2
            x += sizes[node.id][0] + GAP_X
        desired = []
        for node in variables:
            xs = [x_of[f] for f in neighbours[node.id] if f in x_of]
            desired.append(sum(xs) / len(xs) if xs else centre)
        order = _row_order(desired)
        variables = [variables[i] for i in order]
        widths = [sizes[n.id][0] for n in variables]
        frame = (left + BLOCK_PAD, left + block_w - BLOCK_PAD)  # the Φ row stays in its frame
        placed = _spread([desired[i] for i in order], widths, GAP_X, frame)
        for node, x in zip(variables, placed, strict=True):
            x_of[node.id] = x
        block_spans[sdc] = (left, left + block_w)
        left += block_w + BLOCK_GAP
    blocks_width = left - BLOCK_GAP if block_spans else 0.0

    for layer in (2, 3):
        desired = []
        for node in rows[layer]:
            xs = [x_of[other] for other in neighbours[node.id] if other in x_of]
            desired.append(sum(xs) / len(xs) if xs else blocks_width / 2)
        order = _row_order(desired)
        nodes = [rows[layer][i] for i in order]
        widths = [sizes[n.id][0] for n in nodes]
        placed = _spread([desired[i] for i in order], widths, max(0.72, 0.06 * blocks_width))
        for node, x in zip(nodes, placed, strict=True):
            x_of[node.id] = x

    # Vertical positions, from the top (y = 0) downwards; shifted up at the end.
    title_h = measure(spec.title, TITLE_SIZE)[1] + 0.35 if spec.title else 0.15
    cluster_label_h = measure("SDC 1: Xy", CLUSTER_SIZE)[1] + 0.16
    top_of_clusters = -title_h
    row_y = {0: top_of_clusters - cluster_label_h - row_height(0) / 2}
    above_row1 = row_y[0] - row_height(0) / 2 - ROW_GAP if rows[0] else row_y[0]
    row_y[1] = above_row1 - row_height(1) / 2
    bottom_of_clusters = row_y[1] - row_height(1) / 2 - BLOCK_PAD
    # wider pictures get a taller fan, so that edges to the shared states stay distinguishable
    fan = min(max(FAN_GAP[0], 0.12 * blocks_width), FAN_GAP[1])
    row_y[2] = bottom_of_clusters - fan - row_height(2) / 2
    if not block_spans:
        row_y[2] = -title_h - row_height(2) / 2
    row_y[3] = row_y[2] - row_height(2) / 2 - 0.55 - row_height(3) / 2
    bottom = row_y[3] - row_height(3) / 2 if rows[3] else row_y[2] - row_height(2) / 2

    centres = {node.id: (x_of[node.id], row_y[layer_of(node)]) for node in spec.nodes}
    clusters = {
        sdc: (x0, bottom_of_clusters, x1, top_of_clusters) for sdc, (x0, x1) in block_spans.items()
    }

    # Legend band: wrap the entries to the picture's width.
    kinds = _legend_kinds(spec)
    entry_w = max((measure(_KIND_NAMES[k], 9.0)[0] + 0.55 for k in kinds), default=1.0)
    xs0 = [centres[i][0] - sizes[i][0] / 2 for i in centres] + [c[0] for c in clusters.values()]
    xs1 = [centres[i][0] + sizes[i][0] / 2 for i in centres] + [c[2] for c in clusters.values()]
    x_min, x_max = min(xs0, default=0.0), max(xs1, default=1.0)
    width = max(x_max - x_min, measure(spec.title, TITLE_SIZE)[0], 2.5) + 2 * MARGIN
    columns = max(1, min(len(kinds), int(width // entry_w)))
    legend_rows = -(-len(kinds) // columns) if kinds else 0
    legend_h = 0.25 * legend_rows + 0.25
    height = -bottom + legend_h + MARGIN
    dx = MARGIN - x_min + (width - 2 * MARGIN - (x_max - x_min)) / 2
    dy = height
    centres = {i: (x + dx, y + dy) for i, (x, y) in centres.items()}
    clusters = {k: (a + dx, b + dy, c + dx, d + dy) for k, (a, b, c, d) in clusters.items()}
    return Layout(width, height, centres, sizes, clusters, legend_h, columns)


def _legend_kinds(spec: GraphSpec) -> list[str]:
    present = {node.kind for node in spec.nodes}
    return [k for k in FACTOR_KINDS if k in present] + [k for k in VARIABLE_KINDS if k in present]


def draw_matplotlib(
    spec: GraphSpec, out_path: str | Path, *, fmt: str | None = None, dpi: int = 150
) -> None:
    """Draw a spec to ``out_path`` as ``fmt`` ("svg" or "png"; default: from the suffix).

    The caller makes the write atomic (see :func:`factorgraph_nl.render.factor_graph.render`).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from factorgraph_nl.graph.spec import SpecEdge, SpecNode
    >>> spec = GraphSpec("Go.", [SpecNode("r", "variable", "state", "r_{1:T}"),
    ...                          SpecNode("verb[0]", "factor", "verb", "go", sdc=0)],
    ...                  [SpecEdge("verb[0]", "r")])
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "g.png"
    >>> draw_matplotlib(spec, out)
    >>> out.read_bytes()[:4] == b"\\x89PNG"
    True
    """
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Ellipse, FancyBboxPatch, Patch

    spec.validate()
    placed = layout(spec)
    nodes = {node.id: node for node in spec.nodes}
    figure = Figure(figsize=(placed.width, placed.height), dpi=dpi)
    axes = figure.add_axes((0, 0, 1, 1))
    axes.set_xlim(0, placed.width)
    axes.set_ylim(0, placed.height)
    axes.set_axis_off()

    if spec.title:
        title_style = {"ha": "center", "va": "top", "fontweight": "bold", "parse_math": False}
        axes.text(
            placed.width / 2, placed.height - 0.22, spec.title, fontsize=TITLE_SIZE, **title_style
        )
    for sdc, (x0, y0, x1, y1) in placed.clusters.items():
        frame = {"boxstyle": "round,pad=0,rounding_size=0.12", "lw": 1.0, "zorder": 0}
        axes.add_patch(
            FancyBboxPatch(
                (x0, y0), x1 - x0, y1 - y0, facecolor=CLUSTER_FILL, edgecolor=CLUSTER_EDGE, **frame
            )
        )
        _text(
            axes,
            x0 + BLOCK_PAD,
            y1 - 0.08,
            sdc_title(spec, sdc),
            ha="left",
            va="top",
            fontsize=CLUSTER_SIZE,
            color="#333333",
            fontstyle="italic",
        )
    for edge in spec.edges:
        (xa, ya), (xb, yb) = placed.centres[edge.factor], placed.centres[edge.variable]
        colour = FACTOR_EDGE_COLOURS[nodes[edge.factor].kind]
        axes.add_line(Line2D([xa, xb], [ya, yb], color=colour, lw=1.2, alpha=0.75, zorder=1))
    for node in spec.nodes:
        (x, y), (w, h) = placed.centres[node.id], placed.sizes[node.id]
        if node.is_factor:
            colours = {
                "facecolor": FACTOR_COLOURS[node.kind],
                "edgecolor": FACTOR_EDGE_COLOURS[node.kind],
            }
            axes.add_patch(
                FancyBboxPatch(
                    (x - w / 2, y - h / 2),
                    w,
                    h,
                    zorder=2,
                    lw=1.4,
                    boxstyle="round,pad=0,rounding_size=0.03",
                    **colours,
                )
            )
        else:
            colours = {"facecolor": VARIABLE_COLOURS[node.kind], "edgecolor": VARIABLE_EDGE_COLOUR}
            axes.add_patch(Ellipse((x, y), w, h, zorder=2, lw=1.4, **colours))
        label_style = {"ha": "center", "fontsize": LABEL_SIZE, "fontweight": "bold", "zorder": 3}
        if node.symbol:
            _text(axes, x, y + 0.015, display_label(node), va="bottom", **label_style)
            _text(
                axes,
                x,
                y - 0.015,
                node.symbol,
                ha="center",
                va="top",
                fontsize=SYMBOL_SIZE,
                color="#333333",
                zorder=3,
            )
        else:
            _text(axes, x, y, display_label(node), va="center", **label_style)

    handles = []
    for kind in _legend_kinds(spec):
        name = mathtext(_KIND_NAMES[kind])
        if kind in FACTOR_COLOURS:
            handles.append(
                Patch(
                    facecolor=FACTOR_COLOURS[kind], edgecolor=FACTOR_EDGE_COLOURS[kind], label=name
                )
            )
        else:
            handles.append(
                Line2D(
                    [],
                    [],
                    marker="o",
                    linestyle="",
                    markersize=11,
                    markerfacecolor=VARIABLE_COLOURS[kind],
                    markeredgecolor=VARIABLE_EDGE_COLOUR,
                    label=name,
                )
            )
    if handles:
        figure.legend(
            handles=handles,
            loc="lower center",
            ncol=placed.legend_columns,
            frameon=False,
            fontsize=9,
            bbox_to_anchor=(0.5, 0.1 / placed.height),
            handlelength=1.6,
            columnspacing=1.2,
        )

    fmt = fmt or Path(out_path).suffix.lower().lstrip(".")
    if fmt not in ("svg", "png"):
        raise ValueError(f"matplotlib renderer draws svg or png, not {fmt!r}")
    rc = {"svg.hashsalt": "factorgraph_nl", "svg.fonttype": "path"}
    metadata = {"Date": None} if fmt == "svg" else {"Software": None}
    with matplotlib.rc_context(rc):
        figure.savefig(out_path, format=fmt, dpi=dpi, metadata=metadata)
