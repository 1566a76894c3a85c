"""``fgnl bench --closed-loop``: re-plan latency percentiles over whole runs, per corpus.

Every scenario of the shipped corpora runs in the closed loop (the controller at its
default backend, deadline and period, in simulation), and a crowded run on the TU Wien map
(a follow scenario of its corpus with bystanders wandering the roadmap) runs beside them.
Each re-plan's wall time is kept, and each corpus gets its 50th, 95th and 99th percentile
and its deadline misses (:func:`factorgraph_nl.evaluation.latency.latency_summary`).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

__all__ = ["CORPORA", "CROWD", "closed_loop", "crowded_scenario", "format_closed_loop"]

#: The shipped corpora: name -> folder under the package's data.
CORPORA = {"paper": "evaluation", "beyond": "evaluation_beyond", "tuw": "evaluation_tuw"}
#: The crowded run: the TU Wien corpus scenario it starts from and its bystanders.
CROWD = {"corpus": "evaluation_tuw", "scenario": "follow/follow_tuw_student_library.yaml", "n": 20}


def _data() -> Path:
    return Path(__file__).resolve().parent.parent / "data"


def crowded_scenario(path: str | Path, bystanders: int, seed: int = 0) -> Any:
    """The scenario at ``path`` with ``bystanders`` people wandering the roadmap (seeded).

    They start on roadmap nodes at least 1.5 m from the robot, from every person and from
    one another, chosen by ``seed``; each wanders from there at 0.6 to 1.0 m/s.

    Examples
    --------
    >>> from factorgraph_nl.evaluation.bench_closed_loop import CROWD, _data
    >>> s = crowded_scenario(_data() / CROWD["corpus"] / CROWD["scenario"], 5)
    >>> len(s.people), s.people[-1].behavior.kind
    (6, 'wander')
    """
    import numpy as np
    import yaml

    from factorgraph_nl.sim.scenario import Scenario

    path = Path(path)
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    base = Scenario.from_dict(data, base_dir=path.parent, source=str(path))
    world = base.load_world()
    rng = np.random.default_rng(seed)
    taken = [np.asarray(_xy(base.robot_at, world), dtype=float)]
    taken += [np.asarray(_xy(p.at, world), dtype=float) for p in base.people]
    # Points along the pathlets, every few metres: where people walk.
    nodes = np.concatenate([p.polyline[::10] for p in world.roadmap.pathlets])
    people = list(data.get("people") or [])
    for k in rng.permutation(len(nodes)):
        if len(people) - len(base.people) >= bystanders:
            break
        xy = nodes[k]
        if min(float(np.hypot(*(xy - t))) for t in taken) < 1.5:
            continue
        taken.append(xy)
        people.append(
            {
                "name": f"bystander{len(people) - len(base.people) + 1}",
                "xy": [round(float(xy[0]), 2), round(float(xy[1]), 2)],
                "behavior": {"kind": "wander", "speed": round(float(rng.uniform(0.6, 1.0)), 2)},
            }
        )
    return Scenario.from_dict({**data, "people": people}, base_dir=path.parent, source=str(path))


def _xy(location: Any, world: Any) -> tuple[float, float]:
    if isinstance(location, str):
        return tuple(world.places.place(location).centroid)
    return tuple(location)


def _replan_seconds(scenario: Any) -> dict[str, Any]:
    from factorgraph_nl.sim.run import run_scenario

    result = run_scenario(scenario)
    return {
        "seconds": [r.seconds for r in result.replans],
        "fallbacks": sum(1 for r in result.replans if r.note),
        "obeyed": bool(result.obeyed),
    }


def _corpus_job(folder: str, index: int) -> dict[str, Any]:
    from factorgraph_nl.evaluation.corpus import load_corpus

    return _replan_seconds(load_corpus(_data() / folder)[index].load())


def _crowd_job(bystanders: int) -> dict[str, Any]:
    return _replan_seconds(
        crowded_scenario(_data() / CROWD["corpus"] / CROWD["scenario"], bystanders)
    )


def closed_loop(
    *, quick: bool = False, n_jobs: int = 1, progress: bool = True, deadline_s: float | None = None
) -> dict[str, dict[str, Any]]:
    """``{CORPUS: {p50_ms, p95_ms, p99_ms, deadline_misses, ...}}`` over every re-plan.

    ``quick`` runs the first two scenarios of each corpus and the crowd with 5 bystanders.

    Examples
    --------
    >>> summary = closed_loop(quick=True, progress=False)  # doctest: +SKIP
    >>> sorted(summary)  # doctest: +SKIP
    ['beyond', 'paper', 'tuw', 'tuw_crowd_5']
    """
    from joblib import Parallel, delayed
    from tqdm import tqdm

    from factorgraph_nl.evaluation.corpus import load_corpus
    from factorgraph_nl.evaluation.latency import DEFAULT_DEADLINE_S, latency_summary

    deadline = DEFAULT_DEADLINE_S if deadline_s is None else deadline_s
    jobs, names = [], []
    for name, folder in CORPORA.items():
        count = len(load_corpus(_data() / folder))
        for index in range(min(count, 2) if quick else count):
            jobs.append(delayed(_corpus_job)(folder, index))
            names.append(name)
    bystanders = 5 if quick else CROWD["n"]
    crowd = f"tuw_crowd_{bystanders}"
    jobs.append(delayed(_crowd_job)(bystanders))
    names.append(crowd)
    runs: dict[str, list[dict[str, Any]]] = {name: [] for name in dict.fromkeys(names)}
    parallel = Parallel(n_jobs=n_jobs, return_as="generator", batch_size=1)
    with tqdm(
        total=len(jobs), desc="closed loop", unit="run", file=sys.stderr, disable=not progress
    ) as bar:
        for name, run in zip(names, parallel(jobs), strict=True):
            runs[name].append(run)
            bar.update(1)
    out = {}
    for name, done in runs.items():
        summary = latency_summary((s for r in done for s in r["seconds"]), deadline)
        summary.update(
            runs=len(done),
            obeyed=sum(r["obeyed"] for r in done),
            fallback_replans=sum(r["fallbacks"] for r in done),
        )
        out[name] = summary
    return out


def format_closed_loop(summary: dict[str, dict[str, Any]]) -> list[str]:
    """The per-corpus percentiles as text lines.

    Examples
    --------
    >>> from factorgraph_nl.evaluation.latency import latency_summary
    >>> row = {**latency_summary([0.01, 0.02, 0.3]), "runs": 1, "obeyed": 1,
    ...        "fallback_replans": 0}
    >>> print(format_closed_loop({"paper": row})[-2])
         paper       1        1        3     20.0    300.0    300.0    300.0        1         0
    """
    from factorgraph_nl.evaluation.bench_common import _num

    lines = ["closed loop: re-plan wall time over whole runs (ms; misses over the deadline)"]
    head = (
        "corpus",
        "runs",
        "obeyed",
        "re-plans",
        "p50",
        "p95",
        "p99",
        "max",
        "misses",
        "fallback",
    )
    widths = (10, 7, 8, 8, 8, 8, 8, 8, 8, 9)
    lines.append(" ".join(f"{h:>{w}}" for h, w in zip(head, widths, strict=True)))
    for name, s in summary.items():
        cells = (
            name,
            s["runs"],
            s["obeyed"],
            s["replans"],
            _num(s["p50_ms"]),
            _num(s["p95_ms"]),
            _num(s["p99_ms"]),
            _num(s["max_ms"]),
            s["deadline_misses"],
            s["fallback_replans"],
        )
        lines.append(" ".join(f"{c!s:>{w}}" for c, w in zip(cells, widths, strict=True)))
    if summary:
        deadline = next(iter(summary.values()))["deadline_ms"]
        lines.append(f"  deadline {deadline:.0f} ms")
    return lines
