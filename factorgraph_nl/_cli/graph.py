"""``fgnl graph``: draw the factor graph of a command's first planning step.

The command is parsed into SDCs, grounded in the scenario's world (the built-in default
scenario without ``--scenario``: Willow, one person named "person"), turned into a
:class:`~factorgraph_nl.graph.grounding_graph.GroundingGraph` for the first planning step, and
rendered
from its plain spec by :func:`factorgraph_nl.render.factor_graph.render`.
"""

from __future__ import annotations

import click

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.sim.first_step import first_step_graph


def _check_out_path(out_path: str, engine: str) -> None:
    # Fail before the (slow) world is loaded; render() checks again when writing.
    from factorgraph_nl.fileio.outputs import check_output_path
    from factorgraph_nl.render.factor_graph import SUFFIXES, graphviz_available

    target = check_output_path(out_path, option="--out", suffixes=SUFFIXES)
    if engine == "graphviz" and target.suffix.lower() != ".dot" and not graphviz_available():
        raise FgnlError(
            "the graphviz engine needs graphviz's 'dot' program on PATH",
            fix="install graphviz, or use --engine auto or --engine matplotlib",
        )


@click.command("graph")
@click.argument("command_text", metavar="COMMAND")
@click.option(
    "--scenario",
    "scenario_path",
    default=None,
    help="A scenario@1 YAML file (default: the built-in Willow scenario with one person).",
)
@click.option(
    "--out", "out_path", required=True, help="The file to write: FILE.svg, FILE.png or FILE.dot."
)
@click.option(
    "--engine",
    type=click.Choice(["auto", "graphviz", "matplotlib"]),
    default="auto",
    show_default=True,
    help="Layout for pictures: graphviz's dot when installed (auto), or matplotlib.",
)
def command(command_text: str, scenario_path: str | None, out_path: str, engine: str) -> None:
    """Render the factor graph of COMMAND's first planning step (SVG, PNG or DOT)."""
    _check_out_path(out_path, engine)
    graph = first_step_graph(command_text, scenario_path)
    for note in graph.warnings:  # unmodelled verbs and relations (their factors are neutral)
        click.echo(f"fgnl: warning: {note}", err=True)
    from factorgraph_nl.render.factor_graph import render

    spec = graph.to_spec()
    if not spec.title:
        spec = type(spec)(command_text, spec.nodes, spec.edges)
    result = render(spec, out_path, engine=engine)
    if result.note:
        click.echo(f"fgnl: note: {result.note}", err=True)
    click.echo(
        f"wrote {out_path}: {len(spec.sdc_indices)} SDC(s), {len(spec.variables)} variables, "
        f"{len(spec.factors)} factors, {len(spec.edges)} edges ({result.engine})"
    )
