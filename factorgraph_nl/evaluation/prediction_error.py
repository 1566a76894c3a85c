"""How well people are predicted: ADE and FDE over a short horizon, on simulated crowds.

Each run puts a crowd (``crowd: {count: N}``, seeded) on one of the shipped maps, with the
robot standing at a place, and lets the simulator walk it (people steer around each
other by reciprocal collision avoidance and wander between the map's places) for
``seconds`` simulated seconds. Every second, for every person with at least
``history`` seconds of track behind them and ``horizon`` seconds ahead, each predictor
is given what the robot's tracker would give the planner: the last ``history`` seconds of
the person's track, one point a second, with Gaussian noise (``noise`` m, seeded). It
returns the person's positions over the next ``horizon`` seconds, one a second.

- **ADE** (average displacement error): the mean distance, over the predicted seconds,
  between the predicted and the true position.
- **FDE** (final displacement error): that distance at the last second of the horizon.

The predictors side by side (:data:`PREDICTORS`):

- ``constant velocity``: the track's last second of motion, continued;
- ``roadmap prior``: the planner's previous prediction, the continuation over the
  roadmap that the person prior ranks first;
- ``building``: :class:`~factorgraph_nl.candidates.building_prediction.BuildingPredictor`,
  its heaviest branch;
- ``building, mean``: the same predictor's branches averaged by their weights (the
  position that is nearest the truth on average; the planner itself keeps clear of every
  branch, each weighted).

``fgnl predict-error`` runs it and plots the error against the horizon.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

__all__ = [
    "CROWDS",
    "MAPS",
    "PREDICTORS",
    "constant_velocity",
    "crowd_tracks",
    "displacement_errors",
    "format_prediction_errors",
    "map_world",
    "measure_prediction",
    "plot_prediction_errors",
]

#: The shipped maps the crowds walk, with their places (None: the map's own).
MAPS = {
    "willow": None,
    "aws-small-house": None,
    "tuw-freihaus-eg": "evaluation_tuw/tuw-freihaus-eg.places.yaml",
}
#: (crowd size, seed) of the runs per map.
CROWDS = ((10, 0), (15, 1), (20, 2))

Predictor = Callable[[np.ndarray, int], np.ndarray]


def map_world(map_name: str) -> Any:
    """The world of a shipped map, with its places (:data:`MAPS`).

    Examples
    --------
    >>> len(map_world("tuw-freihaus-eg").places.places) > 0
    True
    """
    from pathlib import Path

    from factorgraph_nl.world import load_world

    places = MAPS.get(map_name)
    if places is None:
        return load_world(map_name)
    return load_world(map_name, places=Path(__file__).resolve().parent.parent / "data" / places)


def crowd_tracks(map_name: str, count: int, seed: int, seconds: float) -> dict[str, np.ndarray]:
    """Every bystander's true track (T, 2), one row a second, over ``seconds`` s of a crowd.

    Examples
    --------
    >>> tracks = crowd_tracks("aws-small-house", 3, 0, 5)
    >>> sorted(tracks), tracks["bystander_1"].shape
    (['bystander_1', 'bystander_2', 'bystander_3'], (6, 2))
    """
    from factorgraph_nl.sim._scenario_parse import Limits
    from factorgraph_nl.sim.crowd import CrowdSpec
    from factorgraph_nl.sim.scenario import Scenario
    from factorgraph_nl.sim.simulation import Simulation

    world = map_world(map_name)
    first = world.places.places[0].name
    scenario = Scenario(
        map=map_name,
        robot_at=first,
        crowd=CrowdSpec(count=int(count), seed=int(seed)),
        limits=Limits(max_time=float(seconds) + 1.0, dt=0.1),
        seed=int(seed),
    )
    sim = Simulation.from_scenario(scenario, world)
    here = sim.robot.xy.copy()
    every = round(1.0 / sim.dt)
    for _ in range(round(float(seconds) / sim.dt)):
        sim.step(robot_route=here)
    return {name: track[::every] for name, track in sim.people_history().items()}


def displacement_errors(
    tracks: dict[str, np.ndarray],
    predictors: dict[str, Predictor],
    *,
    history: int = 3,
    horizon: int = 3,
    noise: float = 0.1,
    seed: int = 0,
) -> dict[str, np.ndarray]:
    """Each predictor's error (Q, horizon) at each second ahead, over every query Q.

    Examples
    --------
    >>> walk = {"a": np.column_stack([np.arange(8.0), np.zeros(8)])}
    >>> still = lambda track, steps: np.repeat(track[-1:], steps, axis=0)
    >>> errors = displacement_errors(walk, {"still": still}, noise=0.0)
    >>> errors["still"].shape, errors["still"][0].tolist()
    ((3, 3), [1.0, 2.0, 3.0])
    """
    rng = np.random.default_rng(seed)
    out: dict[str, list[np.ndarray]] = {name: [] for name in predictors}
    for name in sorted(tracks):
        track = np.asarray(tracks[name], dtype=float)
        for now in range(history - 1, len(track) - horizon):
            seen = track[now - history + 1 : now + 1] + rng.normal(0.0, noise, (history, 2))
            truth = track[now + 1 : now + 1 + horizon]
            if not (np.isfinite(seen).all() and np.isfinite(truth).all()):
                continue
            for label, predict in predictors.items():
                guess = np.asarray(predict(seen, horizon), dtype=float)[:horizon]
                out[label].append(np.linalg.norm(guess - truth, axis=-1))
    return {label: np.array(rows).reshape(-1, horizon) for label, rows in out.items()}


def constant_velocity(track: np.ndarray, steps: int) -> np.ndarray:
    """The last second of motion, continued (one row a second).

    Examples
    --------
    >>> constant_velocity(np.array([[0.0, 0.0], [1.0, 0.0]]), 2).tolist()
    [[2.0, 0.0], [3.0, 0.0]]
    """
    velocity = track[-1] - track[-2] if len(track) > 1 else np.zeros(2)
    return track[-1] + np.arange(1, steps + 1)[:, None] * velocity


def _roadmap_prior(world: Any) -> Predictor:
    from factorgraph_nl.candidates.breadth_first import person_candidates
    from factorgraph_nl.candidates.personal_spaces import predicted_states
    from factorgraph_nl.control.controller_config import ControllerConfig

    config = ControllerConfig().candidates

    def predict(track: np.ndarray, steps: int) -> np.ndarray:
        paths = person_candidates(world.roadmap, track, config)
        return predicted_states(paths, world, config.person_speed)[1 : steps + 1]

    return predict


def _building(world: Any) -> Predictor:
    from factorgraph_nl.candidates.building_prediction import BuildingPredictor

    predictor = BuildingPredictor.for_world(world)

    def predict(track: np.ndarray, steps: int) -> np.ndarray:
        return predictor.most_likely(track, dt=1.0, steps=steps)[1:]

    return predict


def _building_expected(world: Any) -> Predictor:
    from factorgraph_nl.candidates.building_prediction import BuildingPredictor

    predictor = BuildingPredictor.for_world(world)

    def predict(track: np.ndarray, steps: int) -> np.ndarray:
        found = predictor.predict(track, dt=1.0, steps=steps)
        return np.tensordot(found.weights, found.futures, axes=1)[1:]

    return predict


#: name -> (world -> predictor).
PREDICTORS: dict[str, Callable[[Any], Predictor]] = {
    "constant velocity": lambda world: constant_velocity,
    "roadmap prior": _roadmap_prior,
    "building": _building,
    "building, mean": _building_expected,
}


def measure_prediction(
    maps: Sequence[str] = MAPS,
    crowds: Sequence[tuple[int, int]] = CROWDS,
    *,
    seconds: float = 60.0,
    horizon: int = 3,
    predictors: Sequence[str] | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """ADE/FDE per predictor and map, and the error at each second ahead, as a dict.

    Examples
    --------
    >>> result = measure_prediction(["aws-small-house"], [(3, 0)], seconds=8,
    ...                             predictors=["constant velocity"], progress=False)
    >>> sorted(result["overall"]["constant velocity"])
    ['ade', 'by_second', 'fde', 'queries']
    """
    from tqdm import tqdm

    names = list(PREDICTORS) if predictors is None else list(predictors)
    runs = [(m, c, s) for m in maps for c, s in crowds]
    per_map: dict[str, dict[str, list[np.ndarray]]] = {}
    with tqdm(
        total=len(runs), desc="prediction", unit="crowd", file=sys.stderr, disable=not progress
    ) as bar:
        for map_name, count, seed in runs:
            world = map_world(map_name)
            made = {name: PREDICTORS[name](world) for name in names}
            tracks = crowd_tracks(map_name, count, seed, seconds)
            errors = displacement_errors(tracks, made, horizon=horizon, seed=seed)
            for name, rows in errors.items():
                per_map.setdefault(map_name, {}).setdefault(name, []).append(rows)
            bar.update(1)
    result: dict[str, Any] = {"horizon_s": horizon, "seconds": seconds, "maps": {}}
    pooled: dict[str, list[np.ndarray]] = {name: [] for name in names}
    for map_name, by_name in per_map.items():
        result["maps"][map_name] = {}
        for name, rows in by_name.items():
            stacked = np.concatenate(rows)
            pooled[name].append(stacked)
            result["maps"][map_name][name] = _summary(stacked)
    result["overall"] = {name: _summary(np.concatenate(rows)) for name, rows in pooled.items()}
    result["crowds"] = [list(c) for c in crowds]
    return result


def _summary(errors: np.ndarray) -> dict[str, Any]:
    return {
        "queries": len(errors),
        "ade": float(errors.mean()) if len(errors) else float("nan"),
        "fde": float(errors[:, -1].mean()) if len(errors) else float("nan"),
        "by_second": errors.mean(axis=0).tolist() if len(errors) else [],
    }


def format_prediction_errors(result: dict[str, Any]) -> list[str]:
    """The table: one row per map and predictor, and the pooled rows.

    Examples
    --------
    >>> row = {"queries": 4, "ade": 0.5, "fde": 0.9, "by_second": [0.2, 0.4, 0.9]}
    >>> lines = format_prediction_errors({"horizon_s": 3, "maps": {},
    ...                                   "overall": {"constant velocity": row}})
    >>> lines[-1]
    '       all  constant velocity       4    0.500    0.900'
    """
    horizon = result["horizon_s"]
    lines = [
        f"prediction error over {horizon} s (m; ADE mean over the seconds, FDE at {horizon} s)",
        f"{'map':>10}  {'predictor':<17} {'queries':>7} {'ADE':>8} {'FDE':>8}",
    ]
    rows = [(m, by) for m, by in result["maps"].items()] + [("all", result["overall"])]
    for map_name, by_name in rows:
        for name, s in by_name.items():
            lines.append(
                f"{map_name[:10]:>10}  {name:<17} {s['queries']:>7} {s['ade']:8.3f} {s['fde']:8.3f}"
            )
    return lines


def plot_prediction_errors(result: dict[str, Any], path: str) -> None:
    """Mean error against seconds ahead, per predictor (pooled, and per map), to a PNG.

    Examples
    --------
    >>> row = {"queries": 4, "ade": 0.5, "fde": 0.9, "by_second": [0.2, 0.4, 0.9]}
    >>> import tempfile, os
    >>> out = os.path.join(tempfile.mkdtemp(), "p.png")
    >>> plot_prediction_errors({"horizon_s": 3, "maps": {"m": {"cv": row}},
    ...                         "overall": {"cv": row}}, out)
    >>> os.path.getsize(out) > 0
    True
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("all maps", result["overall"]), *result["maps"].items()]
    fig, axes = plt.subplots(1, len(panels), figsize=(3.6 * len(panels), 3.4), sharey=True)
    axes = np.atleast_1d(axes)
    for ax, (title, by_name) in zip(axes, panels, strict=True):
        for name, s in by_name.items():
            seconds = np.arange(1, len(s["by_second"]) + 1)
            ax.plot(seconds, s["by_second"], marker="o", label=f"{name} (FDE {s['fde']:.2f})")
        ax.set_title(title)
        ax.set_xlabel("seconds ahead")
        ax.set_xticks(np.arange(1, result["horizon_s"] + 1))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("mean displacement error (m)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
