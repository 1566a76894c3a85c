"""``fgnl demo``: the built-in closed-loop demo on the built-in Willow map.

Runs the shipped ``willow_demo`` scenario ("Go to the kitchen, then follow the person to
the lounge.", a person who sets off from the kitchen) and writes ``demo.png`` (the run)
and ``demo.json`` (its trace) into the current folder.
"""

from __future__ import annotations

from pathlib import Path

import click


@click.command("demo")
@click.option(
    "--out",
    "out_path",
    default="demo.png",
    show_default=True,
    help="Where to draw the run (.png/.svg/.pdf or .gif).",
)
@click.option(
    "--trace",
    "trace_path",
    default="demo.json",
    show_default=True,
    help="Where to write the trace (FILE.json).",
)
def command(out_path: str, trace_path: str) -> None:
    """Follow a compound command with a moving person on the built-in map."""
    from factorgraph_nl._cli.run import check_run_outputs, run_and_report
    from factorgraph_nl.sim.scenario import builtin_scenario_path, load_scenario

    check_run_outputs(trace_path, out_path)  # both, before the run: neither is left alone
    scenario = load_scenario(builtin_scenario_path("willow_demo"))
    run_and_report(
        scenario, None, backend=None, seed=None, trace_path=trace_path, out_path=out_path
    )
    click.echo(f"demo picture: {Path(out_path).resolve()}")
    click.echo(f"demo trace:   {Path(trace_path).resolve()}")
