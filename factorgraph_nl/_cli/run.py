"""``fgnl run [COMMAND] [--scenario FILE] [--backend NAME] [--trace FILE] [--out FILE] [--seed N]``.

Follows a command in simulation (DESIGN.md §4): the scenario's command unless COMMAND is
given; without ``--scenario`` the default Willow scenario (the robot and a walking
person). Prints the SDCs, the groundings chosen and the judge's verdict; exit status 0
when the command was obeyed, 1 when the run ended without obeying it.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import click


def run_and_report(
    scenario: Any,
    command: str | None,
    *,
    backend: str | None,
    seed: int | None,
    trace_path: str | None,
    out_path: str | None,
) -> Any:
    """Run, show progress on stderr, write the trace and picture, print the summary."""
    from tqdm import tqdm

    from factorgraph_nl.cli import set_exit_status
    from factorgraph_nl.draw_run import draw_run
    from factorgraph_nl.grounding import check_something_to_ground
    from factorgraph_nl.language import parse_command
    from factorgraph_nl.run import run_scenario
    from factorgraph_nl.sim.trace import write_trace

    # Bad input is reported before the progress bar starts.
    text = command if command is not None else scenario.command
    if text and str(text).strip():
        check_something_to_ground(parse_command(str(text)).sdcs)
    limit = scenario.limits.max_time
    with tqdm(
        total=limit,
        unit="s",
        desc="simulating",
        file=sys.stderr,
        leave=False,
        bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.0f}/{total:.0f} s [{elapsed}]",
    ) as bar:

        def progress(t: float) -> None:
            bar.update(min(t, limit) - bar.n)

        result = run_scenario(scenario, command, backend=backend, seed=seed, progress=progress)
    trace = result.trace
    where = Path(scenario.source).name if scenario.source else "default scenario"
    click.echo(f"scenario: {where} on map {scenario.map}")
    click.echo(f"command: {trace.command}")
    for k, sdc in enumerate(trace.sdcs):
        fields = ", ".join(
            f"{key}={sdc[key]!r}"
            for key in ("figure", "verb", "relation", "landmark")
            if sdc.get(key)
        )
        click.echo(f"  SDC {k}: {fields}")
    for g in trace.groundings:
        click.echo(f"  grounding: SDC {g.sdc} landmark -> {g.kind} {g.name!r}")
    for s in result.switches:
        click.echo(f"  t={s.t:5.1f} s: clause {s.sdc} done ({s.reason})")
    mean, worst = result.latency()
    click.echo(
        f"status: {result.outcome.status} ({result.outcome.reason}) after {trace.steps[-1].t:.1f}"
        f" s simulated, {result.wall_seconds:.1f} s wall; re-plans {len(result.replans)}, "
        f"{1000 * mean:.0f} ms mean, {1000 * worst:.0f} ms max"
    )
    click.echo(f"verdict: {result.verdict.summary}")
    if trace_path:
        write_trace(trace_path, trace)
        click.echo(f"wrote {trace_path}")
    if out_path:
        draw_run(trace, result.world, out_path, switches=result.switches, verdict=result.verdict)
        click.echo(f"wrote {out_path}")
    set_exit_status(0 if result.obeyed else 1)
    return result


@click.command("run")
@click.argument("command_text", metavar="[COMMAND]", required=False)
@click.option(
    "--scenario",
    "scenario_path",
    type=click.Path(dir_okay=False),
    help="Scenario YAML (default: willow with a walking person).",
)
@click.option("--backend", default=None, help="Inference backend (default: enumerate).")
@click.option("--trace", "trace_path", default=None, help="Write the trace JSON here.")
@click.option("--out", "out_path", default=None, help="Draw the run: .png/.svg/.pdf or .gif.")
@click.option("--seed", type=int, default=None, help="Override the scenario's seed.")
def command(
    command_text: str | None,
    scenario_path: str | None,
    backend: str | None,
    trace_path: str | None,
    out_path: str | None,
    seed: int | None,
) -> None:
    """Follow COMMAND in simulation and judge the result."""
    from factorgraph_nl.draw_run import check_run_format
    from factorgraph_nl.planning import check_backend
    from factorgraph_nl.sim.scenario import default_scenario, load_scenario

    if out_path:
        check_run_format(out_path)  # fail before the slow part
    if backend is not None:
        check_backend(backend)
    scenario = load_scenario(scenario_path) if scenario_path else default_scenario(command_text)
    run_and_report(
        scenario,
        command_text,
        backend=backend,
        seed=seed,
        trace_path=trace_path,
        out_path=out_path,
    )
