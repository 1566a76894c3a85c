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

    from factorgraph_nl._io import atomic_output
    from factorgraph_nl.evaluation.corpus import CATEGORIES

    shown = [c for c in CATEGORIES if (frame["category"] == c).any()]
    figure, axes = plt.subplots(
        1, max(1, len(shown)), figsize=(3.0 * max(1, len(shown)), 3.3), squeeze=False
    )
    top = float(max(frame["edit_robot_a"].max(), frame["edit_a_b"].max(), 1)) + 1
    for ax, category in zip(axes[0], shown, strict=False):
        part = frame[frame["category"] == category]
        ok = part["success"].astype(bool)
        ax.scatter(
            part["edit_robot_a"][ok], part["edit_a_b"][ok], c="tab:blue", s=28, label="obeyed"
        )
        ax.scatter(
            part["edit_robot_a"][~ok],
            part["edit_a_b"][~ok],
            facecolors="none",
            edgecolors="tab:red",
            s=28,
            label="failed",
        )
        ax.plot([0, top], [0, top], color="grey", lw=0.8)
        ax.set_xlim(-0.5, top)
        ax.set_ylim(-0.5, top)
        ax.set_title(category)
        ax.set_xlabel("robot vs demonstrator A")
        ax.set_aspect("equal")
    axes[0][0].set_ylabel("demonstrator A vs B")
    axes[0][0].legend(fontsize=7, loc="upper left")
    figure.suptitle("Edit distance between pathlet sequences (cf. the paper's Fig. 7)", fontsize=9)
    figure.tight_layout()
    path = Path(path)
    with atomic_output(path) as out:
        figure.savefig(out, dpi=110, format="png")
    plt.close(figure)
    return path
