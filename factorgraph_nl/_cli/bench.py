"""``fgnl bench``: the inference benchmark (see :mod:`factorgraph_nl.bench`)."""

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
    from factorgraph_nl._io import atomic_output
    from factorgraph_nl.bench import (
        format_report,
        load_result,
        plot,
        run_benchmark,
        update_markdown,
    )
    from factorgraph_nl.errors import FgnlError

    if plot_path is not None and not plot_path.lower().endswith(".png"):
        raise FgnlError("the plot is a PNG", value=plot_path, fix="name it FILE.png")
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
    if json_path is not None:
        with atomic_output(json_path) as tmp:
            tmp.write_text(json.dumps(result, indent=2, default=float) + "\n")
        click.echo(f"wrote {json_path}")
    if plot_path is not None:
        plot(result, plot_path)
        click.echo(f"wrote {plot_path}")
    if markdown_path is not None:
        import os

        name = None
        if plot_path is not None:
            name = os.path.relpath(plot_path, os.path.dirname(os.path.abspath(markdown_path)))
        update_markdown(markdown_path, result, name)
        click.echo(f"updated {markdown_path}")
