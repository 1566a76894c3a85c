"""``fgnl evaluate [--corpus DIR] [--condition hand|auto] [--backend NAME] [--out FILE.csv]
[--figures DIR] [--jobs N]``: the paper's Table 3 (and Fig. 7) on an evaluation corpus.

Runs every scenario of the corpus (default: the shipped one) in parallel, judges each
against its gold clauses, prints Table 3 beside the paper's numbers and writes one CSV row
per scenario. Exit status 0 when it ran (whatever the success rate), 2 for bad input.
"""

from __future__ import annotations

import time
from pathlib import Path

import click


@click.command("evaluate")
@click.option("--corpus", "corpus_dir", default=None, help="Corpus folder (with corpus.yaml).")
@click.option(
    "--condition",
    type=click.Choice(["hand", "auto"]),
    default="hand",
    show_default=True,
    help="Hand-labelled objects or the simulated detector.",
)
@click.option("--backend", default=None, help="Inference backend (default: the controller's).")
@click.option("--out", "out_path", default=None, help="Per-scenario results (.csv).")
@click.option("--figures", "figures_dir", default=None, help="Folder for fig7.png.")
@click.option(
    "--jobs", default=2, show_default=True, type=click.IntRange(1, 64), help="Parallel processes."
)
@click.option(
    "--runs",
    "runs_dir",
    default=None,
    help="Folder for every run's trace (.json) and each failure's picture (.png).",
)
@click.option("--no-demonstrators", is_flag=True, help="Skip the demonstrators (no Fig. 7).")
def command(
    corpus_dir, condition, backend, out_path, figures_dir, jobs, runs_dir, no_demonstrators
):
    """Run the evaluation corpus and print Table 3."""
    from factorgraph_nl.errors import FgnlError
    from factorgraph_nl.evaluation.corpus import load_corpus
    from factorgraph_nl.evaluation.runner import evaluate_corpus
    from factorgraph_nl.evaluation.table import format_table3
    from factorgraph_nl.planning import DEFAULT_BACKEND, check_backend

    entries = load_corpus(corpus_dir)
    backend_name = check_backend(backend) if backend is not None else DEFAULT_BACKEND
    if figures_dir is not None and no_demonstrators:
        raise click.UsageError("--figures needs the demonstrators; fix: drop --no-demonstrators")
    if figures_dir is not None and not Path(figures_dir).is_dir():
        raise FgnlError("figures folder does not exist", value=figures_dir, fix="create it first")
    if runs_dir is not None and not Path(runs_dir).is_dir():
        raise FgnlError("runs folder does not exist", value=runs_dir, fix="create it first")
    started = time.perf_counter()
    frame = evaluate_corpus(
        entries,
        condition,
        backend,
        n_jobs=jobs,
        demonstrators=not no_demonstrators,
        runs_dir=runs_dir,
    )
    elapsed = time.perf_counter() - started
    click.echo(format_table3(frame, backend_name))
    click.echo(f"{len(frame)} scenarios in {elapsed:.0f} s wall on {jobs} process(es)")
    if out_path is not None:
        from factorgraph_nl._io import atomic_output

        with atomic_output(out_path) as tmp:
            frame.to_csv(tmp, index=False)
        click.echo(f"wrote {out_path}")
    if figures_dir is not None:
        from factorgraph_nl.evaluation.figures import draw_fig7

        click.echo(f"wrote {draw_fig7(frame, Path(figures_dir) / 'fig7.png')}")
