"""Run a command in a scenario end to end: parse, control, trace, judge.

:func:`run_scenario` is what ``fgnl run`` and ``fgnl demo`` call: it parses the command
(the scenario's, or the one given), sets up the :class:`~factorgraph_nl.sim.Simulation`,
runs the :class:`~factorgraph_nl.control.controller.Controller` to a status, turns the run into a
trace (docs/formats.md) and asks the judge (§6) for the verdict. The judge only ever sees the
finished trace; the controller decides by its own costs when it is done.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

from factorgraph_nl.control.controller import Controller, ControllerConfig, Outcome, Replan, Switch
from factorgraph_nl.control.plannable import check_plannable, clause_place
from factorgraph_nl.control.references import resolve_references
from factorgraph_nl.errors import LanguageError, UnknownNameError
from factorgraph_nl.sdc import SDC

__all__ = ["RunResult", "check_judgeable", "parse_run_command", "run_scenario", "trace_replans"]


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


def trace_replans(replans: Any) -> list[dict[str, Any]]:
    """What a trace records of each re-plan: its time, wall seconds, whether it met the deadline.

    A re-plan made without a deadline counts as met.

    Examples
    --------
    >>> trace_replans([Replan(0.0, 0, 1.0, 1.0, "stay", 0.25, deadline_met=False)])
    [{'t': 0.0, 'seconds': 0.25, 'deadline_met': False}]
    """
    return [
        {
            "t": round(float(r.t), 9),
            "seconds": float(r.seconds),
            "deadline_met": r.deadline_met is not False,
        }
        for r in replans
    ]


def parse_run_command(scenario: Any, command: str | None = None, seed: int | None = None) -> Any:
    """The parsed command of a run, after the checks that make it bad input (exit 2).

    The command (the scenario's unless given) must be non-empty and have something to
    ground, every clause must be one the planner can plan
    (:func:`factorgraph_nl.control.plannable.check_plannable`) and the judge can judge
    (:func:`check_judgeable`); a seed that overrides the scenario's must be valid as the
    YAML ``seed:`` is.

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
    # So is any clause the planner cannot plan or the judge cannot judge.
    check_plannable(parsed.command, parsed.sdcs)
    check_judgeable(parsed.command, parsed.sdcs)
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
    start = sim.observe()
    # Pronouns with nobody mentioned before them are whom the robot sees at the start.
    clauses = resolve_references(
        parsed.sdcs, world, start.robot, start.people, speaker=scenario.speaker
    )
    controller = Controller(
        clauses,
        world,
        config,
        dt=sim.dt,
        command=parsed.command,
        speaker=scenario.speaker,
        aliases={p.name: p.description for p in scenario.people if p.description},
        known_people=[p.name for p in scenario.people if not p.crowd],
    )
    outcome = run_closed_loop(controller, sim, progress)
    sdcs = [s.to_json() for s in parsed.sdcs]
    groundings = [
        Grounding(k, g["kind"], g["name"]) for k, g in sorted(controller.groundings.items())
    ]
    trace = sim.to_trace(
        parsed.command,
        sdcs,
        outcome.status,
        map_name=scenario.map,
        groundings=groundings,
        replans=trace_replans(controller.replans),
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


def _judge_rules() -> tuple[object, set[str]] | None:
    """The judge's rule lookup and names, when the judge has an open rule registry."""
    try:
        import factorgraph_nl.sim.judge  # noqa: F401  (declares the built-in rules)
        from factorgraph_nl.sim import judge_rules  # type: ignore[attr-defined]
    except ImportError:
        return None
    return judge_rules.lookup_rule, set(judge_rules.rule_names())


def check_judgeable(command: str, sdcs: Sequence[SDC]) -> None:
    """Raise when the judge could not judge a clause: no rule for its verb, or for going
    with its relation.

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> parsed = parse_command("Go to the kitchen.")
    >>> check_judgeable(parsed.command, parsed.sdcs)
    """
    from factorgraph_nl.language.routes import route_of
    from factorgraph_nl.sim.clauses import JUDGED_VERBS, group_clauses, normalise_verb
    from factorgraph_nl.sim.rules import RELATION_RULES

    registry = _judge_rules()
    # "wait there | for Alice": the "for" clause is whom the wait is for (sim/clauses.py)
    waited_for = {c.head for c in group_clauses([s.to_json() for s in sdcs])}
    for k, sdc in enumerate(sdcs):
        if route_of(sdc) is not None or k in waited_for:
            continue  # judged by the route rules (sim/route_rules.py), or with its wait
        lemma = sdc.verb_lemma
        judged = normalise_verb(
            lemma, person_object=sdc.landmark_refers_to is not None, relation=sdc.relation_name
        )
        if registry is not None:
            lookup, rule_names = registry
            known = lookup(lemma) is not None or lookup(judged) is not None  # type: ignore[operator]
            choices = sorted(rule_names)
        else:
            known = judged in JUDGED_VERBS
            choices = list(JUDGED_VERBS)
        if lemma is not None and not known and registry is None:
            raise UnknownNameError(
                f"{clause_place(command, k, sdc)} has a verb the judge cannot judge",
                value=lemma,
                choices=choices,
                fix="say it with one of these verbs",
            )
        if (
            registry is None
            and lemma is not None
            and judged == "go"
            and not sdc.relation_name
            and sdc.landmark is None
        ):
            # "... and then return": a going to nowhere would count as done when it starts
            raise UnknownNameError(
                f"{clause_place(command, k, sdc)} names no place to go to, "
                "so the judge cannot judge it",
                value=lemma,
                fix="say where to go ('go back to the lobby')",
            )
        if judged == "go" and sdc.relation_name and sdc.relation_name not in RELATION_RULES:
            raise UnknownNameError(
                f"{clause_place(command, k, sdc)} has a relation the judge cannot judge",
                value=sdc.relation_name,
                choices=sorted(RELATION_RULES),
                fix="say it with one of these relations",
            )
