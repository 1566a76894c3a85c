"""Pictures of a run: the map around the action, who went where, and why a run failed.

:func:`draw_run` writes a PNG (or SVG/PDF): the robot's path coloured by time (viridis,
with a colour bar below the map) and drawn under everyone else's, each person's path in a
colour of their own with their name at its start and end, a marker with the SDC's words
where the planner finished each SDC, the landmark places outlined, a title with the command
and the judge's verdict and, when the run was not obeyed, a red cross where and when the
judge's rule broke, with the rule's words. Labels never cover one another or a marker.
:func:`animate_run` writes the same scene as a GIF (matplotlib's Pillow writer), the
robot and people moving with their recent trails.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.fileio.outputs import atomic_output
from factorgraph_nl.render.labels import LabelPlacer

__all__ = [
    "PERSON_COLOURS",
    "RUN_FORMATS",
    "animate_run",
    "check_run_format",
    "draw_run",
    "person_colour",
]

#: Output suffixes ``fgnl run --out`` accepts.
RUN_FORMATS = (".png", ".svg", ".pdf", ".gif")
_MARGIN = 3.0  # metres around the action


def check_run_format(out_path: str | Path) -> str:
    """The suffix (without the dot) of a run picture; FgnlError listing the valid ones.

    Examples
    --------
    >>> check_run_format("run.GIF")
    'gif'
    >>> check_run_format("run.jpg")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: unknown picture format '.jpg'; valid choices: ...
    """
    suffix = Path(out_path).suffix.lower()
    if suffix not in RUN_FORMATS:
        raise FgnlError(
            "unknown picture format",
            value=suffix or str(out_path),
            choices=list(RUN_FORMATS),
            fix="end the file name with .png, .svg, .pdf or .gif",
        )
    return suffix[1:]


def _landmark_places(world: Any, trace: Any) -> list[Any]:
    names = {g.name for g in trace.groundings if g.kind == "place"}
    return [p for p in world.places.places if p.name in names]


def _crop(world: Any, trace: Any, places: Sequence[Any]) -> tuple[float, float, float, float]:
    points = [trace.robot_xy()]
    points += [xy[~np.isnan(xy[:, 0])] for xy in trace.people_xy().values()]
    points += [np.asarray(p.polygon) for p in places]
    allxy = np.vstack([p for p in points if len(p)])
    lo, hi = allxy.min(axis=0) - _MARGIN, allxy.max(axis=0) + _MARGIN
    xmin, xmax, ymin, ymax = world.map.extent()
    side = max(hi - lo)  # square-ish views read better than slivers
    centre = (lo + hi) / 2
    half = np.maximum((hi - lo) / 2, side / 3)
    lo, hi = centre - half, centre + half
    return (max(lo[0], xmin), min(hi[0], xmax), max(lo[1], ymin), min(hi[1], ymax))


def _background(ax: Any, world: Any) -> None:
    from factorgraph_nl.render.map_picture import draw_occupancy

    draw_occupancy(ax, world.map)


def _outline_places(ax: Any, places: Sequence[Any]) -> list[Any]:
    from matplotlib.patches import Polygon

    names = []
    for place in places:
        ax.add_patch(
            Polygon(place.polygon, closed=True, fill=False, ec="#2ca02c", lw=2.0, ls="--", zorder=2)
        )
        # the name goes inside the top edge, away from the paths and switch notes
        polygon = np.asarray(place.polygon, dtype=float)
        cx, top = float(np.asarray(place.centroid, dtype=float)[0]), float(polygon[:, 1].max())
        text = ax.text(
            cx,
            top - 0.15,
            place.name,
            ha="center",
            va="top",
            fontsize=9,
            color="#1a6e1a",
            weight="bold",
            zorder=6,
            bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "none", "alpha": 0.7},
        )
        names.append(text)
    return names


def _coloured_path(ax: Any, xy: np.ndarray, t: np.ndarray, cmap: str, vmax: float, width: float):
    from matplotlib.collections import LineCollection

    keep = ~np.isnan(xy[:, 0])
    xy, t = xy[keep], t[keep]
    if len(xy) < 2:
        return None
    segments = np.stack([xy[:-1], xy[1:]], axis=1)
    # under the people's paths, and see-through, so a person walking with the robot shows
    lines = LineCollection(segments, cmap=cmap, linewidths=width, zorder=3, alpha=0.85)
    lines.set_capstyle("round")  # wide butt-capped segments leave spikes at sharp turns
    lines.set_joinstyle("round")
    lines.set_array(t[:-1])
    lines.set_clim(0.0, max(vmax, 1e-6))
    ax.add_collection(lines)
    return lines


#: One colour per person, in the order of the trace (none of them in viridis, the robot's).
PERSON_COLOURS = ("#d95f02", "#e7298a", "#a6761d", "#1f78b4", "#e31a1c", "#6a3d9a", "#b15928")
_FAILED = "#c00000"


def person_colour(index: int) -> str:
    """The colour of the ``index``-th person of a run picture (cycles after seven).

    Examples
    --------
    >>> person_colour(0), person_colour(7) == person_colour(0)
    ('#d95f02', True)
    """
    return PERSON_COLOURS[index % len(PERSON_COLOURS)]


def _mark_unseen(ax: Any, trace: Any) -> Any:
    """Grey dots where the robot's perception did not see a person (traces with ``seen``);
    the legend's handle, or None when the trace records no perception."""
    if not any(step.seen is not None for step in trace.steps):
        return None
    found = False
    for name, xy in trace.people_xy().items():
        unseen = np.array([s.seen is not None and name not in s.seen for s in trace.steps])
        points = xy[unseen & ~np.isnan(xy[:, 0])]
        if len(points):
            ax.plot(points[:, 0], points[:, 1], ".", ms=2.5, color="0.3", zorder=4.5)
            found = True
    if not found:
        return None
    from matplotlib.lines import Line2D

    return Line2D([], [], ls="", marker=".", ms=6, color="0.3", label="not seen by the robot")


def _title(trace: Any, verdict: Any) -> str:
    from factorgraph_nl.sim.report import STOP_WORDS

    command = trace.command if len(trace.command) <= 70 else trace.command[:67] + "..."
    stopped = STOP_WORDS.get(trace.status, trace.status)
    if verdict is None:
        return f"{command}\n{stopped} after {trace.steps[-1].t:.0f} s (not judged)"
    word = "obeyed" if verdict.ok else ("not judged" if verdict.ok is None else "NOT OBEYED")
    return f"{command}\n{word}: {stopped} after {trace.steps[-1].t:.0f} s"


def _sdc_words(sdc: Any) -> str:
    words = [sdc.get(key) for key in ("verb", "relation", "landmark")]
    return " ".join(w for w in words if w) or "(clause)"


def _wrap(text: str, width: int = 44) -> str:
    import textwrap

    return "\n".join(textwrap.wrap(text, width)) or text


def draw_run(
    trace: Any,
    world: Any,
    out_path: str | Path,
    *,
    switches: Sequence[Any] = (),
    verdict: Any = None,
) -> None:
    """Draw a run (a :class:`~factorgraph_nl.sim.trace.Trace`) over its map; GIF animates.

    The robot's path is coloured by time (viridis, colour bar below), each person has one
    colour and a name label at their start and end, a diamond marks where the planner
    finished each SDC, and, when the judge says "not obeyed", a red cross marks where and
    when its rule broke, with the rule's words. Labels are placed so that they do not
    overlap one another or the markers, inside the map; the legend sits below it.
    ``switches`` are the controller's :class:`~factorgraph_nl.control.controller.Switch` records.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from factorgraph_nl.testing import corridor_world
    >>> from factorgraph_nl.sim.trace import Trace, TraceStep
    >>> steps = tuple(TraceStep(float(i), (2.0 + i, 1.0), {"bob": (9.0 - i, 1.0)})
    ...               for i in range(5))
    >>> trace = Trace("Meet bob.", (), "corridor", 1.0, "completed", steps)
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "run.png"
    >>> draw_run(trace, corridor_world(), out)
    >>> out.read_bytes()[1:4]
    b'PNG'
    """
    fmt = check_run_format(out_path)
    if fmt == "gif":
        animate_run(trace, world, out_path, switches=switches, verdict=verdict)
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import patheffects
    from matplotlib.lines import Line2D
    from matplotlib.transforms import offset_copy

    from factorgraph_nl.sim.report import clause_span, failure_points, sdc_label

    places = _landmark_places(world, trace)
    xmin, xmax, ymin, ymax = _crop(world, trace, places)
    aspect = (ymax - ymin) / max(xmax - xmin, 1e-6)
    fig, ax = plt.subplots(figsize=(9.0, float(np.clip(7.5 * aspect + 2.2, 5.5, 12.0))))
    try:
        _background(ax, world)
        place_names = _outline_places(ax, places)
        ax.set_xlim(xmin, xmax)
        ax.set_ylim(ymin, ymax)
        ax.set_aspect("equal")
        t = trace.times()
        end = float(t[-1]) if len(t) else 1.0
        robot = trace.robot_xy()
        lines = _coloured_path(ax, robot, t, "viridis", end, 6.0)  # wide, under the people
        # the colour bar takes its space before any label is placed against the axes
        legend_anchor = ax
        if lines is not None:
            bar = fig.colorbar(
                lines,
                ax=ax,
                orientation="horizontal",
                fraction=0.035,
                pad=36.0 / (72.0 * 0.8 * fig.get_figheight()),  # about 36 pt below the axis
                aspect=50,
            )
            bar.set_label("robot's time along its path (s)", fontsize=8)
            bar.ax.tick_params(labelsize=7)
            legend_anchor = bar.ax
        halo = [patheffects.withStroke(linewidth=4.0, foreground="white")]
        handles: list[Any] = [
            Line2D([], [], color="#21918c", lw=6, alpha=0.85, label="robot path (colour: time)"),
            Line2D(
                [],
                [],
                ls="",
                marker="o",
                ms=9,
                mfc="white",
                mec="#440154",
                mew=2,
                label="robot start",
            ),
            Line2D([], [], ls="", marker="*", ms=14, mfc="#fde725", mec="black", label="robot end"),
        ]
        ax.plot(*robot[0], "o", ms=9, mfc="white", mec="#440154", mew=2, zorder=6)
        ax.plot(*robot[-1], "*", ms=15, mfc="#fde725", mec="black", zorder=8)
        fig.canvas.draw()  # the label placer measures text in display coordinates
        placer = LabelPlacer(fig, ax)
        placer.block(robot[0])
        placer.block(robot[-1])
        for text in place_names:
            placer.taken.append(text.get_window_extent(placer.renderer))
        people = []
        for index, (name, xy) in enumerate(trace.people_xy().items()):
            colour = person_colour(index)
            seen = xy[~np.isnan(xy[:, 0])]
            if not len(seen):
                continue
            ax.plot(seen[:, 0], seen[:, 1], "-", color=colour, lw=2.0, zorder=4, path_effects=halo)
            ax.plot(*seen[0], "o", ms=7, mfc="white", mec=colour, mew=2, zorder=5)
            ax.plot(*seen[-1], "s", ms=7, mfc=colour, mec="black", zorder=5)
            placer.block(seen[0])
            placer.block(seen[-1])
            people.append((name, seen, colour))
            handles.append(
                Line2D(
                    [],
                    [],
                    color=colour,
                    lw=2,
                    marker="s",
                    ms=6,
                    mfc=colour,
                    mec="black",
                    label=f"{name} (o start, \u25a0 end)",
                )
            )
        unseen = _mark_unseen(ax, trace)
        if unseen is not None:
            handles.append(unseen)
        for index, switch in enumerate(switches):
            ax.plot(*switch.xy, "D", ms=8, mfc="#ffffff", mec="#444444", mew=1.5, zorder=7)
            placer.block(switch.xy)
            if index == 0:
                handles.append(
                    Line2D(
                        [],
                        [],
                        ls="",
                        marker="D",
                        ms=7,
                        mfc="white",
                        mec="#444444",
                        label="planner finished an SDC",
                    )
                )
        failures = failure_points(verdict, t)
        for step, _ in failures:
            ax.plot(*robot[step], "X", ms=16, mfc=_FAILED, mec="white", mew=1.5, zorder=8)
            placer.block(robot[step], 12)
        if failures:
            handles.append(
                Line2D(
                    [],
                    [],
                    ls="",
                    marker="X",
                    ms=12,
                    mfc=_FAILED,
                    mec="white",
                    label="where the judge's rule broke",
                )
            )
        # labels last, so that each avoids every marker
        for name, seen, colour in people:
            style = {"fontsize": 8, "weight": "bold", "path_effects": halo}
            placer.place(f"{name} start", seen[0], colour=colour, **style)
            placer.place(name, seen[-1], colour=colour, **style)
        for switch in switches:
            k = int(switch.sdc)
            words = _sdc_words(trace.sdcs[k]) if k < len(trace.sdcs) else ""
            label = sdc_label(clause_span(trace.sdcs, k))
            placer.place(
                f"{switch.t:.0f} s: {sdc_label([k])} '{words}' finished ({switch.reason})"
                if label == sdc_label([k])
                else f"{switch.t:.0f} s: {sdc_label([k])} '{words}' ({label}) finished"
                f" ({switch.reason})",
                switch.xy,
                colour="#333333",
                line=True,
                fontsize=7.5,
                bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "#888888", "alpha": 0.9},
            )
        for step, words in failures:
            placer.place(
                _wrap(f"t={t[step]:.0f} s: not obeyed: {words}"),
                robot[step],
                colour=_FAILED,
                line=True,
                fontsize=8,
                bbox={"boxstyle": "round,pad=0.3", "fc": "#fff0f0", "ec": _FAILED},
                multialignment="left",
            )
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(
            _title(trace, verdict),
            fontsize=10,
            color=_FAILED if verdict is not None and verdict.ok is False else "black",
        )
        fig.canvas.draw()
        below = legend_anchor.get_tightbbox(placer.renderer).transformed(fig.transFigure.inverted())
        fig.legend(
            handles=handles,
            loc="upper center",
            ncol=3,
            fontsize=8,
            frameon=False,
            bbox_to_anchor=(0.5, below.y0),
            bbox_transform=offset_copy(fig.transFigure, fig=fig, y=-4, units="points"),
        )
        with atomic_output(out_path) as tmp:
            fig.savefig(tmp, format=fmt, dpi=110, bbox_inches="tight")
    finally:
        plt.close(fig)


def animate_run(
    trace: Any,
    world: Any,
    out_path: str | Path,
    *,
    switches: Sequence[Any] = (),
    verdict: Any = None,
    frames: int = 60,
    fps: int = 8,
) -> None:
    """A GIF of the run: robot and people moving with trails, the active clause in the title.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from factorgraph_nl.testing import corridor_world
    >>> from factorgraph_nl.sim.trace import Trace, TraceStep
    >>> steps = tuple(TraceStep(float(i), (2.0 + i, 1.0), {}) for i in range(4))
    >>> trace = Trace("Go.", (), "corridor", 1.0, "completed", steps)
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "run.gif"
    >>> animate_run(trace, corridor_world(), out, frames=3)
    >>> out.read_bytes()[:3]
    b'GIF'
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    places = _landmark_places(world, trace)
    xmin, xmax, ymin, ymax = _crop(world, trace, places)
    aspect = (ymax - ymin) / max(xmax - xmin, 1e-6)
    fig, ax = plt.subplots(figsize=(6.0, float(np.clip(5.0 * aspect + 0.8, 3.5, 8.0))))
    try:
        _background(ax, world)
        _outline_places(ax, places)
        ax.set_xlim(xmin, xmax)
        ax.set_ylim(ymin, ymax)
        ax.set_aspect("equal")
        robot = trace.robot_xy()
        people = trace.people_xy()
        (robot_trail,) = ax.plot([], [], "-", color="#31688e", lw=2, zorder=4)
        (robot_dot,) = ax.plot([], [], "o", ms=10, mfc="#fde725", mec="black", zorder=6)
        from matplotlib import patheffects

        halo = [patheffects.withStroke(linewidth=2.5, foreground="white")]
        person_art = {
            name: (
                ax.plot([], [], "-", color=person_colour(k), lw=1.5, zorder=4)[0],
                ax.plot([], [], "o", ms=8, mfc=person_colour(k), mec="black", zorder=6)[0],
                ax.text(
                    0,
                    0,
                    name,
                    fontsize=7,
                    color=person_colour(k),
                    weight="bold",
                    zorder=7,
                    path_effects=halo,
                ),
            )
            for k, name in enumerate(people)
        }
        title = ax.set_title("", fontsize=9)
        steps = len(trace.steps)
        picks = np.unique(np.linspace(0, steps - 1, max(2, min(frames, steps))).round().astype(int))
        head = _title(trace, verdict).splitlines()[0]

        def draw(i: int) -> list:
            robot_trail.set_data(robot[: i + 1, 0], robot[: i + 1, 1])
            robot_dot.set_data([robot[i, 0]], [robot[i, 1]])
            for name, (trail, dot, label) in person_art.items():
                xy = people[name][: i + 1]
                trail.set_data(xy[:, 0], xy[:, 1])
                last = xy[-1]
                if np.isnan(last[0]):
                    dot.set_data([], [])
                    label.set_visible(False)
                else:
                    dot.set_data([last[0]], [last[1]])
                    label.set_position((last[0] + 0.4, last[1] + 0.4))
                    label.set_visible(True)
            step = trace.steps[i]
            active = step.active_sdc
            words = _sdc_words(trace.sdcs[active]) if active < len(trace.sdcs) else ""
            title.set_text(f"{head}\nt = {step.t:.0f} s, SDC {active + 1}: {words}")
            return [robot_trail, robot_dot, title]

        animation = FuncAnimation(fig, draw, frames=picks, blit=False)
        with atomic_output(out_path) as tmp:
            animation.save(str(tmp), writer=PillowWriter(fps=fps), dpi=70)
    finally:
        plt.close(fig)
