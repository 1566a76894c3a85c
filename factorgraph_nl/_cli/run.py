"""``fgnl run [COMMAND] [--scenario FILE] [--backend NAME] [--trace FILE] [--out FILE] [--seed N]``.

Follows a command in simulation: the scenario's command unless COMMAND is
given; without ``--scenario`` the default Willow scenario (the robot and a walking
person). Prints the SDCs, the groundings chosen and the judge's verdict; exit status 0
when the command was obeyed, 1 when the run ended without obeying it.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any

import click


def check_run_outputs(trace_path: str | None, out_path: str | None) -> None:
    """Check ``--trace`` and ``--out`` before the run (one-line FgnlError naming the option).

    Examples
    --------
    >>> check_run_outputs("nowhere/t.json", None)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: output folder does not exist 'nowhere'; fix: create the \
folder first or choose another --trace path
    """
    from factorgraph_nl.fileio.outputs import check_distinct, check_output_path
    from factorgraph_nl.render.run_picture import check_run_format

    if trace_path:
        check_output_path(trace_path, option="--trace", suffixes=[".json"])
    if out_path:
        check_output_path(out_path, option="--out")
        check_run_format(out_path)
    check_distinct({"--trace": trace_path or None, "--out": out_path or None})


def check_run_input(scenario: Any, command: str | None, seed: int | None) -> None:
    """Everything about a run that is bad input, checked before simulating (exit 2).

    The command must parse into something to ground, the seed be valid, every clause's
    verb and relation be one the planner can plan and the judge can judge
    (:func:`factorgraph_nl.sim.run.parse_run_command`), and every landmark phrase match a
    place, object or person of the scenario (the test the controller would fail the run on,
    :func:`factorgraph_nl.sim.first_step.scenario_graph`).

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> check_run_input(default_scenario(), "Go to the zoo.", None)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.UnknownNameError: nothing in the world matches 'the zoo'; ...
    """
    from factorgraph_nl.sim.first_step import scenario_graph
    from factorgraph_nl.sim.run import parse_run_command

    parsed = parse_run_command(scenario, command, seed)
    scenario_graph(parsed, scenario)


def finish_progress(bar: Any, t_end: float) -> None:
    """End the progress bar at 100%: a run that stops before its time limit is done, not cut.

    The bar counts simulated seconds up to the scenario's ``max_time``; a run that obeys
    early stops short of it, so the bar's total becomes the time the run took.

    Examples
    --------
    >>> import io
    >>> from tqdm import tqdm
    >>> out = io.StringIO()
    >>> bar = tqdm(total=150, file=out, bar_format="{percentage:3.0f}% {n:.0f}/{total:.0f} s")
    >>> _ = bar.update(80)
    >>> finish_progress(bar, 81.0)
    >>> out.getvalue().split(chr(13))[-1].strip()
    '100% 81/81 s'
    """
    if t_end < bar.total:
        bar.total = t_end
    bar.update(bar.total - bar.n)
    bar.refresh()
    bar.close()


def run_and_report(
    scenario: Any,
    command: str | None,
    *,
    backend: str | None,
    seed: int | None,
    trace_path: str | None,
    out_path: str | None,
    config: Any = None,
) -> Any:
    """Run, show progress on stderr, write the trace and picture, print the summary.

    Bad input (an output path, the command, the seed) is refused before simulating.

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> run_and_report(
    ...     default_scenario(), "Go to the zoo.", backend=None, seed=None, trace_path=None,
    ...     out_path=None,
    ... )
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.UnknownNameError: nothing in the world matches 'the zoo'; ...
    """
    from tqdm import tqdm

    from factorgraph_nl.cli import set_exit_status
    from factorgraph_nl.control.controller_config import ControllerConfig
    from factorgraph_nl.evaluation.latency import format_latency, latency_summary
    from factorgraph_nl.fileio.outputs import atomic_outputs
    from factorgraph_nl.render.run_picture import draw_run
    from factorgraph_nl.sim.report import clause_number, stop_words, switch_words, verdict_lines
    from factorgraph_nl.sim.run import run_scenario
    from factorgraph_nl.sim.trace import write_trace

    # Bad input is reported before the progress bar starts.
    check_run_outputs(trace_path, out_path)
    check_run_input(scenario, command, seed)
    limit = scenario.limits.max_time
    bar = tqdm(
        total=limit,
        unit="s",
        desc="simulating",
        file=sys.stderr,
        leave=False,
        bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.0f}/{total:.0f} s [{elapsed}]",
    )

    def progress(t: float) -> None:
        bar.update(min(t, limit) - bar.n)

    try:
        result = run_scenario(
            scenario, command, config=config, backend=backend, seed=seed, progress=progress
        )
    except BaseException:
        bar.close()
        sys.stderr.write("\n")  # the error message gets a line of its own, not the bar's
        sys.stderr.flush()
        raise
    finish_progress(bar, result.trace.steps[-1].t if result.trace.steps else 0.0)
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
        condition = sdc.get("condition")
        if condition:  # "until tom arrive"
            inner = condition.get("sdc") or {}
            words = [inner.get(key) for key in ("figure", "verb", "relation", "landmark")]
            fields += f", condition={' '.join([condition['kind'], *filter(None, words)])!r}"
        click.echo(f"  SDC {clause_number(k)}: {fields}")
    for g in trace.groundings:
        click.echo(f"  grounding: SDC {clause_number(g.sdc)} landmark -> {g.kind} {g.name!r}")
    for s in result.switches:
        click.echo(f"  {switch_words(s, trace.sdcs)}")
    mean, worst = result.latency()
    click.echo(
        f"run stopped: {stop_words(result.outcome.status, result.outcome.reason)} after "
        f"{trace.steps[-1].t:.1f} s simulated, {result.wall_seconds:.1f} s wall; re-plans "
        f"{len(result.replans)}, {1000 * mean:.0f} ms mean, {1000 * worst:.0f} ms max"
    )
    deadline = (config or ControllerConfig()).deadline
    summary = latency_summary((r.seconds for r in result.replans), deadline or math.inf)
    click.echo(format_latency(summary) if deadline else format_latency(summary).split(";")[0])
    if config is not None and config.anytime:
        click.echo("  (anytime: each search was bounded by the deadline)")
    refused = [r.note for r in result.replans if r.note]
    if refused:
        # A backend that refuses a graph (can_run) is replaced, re-plan by re-plan: say so.
        click.echo(f"note: {len(refused)} of {len(result.replans)} re-plans: {refused[0]}")
    click.echo("\n".join(verdict_lines(result.verdict, [step.t for step in trace.steps])))
    # Both files or neither: a picture that fails to draw takes the trace with it.
    with atomic_outputs({"--trace": trace_path or None, "--out": out_path or None}) as tmp:
        if "--trace" in tmp:
            write_trace(tmp["--trace"], trace)
        if "--out" in tmp:
            draw_run(
                trace, result.world, tmp["--out"], switches=result.switches, verdict=result.verdict
            )
    for written in (trace_path, out_path):
        if written:
            click.echo(f"wrote {written}")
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
@click.option("--trace", "trace_path", default=None, help="Write the trace here (FILE.json).")
@click.option("--out", "out_path", default=None, help="Draw the run: .png/.svg/.pdf or .gif.")
@click.option("--seed", type=int, default=None, help="Override the scenario's seed.")
@click.option("--bag", "bag_dir", default=None, help="Write the run as a rosbag2 (MCAP) folder.")
@click.option(
    "--deadline",
    "deadline_ms",
    type=float,
    default=None,
    help="Wall-time deadline of a re-plan in ms, counted as met or missed (default 100).",
)
@click.option(
    "--anytime",
    is_flag=True,
    help="Bound each re-plan's search by the deadline (the best plan found by then).",
)
@click.option(
    "--replan-period",
    type=float,
    default=None,
    help="Simulated seconds between re-plans (default 1.0).",
)
def command(
    command_text: str | None,
    scenario_path: str | None,
    backend: str | None,
    trace_path: str | None,
    out_path: str | None,
    seed: int | None,
    bag_dir: str | None,
    deadline_ms: float | None,
    anytime: bool,
    replan_period: float | None,
) -> None:
    """Follow COMMAND in simulation and judge the result."""
    from factorgraph_nl.control.planning import check_backend
    from factorgraph_nl.sim.scenario import default_scenario, load_scenario

    check_run_outputs(trace_path, out_path)  # fail before the slow part
    if bag_dir is not None:
        from factorgraph_nl.ros.bag import check_bag_folder, write_run_bag

        check_bag_folder(bag_dir)
    if backend is not None:
        check_backend(backend)
    config = _config(deadline_ms, replan_period, anytime)
    scenario = load_scenario(scenario_path) if scenario_path else default_scenario(command_text)
    result = run_and_report(
        scenario,
        command_text,
        backend=backend,
        seed=seed,
        trace_path=trace_path,
        out_path=out_path,
        config=config,
    )
    if bag_dir is not None:
        click.echo(write_run_bag(bag_dir, result))


def _config(deadline_ms: float | None, replan_period: float | None, anytime: bool) -> Any:
    """The controller's configuration with --deadline, --anytime, --replan-period (checked)."""
    from dataclasses import replace

    from factorgraph_nl.control.controller_config import ControllerConfig

    config = ControllerConfig()
    if deadline_ms is not None:
        if not deadline_ms > 0 or not math.isfinite(deadline_ms):
            raise click.UsageError(
                f"--deadline must be a positive number of ms (got {deadline_ms}); "
                "fix: give --deadline 100, for example"
            )
        config = replace(config, deadline=deadline_ms / 1000.0)
    if anytime:
        config = replace(config, anytime=True)
    if replan_period is not None:
        if not replan_period > 0 or not math.isfinite(replan_period):
            raise click.UsageError(
                f"--replan-period must be a positive number of seconds (got {replan_period}); "
                "fix: give --replan-period 0.2, for example"
            )
        config = replace(config, replan_period=replan_period)
    return config
