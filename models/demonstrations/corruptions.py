"""Negatives made by spoiling demonstrations: the same motion, no longer the verb.

Each corruption takes a demonstration ``(figure, landmark)`` of a verb and returns a pair
that a person would not call that verb, or ``None`` when the spoiling changes too little
(a time shift of a person who stands still). They are negatives of the verb that was
demonstrated only (a spoiled "follow" may still be an "avoid"):

==================  ==================================================================
``time-shifted``    the person's path starts 6-15 s earlier or later against the robot's
``mirrored``        the robot's path played backwards (a meeting becomes a leaving)
``stopped-early``   the robot stops for good after 15-50% of its way
``wrong-person``    the robot's path with another demonstration's person
``ahead``           the robot walks where the person will be 1.5-4 s later (leading)
==================  ==================================================================
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = ["CORRUPTIONS", "VERB_CORRUPTIONS", "corrupt"]


def _fit(path: np.ndarray, steps: int) -> np.ndarray:
    """``path`` cut or padded (its last point held) to ``steps`` points."""
    if len(path) >= steps:
        return path[:steps]
    return np.concatenate([path, np.repeat(path[-1:], steps - len(path), axis=0)])


def _shift(path: np.ndarray, steps: int) -> np.ndarray:
    steps = int(np.clip(steps, 1 - len(path), len(path) - 1))
    if steps > 0:  # later: it waits at its start first
        return _fit(np.concatenate([np.repeat(path[:1], steps, axis=0), path]), len(path))
    return _fit(path[-steps:], len(path))


def _time_shifted(rng, figure, landmark, dt, other):
    shift = round(rng.uniform(6.0, 15.0) / dt) * (1 if rng.random() < 0.5 else -1)
    return figure, _shift(landmark, shift)


def _mirrored(rng, figure, landmark, dt, other):
    return figure[::-1].copy(), landmark


def _stopped_early(rng, figure, landmark, dt, other):
    cut = max(1, int(len(figure) * rng.uniform(0.15, 0.5)))
    return _fit(figure[:cut], len(figure)), landmark


def _wrong_person(rng, figure, landmark, dt, other):
    return figure, _fit(other, len(figure))


def _ahead(rng, figure, landmark, dt, other):
    lead = round(rng.uniform(1.5, 4.0) / dt)
    return _fit(landmark[lead:], len(landmark)) + rng.normal(0, 0.1, 2), landmark


#: name -> corruption.
CORRUPTIONS: dict[str, Callable] = {
    "time-shifted": _time_shifted,
    "mirrored": _mirrored,
    "stopped-early": _stopped_early,
    "wrong-person": _wrong_person,
    "ahead": _ahead,
}
#: verb -> the corruptions that spoil it. None for "go": it is scored against the figure's
#: own end point, and a going played backwards, shifted or cut short is still a going.
VERB_CORRUPTIONS: dict[str, tuple[str, ...]] = {
    "follow": ("time-shifted", "mirrored", "stopped-early", "wrong-person", "ahead"),
    "meet": ("mirrored", "stopped-early", "wrong-person"),
    "avoid": ("time-shifted", "mirrored", "stopped-early"),
    "bring": ("mirrored", "stopped-early", "wrong-person", "time-shifted"),
}


def corrupt(rng, name: str, figure, landmark, dt: float, other: np.ndarray):
    """Apply corruption ``name``; ``None`` when the result is too like the original.

    Too like: the robot's and the person's paths both move less than 1 m on average.

    Examples
    --------
    >>> t = np.arange(50) * 0.1
    >>> person = np.stack([t, 0 * t], 1)
    >>> robot = person - [1.5, 0.0]
    >>> spoiled, same = corrupt(np.random.default_rng(0), "ahead", robot, person, 0.1, person)
    >>> bool((spoiled[:20, 0] > person[:20, 0]).all())  # now in front of the person
    True
    >>> corrupt(np.random.default_rng(0), "time-shifted", robot, person * 0, 0.1, person) is None
    True
    """
    spoiled_figure, spoiled_landmark = CORRUPTIONS[name](rng, figure, landmark, dt, other)
    moved = np.linalg.norm(spoiled_figure - figure, axis=1).mean()
    moved += np.linalg.norm(spoiled_landmark - landmark, axis=1).mean()
    if moved < 1.0:
        return None
    return spoiled_figure, spoiled_landmark
