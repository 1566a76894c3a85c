"""Pictures of a run: the map around the action, the paths coloured by time, the switches.

:func:`draw_run` writes a PNG (or SVG/PDF): the robot's path coloured by time (viridis,
with a colour bar), each person's path in a second colour map (oranges), start and end
markers, a marker with the clause's words where the controller switched clauses, the
landmark places outlined, and a title with the command and the judge's verdict.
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

__all__ = ["RUN_FORMATS", "animate_run", "check_run_format", "draw_run"]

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


def _outline_places(ax: Any, places: Sequence[Any]) -> None:
    from matplotlib.patches import Polygon

    for place in places:
        ax.add_patch(
            Polygon(place.polygon, closed=True, fill=False, ec="#2ca02c", lw=2.0, ls="--", zorder=2)
        )
        # the name goes inside the top edge, away from the paths and switch notes
        polygon = np.asarray(place.polygon, dtype=float)
        cx, top = float(np.asarray(place.centroid, dtype=float)[0]), float(polygon[:, 1].max())
        ax.text(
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


def _coloured_path(ax: Any, xy: np.ndarray, t: np.ndarray, cmap: str, vmax: float, width: float):
    from matplotlib.collections import LineCollection

    keep = ~np.isnan(xy[:, 0])
    xy, t = xy[keep], t[keep]
    if len(xy) < 2:
        return None
    segments = np.stack([xy[:-1], xy[1:]], axis=1)
    lines = LineCollection(segments, cmap=cmap, linewidths=width, zorder=4)
    lines.set_array(t[:-1])
    lines.set_clim(0.0, max(vmax, 1e-6))
    ax.add_collection(lines)
    return lines


def _title(trace: Any, verdict: Any) -> str:
    status = trace.status
    if verdict is not None:
        status += ", " + ("obeyed" if verdict.ok else "not obeyed")
    command = trace.command if len(trace.command) <= 70 else trace.command[:67] + "..."
    return f"{command}\n{status} after {trace.steps[-1].t:.0f} s"


def _sdc_words(sdc: Any) -> str:
    words = [sdc.get(key) for key in ("verb", "relation", "landmark")]
    return " ".join(w for w in words if w) or "(clause)"


def draw_run(
    trace: Any,
    world: Any,
    out_path: str | Path,
    *,
    switches: Sequence[Any] = (),
    verdict: Any = None,
) -> None:
    """Draw a run (a :class:`~factorgraph_nl.sim.trace.Trace`) over its map; GIF animates.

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

    places = _landmark_places(world, trace)
    xmin, xmax, ymin, ymax = _crop(world, trace, places)
    aspect = (ymax - ymin) / max(xmax - xmin, 1e-6)
    fig, ax = plt.subplots(figsize=(9.0, float(np.clip(7.5 * aspect + 1.2, 4.5, 11.0))))
    try:
        _background(ax, world)
        _outline_places(ax, places)
        t = trace.times()
        end = float(t[-1]) if len(t) else 1.0
        robot = trace.robot_xy()
        for index_of_person, (name, xy) in enumerate(trace.people_xy().items()):
            people_lines = _coloured_path(ax, xy, t, "Oranges", end, 2.0)
            seen = xy[~np.isnan(xy[:, 0])]
            if len(seen):
                first = index_of_person == 0
                ax.plot(
                    *seen[0],
                    "o",
                    ms=7,
                    mfc="#fdd0a2",
                    mec="#a63603",
                    zorder=5,
                    label="person start" if first else None,
                )
                ax.plot(
                    *seen[-1],
                    "s",
                    ms=7,
                    mfc="#a63603",
                    mec="black",
                    zorder=5,
                    label="person end" if first else None,
                )
                ax.annotate(
                    name,
                    seen[-1],
                    xytext=(6, -10),
                    textcoords="offset points",
                    fontsize=8,
                    color="#a63603",
                    zorder=7,
                )
            del people_lines
        lines = _coloured_path(ax, robot, t, "viridis", end, 3.0)
        ax.plot(
            *robot[0], "o", ms=9, mfc="white", mec="#440154", mew=2, zorder=6, label="robot start"
        )
        ax.plot(*robot[-1], "*", ms=15, mfc="#fde725", mec="black", zorder=6, label="robot end")
        for index, switch in enumerate(switches):
            words = _sdc_words(trace.sdcs[switch.sdc]) if switch.sdc < len(trace.sdcs) else ""
            ax.plot(
                *switch.xy,
                "D",
                ms=9,
                mfc="#d62728",
                mec="black",
                zorder=7,
                label="clause done" if index == 0 else None,
            )
            ax.annotate(
                f"{switch.t:.0f} s: done '{words}' ({switch.reason})",
                switch.xy,
                xytext=(10, 10 + 16 * (index % 3)),  # stagger switches that fall close together
                textcoords="offset points",
                fontsize=8,
                zorder=8,
                arrowprops={"arrowstyle": "-", "color": "#d62728", "lw": 0.8},
                bbox={"boxstyle": "round,pad=0.2", "fc": "#fff5f0", "ec": "#d62728"},
            )
        if lines is not None:
            bar = fig.colorbar(lines, ax=ax, fraction=0.04, pad=0.02)
            bar.set_label("time (s): robot (viridis); people in oranges")
        ax.set_xlim(xmin, xmax)
        ax.set_ylim(ymin, ymax)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(_title(trace, verdict), fontsize=10)
        ax.legend(loc="lower right", fontsize=8, framealpha=0.8)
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
        person_art = {
            name: (
                ax.plot([], [], "-", color="#fd8d3c", lw=1.5, zorder=4)[0],
                ax.plot([], [], "o", ms=8, mfc="#a63603", mec="black", zorder=6)[0],
            )
            for name in people
        }
        title = ax.set_title("", fontsize=9)
        steps = len(trace.steps)
        picks = np.unique(np.linspace(0, steps - 1, max(2, min(frames, steps))).round().astype(int))
        head = _title(trace, verdict).splitlines()[0]

        def draw(i: int) -> list:
            robot_trail.set_data(robot[: i + 1, 0], robot[: i + 1, 1])
            robot_dot.set_data([robot[i, 0]], [robot[i, 1]])
            for name, (trail, dot) in person_art.items():
                xy = people[name][: i + 1]
                trail.set_data(xy[:, 0], xy[:, 1])
                last = xy[-1]
                dot.set_data([last[0]], [last[1]]) if not np.isnan(last[0]) else dot.set_data(
                    [], []
                )
            step = trace.steps[i]
            active = step.active_sdc
            words = _sdc_words(trace.sdcs[active]) if active < len(trace.sdcs) else ""
            title.set_text(f"{head}\nt = {step.t:.0f} s, clause {active + 1}: {words}")
            return [robot_trail, robot_dot, title]

        animation = FuncAnimation(fig, draw, frames=picks, blit=False)
        with atomic_output(out_path) as tmp:
            animation.save(str(tmp), writer=PillowWriter(fps=fps), dpi=70)
    finally:
        plt.close(fig)
