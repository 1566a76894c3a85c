"""Run every corpus scenario (in parallel over the cores), judge it, collect one row each.

Each scenario runs in its own process (joblib); its randomness comes only from its own seed,
so the rows are the same for any ``n_jobs``. A row holds what the CSV of ``fgnl evaluate``
holds (:data:`COLUMNS`).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from factorgraph_nl.evaluation.columns import COLUMNS, PERTURBED_COLUMNS, approach_columns

__all__ = [
    "COLUMNS",
    "PERTURBED_COLUMNS",
    "approach_columns",
    "crowded",
    "evaluate_corpus",
    "evaluate_entry",
]


def _landmark_matches(got: Any, want: Any) -> bool:
    """The gold names a pronoun's referent ("tom" for "him") or the words as written."""
    wanted = (want.get("landmark") or "").lower()
    return wanted in ((got.get("landmark") or "").lower(), (got.get("refers_to") or "").lower())


def _parse_matches(sdcs: Sequence[Any], expected: Sequence[Any]) -> bool:
    """Whether ``fgnl parse --json``'s SDCs are the gold's: verbs, relations, landmarks, and
    each condition's kind, clause and referent.

    Examples
    --------
    >>> got = [{"verb": "bring", "relation": None, "landmark": "him", "refers_to": "tom"}]
    >>> _parse_matches(got, [{"verb": "bring", "relation": None, "landmark": "tom"}])
    True
    >>> _parse_matches(got, [{"verb": "bring", "relation": None, "landmark": "tom",
    ...                       "condition": {"kind": "until", "sdc": {"verb": "arrive"}}}])
    False
    """
    from factorgraph_nl.sim.judge import normalise_verb

    if len(sdcs) != len(expected):
        return False
    for got, want in zip(sdcs, expected, strict=True):
        verb = (
            normalise_verb(got["verb"], relation=got.get("relation")) if got.get("verb") else None
        )
        wanted = want.get("verb")  # the gold is normalised already, but for route verbs
        wanted = normalise_verb(wanted, relation=want.get("relation")) if wanted else None
        if verb != wanted or got.get("relation") != want.get("relation"):
            return False
        if not _landmark_matches(got, want):
            return False
        if "figure" in want and (want["figure"] or "you") != (got.get("figure") or "you"):
            return False
        condition, gold = got.get("condition"), want.get("condition")
        if (condition is None) != (gold is None):
            return False
        if gold is not None and (
            condition["kind"] != gold["kind"]
            or not _parse_matches([condition["sdc"]], [gold["sdc"]])
            or (gold.get("refers_to") or "") != (condition.get("refers_to") or "")
        ):
            return False
    return True


def evaluate_entry(
    entry: Any,
    condition: str = "hand",
    backend: str | None = None,
    demonstrators: bool = True,
    runs_dir: str | None = None,
    perturbation: int | None = None,
    perturb_seed: int = 0,
    crowd: int | None = None,
    robot: str = "planner",
    *,
    bags: bool = False,
) -> dict[str, Any]:
    """Run one corpus entry with the controller and judge it against the gold clauses.

    ``robot`` other than ``"planner"`` runs that null robot instead
    (:mod:`factorgraph_nl.evaluation.null_robots`; no demonstrators, no perturbation).

    With ``runs_dir``, the run's trace (the parser's SDCs and the robot's groundings) goes to
    ``<runs_dir>/<id>.json`` and, for a failed run, its picture to ``<id>.png``; with
    ``bags``, a rosbag2 of the run to the folder ``<id>.bag``.

    With ``perturbation=k`` the run is of the k-th perturbed copy of the scenario
    (:mod:`factorgraph_nl.evaluation.perturb`, drawn from ``perturb_seed``); its files are
    ``<id>.v<k>.json`` / ``.png`` and its row has :data:`PERTURBED_COLUMNS`.

    With ``crowd=N`` the scenario runs with N bystanders (``crowd: {count: N}``, seeded
    from the scenario's seed) and perception on (:func:`crowded`); its files are
    ``<id>.crowd<N>.json`` / ``.png``.

    Examples
    --------
    >>> from factorgraph_nl.evaluation.corpus import load_corpus
    >>> row = evaluate_entry(load_corpus()[6], demonstrators=False)  # doctest: +SKIP
    """
    from dataclasses import replace

    from factorgraph_nl.control.controller import Controller, ControllerConfig
    from factorgraph_nl.evaluation.demonstrators import demonstrate
    from factorgraph_nl.evaluation.detector import auto_world
    from factorgraph_nl.evaluation.edit_distance import levenshtein, pathlet_sequence
    from factorgraph_nl.language.parser import parse_command
    from factorgraph_nl.sim.closed_loop import run_closed_loop
    from factorgraph_nl.sim.judge import judge
    from factorgraph_nl.sim.simulation import Simulation

    if robot != "planner":
        from factorgraph_nl.evaluation.baselines import evaluate_null_entry

        return evaluate_null_entry(entry, robot, condition, runs_dir)
    started, cpu_started = time.perf_counter(), time.process_time()
    scenario = entry.load()
    world = scenario.load_world()
    if perturbation is not None:
        from factorgraph_nl.evaluation.perturb import perturb_scenario, variant_rng

        rng = variant_rng(entry.id, perturb_seed, perturbation)
        scenario = perturb_scenario(scenario, rng=rng, world=world)
    if crowd is not None:
        scenario = crowded(scenario, crowd)
    run_world = auto_world(world, scenario.seed) if condition == "auto" else world
    parsed = parse_command(str(scenario.command))
    config = ControllerConfig() if backend is None else replace(ControllerConfig(), backend=backend)
    sim = Simulation.from_scenario(scenario, run_world)
    status, reason = "failed", ""
    controller = None
    try:
        # (with perception on, sim.observe() tells the controller only what the robot saw)
        controller = Controller(
            parsed.sdcs,
            run_world,
            config,
            dt=sim.dt,
            command=parsed.command,
            speaker=scenario.speaker,
            aliases={p.name: p.description for p in scenario.people if p.description},
            known_people=[p.name for p in scenario.people if not p.crowd],
        )
        outcome = run_closed_loop(controller, sim)
        status, reason = outcome.status, getattr(outcome, "reason", "") or ""
    except Exception as err:
        reason = f"{type(err).__name__}: {err}"[:200]
    sdcs = [s.to_json() for s in parsed.sdcs]
    gold = [{"figure": "you", **dict(e)} for e in entry.expected]
    trace = sim.to_trace(parsed.command, gold, status, map_name=scenario.map)
    # Judged on the hand-labelled world against the gold clauses, without the robot's own
    # groundings: a wrong grounding must not make a wrong place count as right.
    verdict = judge(
        trace, places=world, groundings=(), thresholds=scenario.judge, speaker=scenario.speaker
    )
    replans = list(controller.replans) if controller is not None else []
    if runs_dir is not None:
        _write_run(
            runs_dir,
            _run_name(entry.id, perturbation, crowd),
            sim,
            parsed,
            sdcs,
            status,
            scenario,
            controller,
            world,
            None if verdict.ok else verdict,
            verdict.summary if bags else None,
        )
    row: dict[str, Any] = {
        "scenario": entry.id,
        "command": scenario.command,
        "category": entry.category,
        "verbs": "+".join(entry.verbs),
        "map": entry.map or scenario.map,
        "condition": condition,
        "backend": config.backend,
        "success": bool(verdict.ok) and status == "completed",
        "status": status,
        "reason": reason,
        "verdict": verdict.summary,
        "parse_matches": _parse_matches(sdcs, entry.expected),
        "sim_time": float(sim.time),
        "replans": len(replans),
        # Re-plans the chosen backend refused, planned by the fallback (Replan.note).
        "fallback_replans": sum(1 for r in replans if r.note),
        "replan_mean_seconds": float(np.mean([r.seconds for r in replans])) if replans else 0.0,
        "objects": len(world.places.objects),
        "detected_objects": len(run_world.places.objects),
        "robot": "planner",
        **approach_columns(verdict),
    }
    if demonstrators:
        robot = pathlet_sequence(world.roadmap, sim.robot_history())
        demo = {s: demonstrate(scenario, world, entry.expected, s) for s in "AB"}
        seq = {s: pathlet_sequence(world.roadmap, d.robot_path) for s, d in demo.items()}
        row.update(
            demo_a_obeyed=bool(demo["A"].verdict.ok),
            demo_b_obeyed=bool(demo["B"].verdict.ok),
            edit_robot_a=levenshtein(robot, seq["A"]),
            edit_robot_b=levenshtein(robot, seq["B"]),
            edit_a_b=levenshtein(seq["A"], seq["B"]),
        )
    row["wall_seconds"] = time.perf_counter() - started
    row["cpu_seconds"] = time.process_time() - cpu_started
    if perturbation is None:
        return {column: row.get(column) for column in COLUMNS}
    row["variant"] = perturbation
    return {column: row.get(column) for column in PERTURBED_COLUMNS}


def _run_name(scenario_id: str, perturbation: int | None, crowd: int | None) -> str:
    name = scenario_id if perturbation is None else f"{scenario_id}.v{perturbation}"
    return name if crowd is None else f"{name}.crowd{crowd}"


def crowded(scenario: Any, count: int) -> Any:
    """``scenario`` with ``count`` bystanders and the robot's perception on (range 10 m,
    σ 0.1 m, drop-outs on 5% of the steps), unless it has its own crowd or perception.

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> copy = crowded(default_scenario(), 10)
    >>> copy.crowd.count, copy.perception.noise
    (10, 0.1)
    """
    from dataclasses import replace

    from factorgraph_nl.sim.crowd import CrowdSpec
    from factorgraph_nl.sim.perception import PerceptionSpec

    return replace(
        scenario,
        crowd=scenario.crowd or CrowdSpec(count=int(count)),
        perception=scenario.perception or PerceptionSpec(range=10.0, noise=0.1, dropout=0.05),
    )


def _write_run(
    runs_dir, name, sim, parsed, sdcs, status, scenario, controller, world, failed, bag_verdict
):
    from pathlib import Path

    from factorgraph_nl.sim.trace import Grounding, write_trace

    groundings = []
    switches = ()
    if controller is not None:
        groundings = [
            Grounding(k, g["kind"], g["name"]) for k, g in sorted(controller.groundings.items())
        ]
        switches = tuple(controller.switches)
    trace = sim.to_trace(parsed.command, sdcs, status, map_name=scenario.map, groundings=groundings)
    write_trace(Path(runs_dir) / f"{name}.json", trace)
    if bag_verdict is not None:
        from factorgraph_nl.ros.bag import write_bag

        write_bag(Path(runs_dir) / f"{name}.bag", trace, world, verdict=bag_verdict, replace=True)
    if failed is not None:
        from factorgraph_nl.render.run_picture import draw_run

        draw_run(trace, world, Path(runs_dir) / f"{name}.png", switches=switches, verdict=failed)


def evaluate_corpus(
    entries: Sequence[Any],
    condition: str = "hand",
    backend: str | None = None,
    n_jobs: int = 2,
    progress: bool = True,
    demonstrators: bool = True,
    runs_dir: str | None = None,
    perturb: int = 0,
    perturb_seed: int = 0,
    robots: Sequence[str] = ("planner",),
    bags: bool = False,
    crowd: int | None = None,
    scheduler: str | None = None,
) -> Any:
    """Evaluate every entry (joblib over ``n_jobs`` processes); a pandas DataFrame of rows.

    With ``bags`` (and ``runs_dir``) every run is also written as a rosbag2 folder.
    With ``scheduler`` (an address, or ``local:N``) the runs go to a Dask cluster instead,
    and with ``runs_dir`` the evaluation is resumable: the runs recorded there already are
    not run again (:mod:`factorgraph_nl.evaluation.distributed`). ``frame.attrs`` says how
    many rows came from records (``resumed``) and where the others ran (``where``).

    With ``perturb=N`` (N > 0) every entry runs as its N perturbed copies instead (rows in
    entry order, then copy order, with :data:`PERTURBED_COLUMNS`). ``robots`` adds rows of
    null robots (``stay``, ``straight``, ``lead``, ``chase``) after the planner's. With
    ``crowd=N`` every run has N bystanders and perception on (see :func:`evaluate_entry`).

    Examples
    --------
    >>> from factorgraph_nl.evaluation.corpus import load_corpus
    >>> frame = evaluate_corpus(load_corpus()[:1], n_jobs=1, progress=False)  # doctest: +SKIP
    """
    import pandas as pd

    from factorgraph_nl.evaluation.distributed import EvaluationRun, run_evaluations

    common: dict[str, Any] = {
        "condition": condition,
        "backend": backend,
        "demonstrators": demonstrators,
    }
    if crowd is not None:
        common["crowd"] = crowd
    if bags:
        common["bags"] = True
    if perturb > 0:
        runs = [
            EvaluationRun(e, {**common, "perturbation": k, "perturb_seed": perturb_seed})
            for e in entries
            for k in range(perturb)
        ]
        unit, columns = "run", PERTURBED_COLUMNS
    else:
        runs = [
            EvaluationRun(
                e, {**common, "demonstrators": demonstrators and r == "planner", "robot": r}
            )
            for r in robots
            for e in entries
        ]
        unit, columns = ("run" if len(robots) > 1 else "scenario"), COLUMNS
    result = run_evaluations(
        runs,
        evaluate_entry,
        n_jobs=n_jobs,
        scheduler=scheduler,
        runs_dir=runs_dir,
        progress=progress,
        desc=f"evaluate ({condition}{', perturbed' if perturb > 0 else ''}"
        f"{f', crowd {crowd}' if crowd is not None else ''})",
        unit=unit,
    )
    frame = pd.DataFrame(result.rows, columns=list(columns))
    frame.attrs.update(resumed=result.resumed, where=result.where)
    return frame
