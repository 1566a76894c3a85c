"""``fgnl bench``: the inference benchmark (see :mod:`factorgraph_nl.evaluation.bench`)."""

from __future__ import annotations

import json

import click


@click.command("bench")
@click.option("--json", "json_path", default=None, help="Write every number to FILE.json.")
@click.option("--plot", "plot_path", default=None, help="Write the scaling plot to FILE.png.")
@click.option(
    "--markdown",
    "markdown_path",
    default=None,
    help="Refresh the generated section of a Markdown file (e.g. docs/inference.md).",
)
@click.option("--quick", is_flag=True, help="A small run (seconds), for tests and smoke checks.")
@click.option("--repeats", type=int, default=None, help="Repeats per median (default 5; quick 3).")
@click.option(
    "--from-json",
    "saved_path",
    default=None,
    help="Report, plot or refresh the Markdown from a saved --json result instead of measuring.",
)
def command(
    json_path: str | None,
    plot_path: str | None,
    markdown_path: str | None,
    quick: bool,
    repeats: int | None,
    saved_path: str | None,
) -> None:
    """Median re-plan latency per backend, ratios to Alg. 1's loop and pgmpy, scaling."""
    from factorgraph_nl.errors import FgnlError
    from factorgraph_nl.evaluation.bench import format_report, load_result, run_benchmark

    if repeats is not None and repeats < 1:
        raise FgnlError(
            "--repeats must be at least 1",
            value=repeats,
            fix="give --repeats 1 or more, or leave it out (5 repeats; --quick 3)",
        )
    _check_outputs(json_path, plot_path, markdown_path)
    if saved_path is not None:
        if quick or repeats is not None:
            raise FgnlError(
                "--from-json reports a saved run; --quick and --repeats only apply to measuring",
                value=saved_path,
                fix="drop --quick/--repeats, or drop --from-json to measure",
            )
        result = load_result(saved_path)
    else:
        result = run_benchmark(quick=quick, repeats=repeats)
    try:
        report = format_report(result)
    except (KeyError, TypeError, ValueError, AttributeError) as err:
        if saved_path is None:
            raise
        raise FgnlError(
            f"the benchmark result is malformed ({type(err).__name__}: {err})",
            value=saved_path,
            fix="pass a file that fgnl bench --json wrote, unedited",
        ) from None
    click.echo(report)
    _write_outputs(result, json_path, plot_path, markdown_path)


def _check_outputs(json_path: str | None, plot_path: str | None, markdown_path: str | None) -> None:
    """Every destination, before measuring (the full benchmark takes minutes)."""
    from factorgraph_nl.evaluation.bench_report import check_markdown
    from factorgraph_nl.fileio.outputs import check_distinct, check_output_path

    if json_path is not None:
        check_output_path(json_path, option="--json", suffixes=[".json"])
    if plot_path is not None:
        check_output_path(plot_path, option="--plot", suffixes=[".png"])
    if markdown_path is not None:
        check_markdown(markdown_path)
        check_output_path(markdown_path, option="--markdown")
    check_distinct({"--json": json_path, "--plot": plot_path, "--markdown": markdown_path})


def _write_outputs(
    result: dict, json_path: str | None, plot_path: str | None, markdown_path: str | None
) -> None:
    """All the files asked for, or none of them."""
    import os

    from factorgraph_nl.evaluation.bench import plot, update_markdown
    from factorgraph_nl.fileio.outputs import atomic_outputs

    wanted = {"--json": json_path, "--plot": plot_path, "--markdown": markdown_path}
    with atomic_outputs(wanted) as tmp:
        if "--json" in tmp:
            tmp["--json"].write_text(json.dumps(result, indent=2, default=float) + "\n")
        if "--plot" in tmp:
            plot(result, str(tmp["--plot"]))
        if "--markdown" in tmp:
            name = None
            if plot_path is not None:
                folder = os.path.dirname(os.path.abspath(markdown_path))
                name = os.path.relpath(plot_path, folder)
            update_markdown(markdown_path, result, name, out_path=str(tmp["--markdown"]))
    for option, path in wanted.items():
        if path is not None:
            click.echo(f"{'updated' if option == '--markdown' else 'wrote'} {path}")
