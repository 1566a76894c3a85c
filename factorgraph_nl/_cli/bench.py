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
def command(
    json_path: str | None,
    plot_path: str | None,
    markdown_path: str | None,
    quick: bool,
    repeats: int | None,
) -> None:
    """Median re-plan latency per backend, ratios to Alg. 1's loop and pgmpy, scaling."""
    from factorgraph_nl._io import atomic_output
    from factorgraph_nl.bench import format_report, plot, run_benchmark, update_markdown
    from factorgraph_nl.errors import FgnlError

    if plot_path is not None and not plot_path.lower().endswith(".png"):
        raise FgnlError("the plot is a PNG", value=plot_path, fix="name it FILE.png")
    result = run_benchmark(quick=quick, repeats=repeats)
    click.echo(format_report(result))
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
