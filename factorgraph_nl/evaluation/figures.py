"""Fig. 7: robot-vs-demonstrator against demonstrator-vs-demonstrator edit distance, per verb."""

from __future__ import annotations

from pathlib import Path
from typing import Any

__all__ = ["draw_fig7"]


def draw_fig7(frame: Any, path: str | Path) -> Path:
    """Scatter per category: x = robot vs demonstrator A, y = demonstrator A vs B.

    Points above the diagonal: the robot's path is closer to A's than B's is. Filled markers
    are obeyed runs, hollow ones failures.

    Examples
    --------
    >>> import pandas as pd, tempfile, pathlib
    >>> frame = pd.DataFrame({"category": ["go", "bring"], "edit_robot_a": [1, 4],
    ...                       "edit_a_b": [2, 3], "success": [True, False]})
    >>> out = draw_fig7(frame, pathlib.Path(tempfile.mkdtemp()) / "fig7.png")
    >>> out.is_file()
    True
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from factorgraph_nl.evaluation.corpus import CATEGORIES
    from factorgraph_nl.fileio.outputs import atomic_output

    shown = [c for c in CATEGORIES if (frame["category"] == c).any()] or ["go"]
    columns = min(3, len(shown))
    rows = -(-len(shown) // columns)
    figure, axes = plt.subplots(
        rows, columns, figsize=(3.1 * columns, 3.1 * rows + 0.4), squeeze=False
    )
    for ax in axes.ravel()[len(shown) :]:
        ax.set_visible(False)
    for ax, category in zip(axes.ravel(), shown, strict=False):
        part = frame[frame["category"] == category]
        ok = part["success"].astype(bool)
        # Each verb on its own scale: go paths are a few pathlets, compound ones dozens.
        top = float(max(part["edit_robot_a"].max(), part["edit_a_b"].max(), 1)) * 1.08 + 1
        ax.scatter(
            part["edit_robot_a"][ok], part["edit_a_b"][ok], c="tab:blue", s=28, label="obeyed"
        )
        ax.scatter(
            part["edit_robot_a"][~ok],
            part["edit_a_b"][~ok],
            facecolors="none",
            edgecolors="tab:red",
            s=28,
            label="not obeyed",
        )
        ax.plot([0, top], [0, top], color="grey", lw=0.8)
        ax.set_xlim(-0.5, top)
        ax.set_ylim(-0.5, top)
        ax.set_title(f"{category} ({int(ok.sum())}/{len(part)} obeyed)", fontsize=9)
        ax.set_xlabel("robot vs demonstrator A", fontsize=8)
        ax.set_ylabel("demonstrator A vs B", fontsize=8)
        ax.set_aspect("equal")
    axes[0][0].legend(fontsize=7, loc="upper left")
    figure.suptitle(
        "Edit distance between pathlet sequences (cf. the paper's Fig. 7); "
        "above the line: robot closer to A than B is",
        fontsize=8,
    )
    figure.tight_layout()
    path = Path(path)
    with atomic_output(path) as out:
        figure.savefig(out, dpi=110, format="png")
    plt.close(figure)
    return path
