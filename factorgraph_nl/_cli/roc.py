"""``fgnl roc --out FILE.png``: the paper's Fig. 3 on the held-out map.

One panel per verb and relation: the ROC curve of the calibrated logistic model (solid) and
of the paper's naive Bayes (dashed), on the held-out map's demonstrations. Prints
``AUC <name> <value>`` for the shipped classifier of each model.
"""

from __future__ import annotations

from pathlib import Path

import click


def draw_roc(scores: dict[str, dict], out_path: str | Path) -> None:
    """Draw the ROC grid to ``out_path`` (atomically).

    Examples
    --------
    >>> import numpy as np, tempfile
    >>> fake = {"go": {"labels": np.array([0, 1, 0, 1]), "shipped": "logistic",
    ...                "logistic": np.array([0.1, 0.9, 0.2, 0.8]),
    ...                "naive_bayes": np.array([0.3, 0.6, 0.7, 0.8])}}
    >>> target = Path(tempfile.mkdtemp()) / "roc.png"
    >>> draw_roc(fake, target); target.stat().st_size > 0
    True
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from factorgraph_nl.fileio.outputs import atomic_output
    from factorgraph_nl.models.classifiers import roc_auc, roc_curve

    names = list(scores)
    columns = 5
    rows = -(-len(names) // columns)
    figure, axes = plt.subplots(rows, columns, figsize=(2.6 * columns, 2.6 * rows), squeeze=False)
    for ax in axes.ravel()[len(names) :]:
        ax.axis("off")
    for ax, name in zip(axes.ravel(), names, strict=False):
        entry = scores[name]
        for kind, style, label in (("logistic", "-", "logistic"), ("naive_bayes", "--", "NB")):
            fpr, tpr = roc_curve(entry[kind], entry["labels"])
            auc = roc_auc(entry[kind], entry["labels"])
            ax.plot(fpr, tpr, style, lw=1.5, label=f"{label} {auc:.3f}")
        ax.plot([0, 1], [0, 1], ":", color="0.7", lw=0.8)
        ax.set_title(
            f'"{name}" (ships {"LR" if entry["shipped"] == "logistic" else "NB"})', fontsize=9
        )
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1.02)
        ax.tick_params(labelsize=7)
        ax.legend(loc="lower right", fontsize=7, frameon=False)
    for ax in axes[:, 0]:
        ax.set_ylabel("TP rate", fontsize=8)
    for ax in axes[-1, :]:
        ax.set_xlabel("FP rate", fontsize=8)
    figure.suptitle("ROC on the held-out map (solid: logistic, dashed: naive Bayes)", fontsize=11)
    figure.tight_layout()
    target = Path(out_path)
    with atomic_output(target, option="--out") as tmp:
        figure.savefig(tmp, dpi=110, format=target.suffix.lstrip(".") or "png")
    plt.close(figure)


@click.command("roc")
@click.option("--out", "out", required=True, help="Where to write the figure (.png, .svg, .pdf).")
@click.option("--params", "params", default=None, help="Read parameter files from this folder.")
def command(out: str, params: str | None) -> None:
    """Draw ROC curves of the verb and relation models on the held-out map; print AUCs."""
    from factorgraph_nl.fileio.outputs import check_output_path
    from factorgraph_nl.models.classifiers import roc_auc
    from factorgraph_nl.models.training import held_out_scores

    # Before the (20 s) scoring, so a bad --out fails at once.
    check_output_path(out, option="--out", suffixes=[".png", ".svg", ".pdf"])
    scores = held_out_scores(params)
    for name, entry in scores.items():
        click.echo(f"AUC {name} {roc_auc(entry[entry['shipped']], entry['labels']):.3f}")
    draw_roc(scores, out)
    click.echo(f"wrote {out}")
