"""The map picture: occupancy grid, roadmap (the paper's Fig. 4), places and objects."""

from __future__ import annotations

import math
import textwrap
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.fileio.outputs import atomic_output

if TYPE_CHECKING:
    from factorgraph_nl.world import World

__all__ = ["FORMATS", "check_format", "draw_world", "occupancy_image"]

FORMATS = (".pdf", ".png", ".svg")
_DPI = 150
_PLACE_COLOURS = (
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
    "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f",
)  # fmt: skip


# where an object's label may go, in points from the marker: above, below, right, left, ...
_OBJECT_LABEL_OFFSETS = (
    ((0, 4), "center", "bottom"),
    ((0, -4), "center", "top"),
    ((4, 0), "left", "center"),
    ((-4, 0), "right", "center"),
    ((4, 4), "left", "bottom"),
    ((-4, -4), "right", "top"),
    ((4, -4), "left", "top"),
    ((-4, 4), "right", "bottom"),
)


def occupancy_image(grid: np.ndarray) -> np.ndarray:
    """Grey levels for a grid: FREE white (1), OCCUPIED black (0), UNKNOWN grey (0.65).

    In-between values (scale mode, 1..99) shade linearly from white to black.

    Examples
    --------
    >>> occupancy_image(np.array([[0, 100, -1, 50]], dtype=np.int8)).tolist()
    [[1.0, 0.0, 0.65, 0.5]]
    """
    values = np.asarray(grid).astype(np.float64)
    image = 1.0 - np.clip(values, 0, 100) / 100.0
    return np.where(values < 0, 0.65, image)


def draw_occupancy(ax, occupancy_map) -> None:  # type: ignore[no-untyped-def]
    """Draw the grid on matplotlib axes in map coordinates (metres), honouring ``yaw``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> fig, ax = plt.subplots()
    >>> draw_occupancy(ax, OccupancyMap.from_array(np.zeros((2, 3), np.int8), resolution=0.5))
    >>> ax.images[0].get_extent()
    [0.0, 1.5, 0.0, 1.0]
    >>> plt.close(fig)
    """
    from matplotlib.transforms import Affine2D

    rows, cols = occupancy_map.shape
    res = occupancy_map.resolution
    ox, oy, yaw = occupancy_map.origin
    image = ax.imshow(
        occupancy_image(occupancy_map.grid),
        cmap="gray",
        vmin=0.0,
        vmax=1.0,
        origin="lower",
        interpolation="nearest",
        extent=(ox, ox + cols * res, oy, oy + rows * res),
        zorder=0,
    )
    if yaw:
        image.set_transform(Affine2D().rotate_around(ox, oy, yaw) + ax.transData)


def check_format(out_path: str | Path) -> str:
    """The picture format named by the file's suffix; FgnlError listing the valid ones.

    Examples
    --------
    >>> check_format("map.PNG")
    'png'
    """
    suffix = Path(out_path).suffix.lower()
    if suffix not in FORMATS:
        raise FgnlError(
            "unknown picture format",
            value=suffix or str(out_path),
            choices=FORMATS,
            fix="end the output file name with .png, .svg or .pdf",
        )
    return suffix[1:]


def _label_point(place) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Where to write a place's name: its centroid, or the inside point farthest from the edge."""
    if bool(place.contains(place.centroid)):
        return np.asarray(place.centroid)
    low, high = place.polygon.min(axis=0), place.polygon.max(axis=0)
    xs, ys = np.meshgrid(np.linspace(low[0], high[0], 25), np.linspace(low[1], high[1], 25))
    points = np.stack([xs.ravel(), ys.ravel()], axis=1)
    points = points[place.contains(points)]
    if not len(points):
        return np.asarray(place.centroid)
    edge = np.roll(place.polygon, -1, axis=0) - place.polygon
    rel = points[:, None, :] - place.polygon
    t = np.clip(np.sum(rel * edge, -1) / np.sum(edge * edge, -1), 0, 1)
    gap = np.linalg.norm(rel - t[..., None] * edge, axis=-1).min(axis=1)
    return points[int(np.argmax(gap))]


def _place_labels(renderer, texts: list, candidates: list) -> None:  # type: ignore[no-untyped-def]
    """Greedy de-overlap: give each label the first offset that clashes with no earlier label."""
    taken: list = []
    for text, offsets in zip(texts, candidates, strict=True):
        for offset, ha, va in [*offsets, offsets[0]]:  # nothing fits: fall back to the first
            text.xyann = offset  # in points from the labelled point
            text.set_ha(ha)
            text.set_va(va)
            box = text.get_window_extent(renderer)
            if not any(box.overlaps(other) for other in taken):
                break
        taken.append(box)


def draw_world(world: World, out_path: str | Path) -> None:
    """Draw the map, its roadmap (pathlets, junctions, end points), places and objects.

    The format follows the suffix (.png, .svg, .pdf); the file is written atomically.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from factorgraph_nl.world import World
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> from factorgraph_nl.world.places import Places
    >>> from factorgraph_nl.world.roadmap import build_roadmap
    >>> from factorgraph_nl.world.visibility import Visibility
    >>> grid = np.full((12, 40), 100, dtype=np.int8); grid[1:11, 1:39] = 0
    >>> hall = OccupancyMap.from_array(grid, resolution=0.1, name="hall")
    >>> world = World("hall", hall, build_roadmap(hall), Places.empty(), Visibility(hall))
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "hall.png"
    >>> draw_world(world, out)
    >>> out.read_bytes()[1:4]
    b'PNG'
    >>> draw_world(world, "map.gif")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: unknown picture format '.gif'; valid choices: ...
    """
    fmt = check_format(out_path)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Polygon

    occupancy_map, roadmap, places = world.map, world.roadmap, world.places
    xmin, xmax, ymin, ymax = occupancy_map.extent()
    width, height = xmax - xmin, ymax - ymin
    fig_h = float(np.clip(10.0 * height / width + 0.6, 5.0, 11.0))
    fig, ax = plt.subplots(figsize=(10.0, fig_h))
    try:
        draw_occupancy(ax, occupancy_map)

        colours = plt.get_cmap("tab20").colors
        for pathlet in roadmap.pathlets:
            line = pathlet.polyline
            ax.plot(line[:, 0], line[:, 1], color=colours[pathlet.id % 20], lw=1.3, zorder=3)
        kinds = dict(roadmap.graph.nodes(data="kind"))
        xy = {node: roadmap.node_xy(node) for node in roadmap.graph.nodes}
        junctions = np.array([xy[n] for n, k in kinds.items() if k == "junction"]).reshape(-1, 2)
        ends = np.array([xy[n] for n, k in kinds.items() if k != "junction"]).reshape(-1, 2)
        ax.scatter(*junctions.T, s=14, c="#d62728", edgecolors="black", lw=0.4, zorder=4)
        ax.scatter(*ends.T, s=14, marker="s", c="#1f77b4", edgecolors="black", lw=0.4, zorder=4)

        label_texts, label_offsets = [], []
        for index, place in enumerate(places.places):
            colour = _PLACE_COLOURS[index % len(_PLACE_COLOURS)]
            patch = Polygon(place.polygon, closed=True, facecolor=colour, alpha=0.2, zorder=1)
            ax.add_patch(patch)
            edge = Polygon(place.polygon, closed=True, fill=False, edgecolor=colour, lw=1.0)
            edge.set_zorder(2)
            ax.add_patch(edge)
            anchor = _label_point(place)
            text = ax.annotate(
                place.name,
                xy=tuple(anchor),
                xytext=(0, 0),
                textcoords="offset points",
                fontsize=6.5,
                fontweight="bold",
                color="black",
                ha="center",
                va="center",
                zorder=6,
                bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": colour, "alpha": 0.8},
            )
            label_texts.append(text)
            shifts = [(0, 0), (0, 9), (0, -9), (0, 17), (0, -17)]
            label_offsets.append([(shift, "center", "center") for shift in shifts])
        if places.objects:
            points = np.array([thing.xy for thing in places.objects])
            ax.scatter(
                *points.T, s=16, marker="D", c="#2ca02c", edgecolors="black", lw=0.4, zorder=5
            )
        for thing in places.objects:
            text = ax.annotate(
                thing.class_name,
                xy=tuple(thing.xy),
                xytext=(0, 4),
                textcoords="offset points",
                fontsize=5.5,
                color="#145214",
                zorder=6,
            )
            label_texts.append(text)
            label_offsets.append(_OBJECT_LABEL_OFFSETS)

        ax.set_xlim(xmin, xmax)
        ax.set_ylim(ymin, ymax)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)", fontsize=8)
        ax.set_ylabel("y (m)", fontsize=8)
        ax.tick_params(labelsize=7)
        step = _tick_step(max(width, height))
        ax.set_xticks(np.arange(math.ceil(xmin / step) * step, xmax + 1e-9, step))
        ax.set_yticks(np.arange(math.ceil(ymin / step) * step, ymax + 1e-9, step))
        # The summary can carry roadmap warnings: one line each, wrapped to the figure.
        lines = [
            f"{world.name}: {part}" if i == 0 else part
            for i, part in enumerate(world.summary().split(": ", 1)[1].split("; ", 1))
        ]
        ax.set_title("\n".join(textwrap.fill(line, 130) for line in lines), fontsize=9)
        legend = [
            Line2D([], [], color=colours[0], lw=1.3, label=f"pathlet ({len(roadmap.pathlets)})"),
            Line2D([], [], ls="", marker="o", ms=4, mfc="#d62728", mec="black", mew=0.4,
                   label=f"junction ({len(junctions)})"),
            Line2D([], [], ls="", marker="s", ms=4, mfc="#1f77b4", mec="black", mew=0.4,
                   label=f"end point ({len(ends)})"),
        ]  # fmt: skip
        if places.places:
            legend.append(Patch(fc="#1f77b4", alpha=0.3, label=f"place ({len(places.places)})"))
        if places.objects:
            legend.append(
                Line2D([], [], ls="", marker="D", ms=4, mfc="#2ca02c", mec="black", mew=0.4,
                       label=f"object ({len(places.objects)})")
            )  # fmt: skip
        ax.legend(handles=legend, loc="upper right", fontsize=6.5, framealpha=0.85)
        fig.tight_layout()
        _place_labels(fig.canvas.get_renderer(), label_texts, label_offsets)
        with atomic_output(out_path) as tmp:
            fig.savefig(tmp, format=fmt, dpi=_DPI)
    finally:
        plt.close(fig)


def _tick_step(span: float) -> float:
    """A round tick spacing giving about 6-12 ticks."""
    for step in (1, 2, 5, 10, 20, 50, 100, 200, 500):
        if span / step <= 12:
            return float(step)
    return 1000.0
