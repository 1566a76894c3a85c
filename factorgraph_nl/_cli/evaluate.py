"""``fgnl evaluate [--corpus DIR] [--condition hand|auto] [--backend NAME] [--out FILE.csv]
[--figures DIR] [--jobs N] [--perturb N [--perturb-seed S]]``: the paper's Table 3 (and
Fig. 7) on an evaluation corpus.

Runs every scenario of the corpus (default: the shipped one) in parallel, judges each
against its gold clauses, prints Table 3 beside the paper's numbers and writes one CSV row
per scenario. With ``--perturb N`` it runs N seeded perturbed copies of every scenario
instead (:mod:`factorgraph_nl.evaluation.perturb`; no demonstrators), prints Table 3 of those
runs, ``perturbed: X/Y obeyed`` and every failing (scenario, copy) with the judge's reason.
Exit status 0 when it ran (whatever the success rate), 2 for bad input.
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
@click.option(
    "--perturb",
    type=int,
    default=None,
    help="Run N seeded perturbed copies of every scenario instead (implies --no-demonstrators).",
)
@click.option(
    "--perturb-seed",
    type=int,
    default=0,
    show_default=True,
    help="Seed of the perturbed copies (with --perturb).",
)
def command(
    corpus_dir,
    condition,
    backend,
    out_path,
    figures_dir,
    jobs,
    runs_dir,
    no_demonstrators,
    perturb,
    perturb_seed,
):
    """Run the evaluation corpus and print Table 3."""
    from factorgraph_nl.errors import FgnlError
    from factorgraph_nl.evaluation.corpus import load_corpus
    from factorgraph_nl.evaluation.runner import evaluate_corpus
    from factorgraph_nl.evaluation.table import format_table3
    from factorgraph_nl.planning import DEFAULT_BACKEND, check_backend

    _check_perturb_options(perturb, perturb_seed, figures_dir)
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
        demonstrators=not no_demonstrators and perturb is None,
        runs_dir=runs_dir,
        perturb=perturb or 0,
        perturb_seed=perturb_seed,
    )
    elapsed = time.perf_counter() - started
    click.echo(format_table3(frame, backend_name))
    if perturb is not None:
        _echo_perturbed(frame, perturb, perturb_seed)
        click.echo(f"{len(frame)} runs in {elapsed:.0f} s wall on {jobs} process(es)")
    else:
        click.echo(f"{len(frame)} scenarios in {elapsed:.0f} s wall on {jobs} process(es)")
    if out_path is not None:
        from factorgraph_nl._io import atomic_output

        with atomic_output(out_path) as tmp:
            frame.to_csv(tmp, index=False)
        click.echo(f"wrote {out_path}")
    if figures_dir is not None:
        from factorgraph_nl.evaluation.figures import draw_fig7

        click.echo(f"wrote {draw_fig7(frame, Path(figures_dir) / 'fig7.png')}")


def _check_perturb_options(perturb, perturb_seed, figures_dir) -> None:
    if perturb is None:
        return
    if perturb < 1:
        raise click.UsageError(
            f"--perturb must be at least 1 (got {perturb}); fix: give --perturb 1 or more"
        )
    if perturb_seed < 0:
        raise click.UsageError(
            f"--perturb-seed must be non-negative (got {perturb_seed}); fix: give 0 or more"
        )
    if figures_dir is not None:
        raise click.UsageError(
            "--figures needs the demonstrators, which perturbed runs skip; fix: drop --figures"
        )


def _echo_perturbed(frame, perturb: int, perturb_seed: int) -> None:
    """The perturbed runs' count and every failing (scenario, copy) with the judge's reason."""
    obeyed = int(frame["success"].sum())
    click.echo(
        f"perturbed: {obeyed}/{len(frame)} obeyed "
        f"({perturb} cop{'y' if perturb == 1 else 'ies'} per scenario, seed {perturb_seed})"
    )
    for _, row in frame[~frame["success"].astype(bool)].iterrows():
        why = (
            row["verdict"] if row["status"] == "completed" else f"{row['status']}: {row['reason']}"
        )
        if row["status"] != "completed" and row["verdict"]:
            why = f"{why}; judge: {row['verdict']}"
        click.echo(f"  failed {row['scenario']} v{row['variant']}: {why}")
