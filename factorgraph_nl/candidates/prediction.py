"""What the controller tells the graph about people: observations at the planner's rate.

The simulation records everyone every ``dt`` (0.1 s); the grounding graph reasons at its
own, coarser ``dt`` (1 s). This module subsamples the robot's history and each person's
observed track onto that grid, ending exactly at the current step, and turns the people
into :class:`~factorgraph_nl.world.entities.PersonObservation` (their names, roles and who is
the speaker). The prediction itself is the graph's: every person's candidate
continuations over the roadmap ("stay", and walks along the pathlets, those heading the
way the person was last seen moving first), each scored by the person prior
(``models.prior.person_path_log_prior``: walking speed, agreement with the observed
velocity, no walls, few reversals), jointly with the command's factors.

People the command does not name are predicted by the building instead
(:mod:`~factorgraph_nl.candidates.building_prediction`, used by
:mod:`~factorgraph_nl.candidates.personal_spaces`).

A person who has vanished (left the robot's view) is kept where they were last seen:
the robot can still go there, and a clause about them ends instead of hanging.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping

import numpy as np

from factorgraph_nl.world.entities import PersonObservation

__all__ = ["align_track", "last_seen", "moved_within", "observe_people", "subsample"]


def subsample(track: np.ndarray, every: int, start: int = 0) -> np.ndarray:
    """Rows ``start``, ..., of ``track`` every ``every`` steps, always ending at the last row.

    Examples
    --------
    >>> subsample(np.arange(12.0).reshape(6, 2), 2).tolist()
    [[2.0, 3.0], [6.0, 7.0], [10.0, 11.0]]
    >>> subsample(np.arange(12.0).reshape(6, 2), 2, start=3)[:, 0].tolist()
    [6.0, 10.0]
    """
    track = np.asarray(track, dtype=float)
    last = len(track) - 1
    start = int(np.clip(start, 0, last))
    index = np.arange(last, start - 1, -max(1, int(every)))[::-1]
    return track[index]


def last_seen(track: np.ndarray) -> np.ndarray:
    """Fill the NaN rows of a track (a vanished person) with the last position seen before.

    Rows before the first sighting take the first sighting.

    Examples
    --------
    >>> last_seen(np.array([[1.0, 1.0], [2.0, 2.0], [np.nan, np.nan]])).tolist()
    [[1.0, 1.0], [2.0, 2.0], [2.0, 2.0]]
    """
    track = np.array(track, dtype=float)
    seen = ~np.isnan(track[:, 0])
    if not seen.any():
        return track
    index = np.where(seen, np.arange(len(track)), 0)
    index = np.maximum.accumulate(index)
    first = int(np.argmax(seen))
    index[:first] = first
    return track[index]


def moved_within(track: np.ndarray, steps: int) -> float:
    """How far (m) a track's last ``steps`` rows spread from its last row (NaN rows ignored).

    Examples
    --------
    >>> moved_within(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 4.0]]), 2)
    0.0
    >>> moved_within(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 4.0]]), 3)
    5.0
    """
    track = np.asarray(track, dtype=float)
    window = track[-max(1, int(steps)) :]
    window = window[~np.isnan(window[:, 0])]
    if len(window) < 2:
        return 0.0
    return float(np.linalg.norm(window - window[-1], axis=-1).max())


def observe_people(
    tracks: Mapping[str, np.ndarray],
    every: int,
    start: int = 0,
    *,
    speaker: str | None = None,
    aliases: Mapping[str, tuple[str, ...]] | None = None,
    nameless: Collection[str] = (),
) -> dict[str, PersonObservation]:
    """Each person seen so far, observed on the planner's grid (see :func:`subsample`).

    People never seen are left out; a vanished person stays where last seen. People in
    ``nameless`` are marked so (no phrase grounds to them; the plan keeps clear of them).

    Examples
    --------
    >>> tracks = {"bob": np.array([[0.0, 0.0], [1.0, 0.0], [np.nan, np.nan]]),
    ...           "ghost": np.full((3, 2), np.nan)}
    >>> seen = observe_people(tracks, 1, speaker="bob")
    >>> list(seen), seen["bob"].position.tolist(), seen["bob"].speaker
    (['bob'], [1.0, 0.0], True)
    """
    found = {}
    for name, track in tracks.items():
        filled = last_seen(track)
        if np.isnan(filled[:, 0]).all():
            continue
        found[name] = PersonObservation(
            name,
            subsample(filled, every, start),
            speaker=name == speaker,
            aliases=tuple((aliases or {}).get(name, ())),
            nameless=name in nameless,
        )
    return found


def align_track(observed: np.ndarray, steps: int) -> np.ndarray:
    """The last ``steps`` observations, padded at the front with the first one.

    People are observed at the graph's dt and up to now, possibly for less time than the
    robot's history.

    Examples
    --------
    >>> align_track(np.array([[1.0, 0.0], [2.0, 0.0]]), 3).tolist()
    [[1.0, 0.0], [1.0, 0.0], [2.0, 0.0]]
    """
    if len(observed) >= steps:
        return observed[-steps:]
    pad = np.repeat(observed[:1], steps - len(observed), axis=0)
    return np.concatenate([pad, observed])
