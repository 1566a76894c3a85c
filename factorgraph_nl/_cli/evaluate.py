"""``fgnl evaluate [--corpus DIR] [--condition hand|auto] [--backend NAME] [--out FILE.csv]
[--figures DIR] [--jobs N] [--baselines] [--perturb N [--perturb-seed S]]``: the paper's
Table 3 (and Fig. 7) on an evaluation corpus.

Runs every scenario of the corpus (default: the shipped one) in parallel, judges each
against its gold clauses, prints Table 3 beside the paper's numbers and writes one CSV row
per scenario. With ``--perturb N`` it runs N seeded perturbed copies of every scenario
instead (:mod:`factorgraph_nl.evaluation.perturb`; no demonstrators), prints Table 3 of those
runs, ``perturbed: X/Y obeyed`` and every failing (scenario, copy) with the judge's reason.
With ``--baselines`` the null robots (:mod:`factorgraph_nl.evaluation.null_robots`) run every
scenario too and Table 3 gets a row per robot. Every run's closest approach to anyone is in
the CSV (``closest_person_m``) and the contacts are counted.
Exit status 0 when it ran (whatever the success rate), 2 for bad input.
"""

from __future__ import annotations

import time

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
@click.option("--bags", is_flag=True, help="With --runs: a rosbag2 (MCAP) folder of every run too.")
@click.option("--no-demonstrators", is_flag=True, help="Skip the demonstrators (no Fig. 7).")
@click.option(
    "--baselines",
    is_flag=True,
    help="Also run the null robots (stay, straight, lead, chase) as rows of Table 3.",
)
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
    bags,
    no_demonstrators,
    baselines,
    perturb,
    perturb_seed,
):
    """Run the evaluation corpus and print Table 3."""
    from factorgraph_nl.control.planning import DEFAULT_BACKEND, check_backend
    from factorgraph_nl.evaluation.corpus import load_corpus
    from factorgraph_nl.evaluation.null_robots import null_robot_names
    from factorgraph_nl.evaluation.runner import evaluate_corpus
    from factorgraph_nl.evaluation.table import contact_note, format_robots, format_table3
    from factorgraph_nl.fileio.outputs import (
        atomic_outputs,
        check_distinct,
        check_output_folder,
        check_output_path,
    )

    seed_given = click.get_current_context().get_parameter_source("perturb_seed")
    if perturb is None and seed_given is not click.core.ParameterSource.DEFAULT:
        raise click.UsageError(
            f"--perturb-seed {perturb_seed} only applies to perturbed copies; "
            "fix: add --perturb N, or drop --perturb-seed"
        )
    _check_perturb_options(perturb, perturb_seed, figures_dir)
    if figures_dir is not None and no_demonstrators:
        raise click.UsageError("--figures needs the demonstrators; fix: drop --no-demonstrators")
    # Every destination is checked before the (long) runs.
    fig7_path = None
    if figures_dir is not None:
        fig7_path = check_output_folder(figures_dir, option="--figures") / "fig7.png"
    if runs_dir is not None:
        check_output_folder(runs_dir, option="--runs")
    if bags:
        from factorgraph_nl.ros.bag import check_bags_option

        check_bags_option(runs_dir)
    if out_path is not None:
        check_output_path(out_path, option="--out", suffixes=[".csv"])
    check_distinct({"--out": out_path, "--figures": fig7_path})
    if baselines and perturb is not None:
        raise click.UsageError(
            "--baselines runs the corpus as it is, not perturbed copies; "
            "fix: drop --baselines or --perturb"
        )
    robots = ("planner", *null_robot_names()) if baselines else ("planner",)
    entries = load_corpus(corpus_dir)
    backend_name = check_backend(backend) if backend is not None else DEFAULT_BACKEND
    started = time.perf_counter()
    frame = evaluate_corpus(
        entries,
        condition,
        backend,
        n_jobs=jobs,
        demonstrators=not no_demonstrators and perturb is None,
        runs_dir=runs_dir,
        bags=bags,
        perturb=perturb or 0,
        perturb_seed=perturb_seed,
        robots=robots,
    )
    elapsed = time.perf_counter() - started
    planner = frame[frame["robot"] == "planner"] if "robot" in frame else frame
    click.echo(format_table3(planner, backend_name))
    if baselines:
        click.echo(format_robots(frame))
    if contact_note(frame):
        click.echo(contact_note(frame))
    if perturb is not None:
        _echo_perturbed(frame, perturb, perturb_seed)
        click.echo(f"{len(frame)} runs in {elapsed:.0f} s wall on {jobs} process(es)")
    else:
        unit = "runs" if baselines else "scenarios"
        click.echo(f"{len(frame)} {unit} in {elapsed:.0f} s wall on {jobs} process(es)")
    # The CSV and the figure both, or neither.
    with atomic_outputs({"--out": out_path, "--figures": fig7_path}) as tmp:
        if "--out" in tmp:
            frame.to_csv(tmp["--out"], index=False)
        if "--figures" in tmp:
            from factorgraph_nl.evaluation.figures import draw_fig7

            draw_fig7(frame, tmp["--figures"])
    for written in (out_path, fig7_path):
        if written is not None:
            click.echo(f"wrote {written}")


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
