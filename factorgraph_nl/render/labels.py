"""Text labels on a run picture that overlap neither one another nor the markers."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

__all__ = ["LabelPlacer"]


class LabelPlacer:
    """Puts each label at the first nearby spot where it overlaps no other label or marker.

    Works in display coordinates, so the figure must have been drawn once before. A spot
    must also keep the label inside the axes; when no spot is free, the one with the fewest
    overlaps that stays inside wins.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> _ = ax.set_xlim(0, 10), ax.set_ylim(0, 10)
    >>> fig.canvas.draw()
    >>> placer = LabelPlacer(fig, ax)
    >>> placer.block((5, 5))
    >>> one = placer.place("bob", (5, 5), colour="k")
    >>> two = placer.place("bob start", (5, 5), colour="k")
    >>> bool(one.get_window_extent().overlaps(two.get_window_extent()))
    False
    >>> plt.close(fig)
    """

    #: Where a label may go, in points from its point: close first, then further out.
    OFFSETS = tuple(
        (sx * dx * reach, sy * dy * reach)
        for reach in (1, 2.5, 5)
        for dx, dy in ((10, 10), (24, 0), (10, 22))
        for sx, sy in ((1, 1), (1, -1), (-1, 1), (-1, -1))
    )

    def __init__(self, fig: Any, ax: Any) -> None:
        self.fig, self.ax = fig, ax
        self.renderer = fig.canvas.get_renderer()
        self.taken: list[Any] = []

    def block(self, xy: Sequence[float], radius_px: float = 9.0) -> None:
        """Mark a marker's spot (data coordinates) as taken.

        Examples
        --------
        >>> import matplotlib
        >>> matplotlib.use("Agg")
        >>> import matplotlib.pyplot as plt
        >>> fig, ax = plt.subplots()
        >>> placer = LabelPlacer(fig, ax)
        >>> placer.block((0.5, 0.5))
        >>> len(placer.taken)
        1
        >>> plt.close(fig)
        """
        from matplotlib.transforms import Bbox

        x, y = self.ax.transData.transform(xy)
        self.taken.append(
            Bbox.from_extents(x - radius_px, y - radius_px, x + radius_px, y + radius_px)
        )

    def place(
        self, text: str, xy: Sequence[float], *, colour: str, line: bool = False, **style: Any
    ) -> Any:
        """Annotate ``xy`` with ``text`` at the best free spot; returns the annotation.

        ``line`` draws a thin line from the label to the point; ``style`` goes to
        :meth:`matplotlib.axes.Axes.annotate`.

        Examples
        --------
        >>> import matplotlib
        >>> matplotlib.use("Agg")
        >>> import matplotlib.pyplot as plt
        >>> fig, ax = plt.subplots()
        >>> fig.canvas.draw()
        >>> LabelPlacer(fig, ax).place("here", (0.5, 0.5), colour="red").get_text()
        'here'
        >>> plt.close(fig)
        """
        from matplotlib.text import Text

        inside = self.ax.get_window_extent(self.renderer)
        best = None
        for dx, dy in self.OFFSETS:
            label = self.ax.annotate(
                text,
                xy,
                xytext=(dx, dy),
                textcoords="offset points",
                zorder=9,
                ha="left" if dx >= 0 else "right",
                va="center" if dy == 0 else ("bottom" if dy > 0 else "top"),
                color=colour,
                annotation_clip=False,
                arrowprops={"arrowstyle": "-", "color": colour, "lw": 0.8} if line else None,
                **style,
            )
            label.update_positions(self.renderer)
            box = Text.get_window_extent(label, self.renderer).padded(2)  # the words, not the line
            fits = (
                box.x0 >= inside.x0
                and box.x1 <= inside.x1
                and box.y0 >= inside.y0
                and box.y1 <= inside.y1
            )
            clashes = sum(box.overlaps(other) for other in self.taken)
            score = (not fits, clashes)
            if best is None or score < best[0]:
                if best is not None:
                    best[1].remove()
                best = (score, label, box)
            else:
                label.remove()
            if score == (False, 0):
                break
        assert best is not None
        self.taken.append(best[2])
        return best[1]
