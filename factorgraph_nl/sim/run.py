"""Run a command in a scenario end to end: parse, control, trace, judge.

:func:`run_scenario` is what ``fgnl run`` and ``fgnl demo`` call: it parses the command
(the scenario's, or the one given), sets up the :class:`~factorgraph_nl.sim.Simulation`,
runs the :class:`~factorgraph_nl.control.controller.Controller` to a status, turns the run into a
trace (docs/formats.md) and asks the judge (§6) for the verdict. The judge only ever sees the
finished trace; the controller decides by its own costs when it is done.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

from factorgraph_nl.control.controller import Controller, ControllerConfig, Outcome, Replan, Switch
from factorgraph_nl.errors import LanguageError

__all__ = ["RunResult", "parse_run_command", "run_scenario"]


@dataclass(frozen=True, eq=False)
class RunResult:
    """Everything a run produced.

    Attributes
    ----------
    trace : Trace
        The run as written by ``--trace``.
    verdict : Verdict
        The judge's verdict on the trace.
    outcome : Outcome
        The controller's status and reason.
    replans, switches : tuple
        Every planning step (cost, latency) and every clause switch.
    wall_seconds : float
        Wall-clock time of the whole run.

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> result = run_scenario(default_scenario("Stay."), max_time=2.0)  # doctest: +SKIP
    """

    trace: Any
    verdict: Any
    outcome: Outcome
    replans: tuple[Replan, ...]
    switches: tuple[Switch, ...]
    scenario: Any
    world: Any
    wall_seconds: float

    @property
    def obeyed(self) -> bool:
        """Whether the run completed and the judge says the command was obeyed.

        Examples
        --------
        >>> RunResult(None, type("V", (), {"ok": True})(), Outcome("completed"), (), (),
        ...           None, None, 0.0).obeyed
        True
        """
        return self.outcome.status == "completed" and bool(self.verdict.ok)

    def latency(self) -> tuple[float, float]:
        """Mean and largest re-plan wall time (s).

        Examples
        --------
        >>> RunResult(None, None, Outcome("completed"), (Replan(0, 0, 1, 1, "stay", 0.2),
        ...           Replan(1, 0, 1, 1, "stay", 0.4)), (), None, None, 0.0).latency()
        (0.3, 0.4)
        """
        seconds = [r.seconds for r in self.replans] or [0.0]
        return round(sum(seconds) / len(seconds), 9), max(seconds)


def parse_run_command(scenario: Any, command: str | None = None, seed: int | None = None) -> Any:
    """The parsed command of a run, after the checks that make it bad input (exit 2).

    The command (the scenario's unless given) must be non-empty and have something to
    ground; a seed that overrides the scenario's must be valid as the YAML ``seed:`` is.

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> len(parse_run_command(default_scenario(), "Go to the kitchen.").sdcs)
    1
    >>> parse_run_command(default_scenario(), "Go to the kitchen.", seed=-1)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.ScenarioError: seed must be a non-negative integer -1; fix: ...
    """
    from factorgraph_nl.graph.structure import check_something_to_ground
    from factorgraph_nl.language.parser import parse_command
    from factorgraph_nl.sim.scenario import check_seed

    text = command if command is not None else scenario.command
    if not text or not str(text).strip():
        raise LanguageError(
            "no command to follow", fix="give a COMMAND, or a scenario with a command: field"
        )
    parsed = parse_command(str(text))
    # A command of nothing but unmodelled verbs is bad input (exit 2), not a failed run.
    check_something_to_ground(parsed.sdcs)
    if seed is not None:
        check_seed(seed, fix="pass --seed 0 or more (a whole number)")
    return parsed


def run_scenario(
    scenario: Any,
    command: str | None = None,
    *,
    config: ControllerConfig | None = None,
    backend: str | None = None,
    seed: int | None = None,
    max_time: float | None = None,
    progress: Callable[[float], None] | None = None,
) -> RunResult:
    """Follow ``command`` (default: the scenario's) in ``scenario`` and judge the result.

    Raises LanguageError when there is no command, or it cannot be parsed.

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> run_scenario(default_scenario(None), "")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.LanguageError: no command to follow...
    """
    from factorgraph_nl.control.planning import check_backend
    from factorgraph_nl.sim.closed_loop import run_closed_loop
    from factorgraph_nl.sim.judge import judge
    from factorgraph_nl.sim.scenario import Limits
    from factorgraph_nl.sim.simulation import Simulation
    from factorgraph_nl.sim.trace import Grounding

    parsed = parse_run_command(scenario, command, seed)
    if seed is not None:
        scenario = replace(scenario, seed=int(seed))
    if max_time is not None:  # (Limits refuses a max_time that is not positive)
        scenario = replace(scenario, limits=Limits(max_time, scenario.limits.dt))
    config = config or ControllerConfig()
    if backend is not None:
        config = replace(config, backend=check_backend(backend))
    started = time.perf_counter()
    world = scenario.load_world()
    sim = Simulation.from_scenario(scenario, world)
    controller = Controller(
        parsed.sdcs,
        world,
        config,
        dt=sim.dt,
        command=parsed.command,
        speaker=scenario.speaker,
    )
    outcome = run_closed_loop(controller, sim, progress)
    sdcs = [s.to_json() for s in parsed.sdcs]
    groundings = [
        Grounding(k, g["kind"], g["name"]) for k, g in sorted(controller.groundings.items())
    ]
    trace = sim.to_trace(
        parsed.command, sdcs, outcome.status, map_name=scenario.map, groundings=groundings
    )
    verdict = judge(trace, places=world, thresholds=scenario.judge, speaker=scenario.speaker)
    return RunResult(
        trace,
        verdict,
        outcome,
        tuple(controller.replans),
        tuple(controller.switches),
        scenario,
        world,
        time.perf_counter() - started,
    )
