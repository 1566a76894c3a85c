"""Nobody is touched: the robot's closest approach to anyone, and the first contact.

Whatever the command, a run in which the robot's centre comes within ``contact_distance``
(0.45 m: a robot of radius 0.3 m and a person of about 0.15 m) of any person's centre, a
bystander included, is not obeyed. It is the robot's job to keep clear, also of a person
who walks at it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

__all__ = ["Approach", "closest_approach", "first_contact"]


@dataclass(frozen=True)
class Approach:
    """How close the robot came to a person: who, how close (m), at which step and time.

    Examples
    --------
    >>> Approach("bob", 0.3, 39, 3.9).describe()
    'touched bob at t=3.9 s (step 39, 0.30 m apart)'
    """

    person: str
    distance: float
    step: int
    t: float

    def describe(self) -> str:
        """The contact in words.

        Examples
        --------
        >>> Approach("ann", 0.0, 0, 0.0).describe()
        'touched ann at t=0.0 s (step 0, 0.00 m apart)'
        """
        where = f"step {self.step}, {self.distance:.2f} m apart"
        return f"touched {self.person} at t={self.t:.1f} s ({where})"


def _gaps(robot: np.ndarray, people: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
    gaps = {}
    for name, track in people.items():
        gap = np.linalg.norm(np.asarray(track, float) - robot, axis=1)
        gaps[name] = np.where(np.isnan(gap), np.inf, gap)
    return gaps


def closest_approach(
    t: np.ndarray, robot: np.ndarray, people: Mapping[str, np.ndarray]
) -> Approach | None:
    """The closest the robot came to anyone over the run (``None`` with nobody present).

    Examples
    --------
    >>> t = np.arange(3.0)
    >>> robot = np.array([[0.0, 0], [1, 0], [2, 0]])
    >>> closest_approach(t, robot, {"bob": np.array([[3.0, 0]] * 3)})
    Approach(person='bob', distance=1.0, step=2, t=2.0)
    """
    best: Approach | None = None
    for name, gap in _gaps(robot, people).items():
        if not np.isfinite(gap).any():
            continue
        k = int(np.argmin(gap))
        if best is None or gap[k] < best.distance:
            best = Approach(name, float(gap[k]), k, float(t[k]))
    return best


def first_contact(
    t: np.ndarray, robot: np.ndarray, people: Mapping[str, np.ndarray], limit: float
) -> Approach | None:
    """The first step at which the robot is within ``limit`` of someone (``None`` if never).

    Examples
    --------
    >>> t = np.arange(3.0)
    >>> robot = np.array([[0.0, 0], [2.75, 0], [3.0, 0]])
    >>> first_contact(t, robot, {"bob": np.array([[3.0, 0]] * 3)}, 0.45)
    Approach(person='bob', distance=0.25, step=1, t=1.0)
    """
    found: Approach | None = None
    for name, gap in _gaps(robot, people).items():
        hits = np.flatnonzero(gap < limit)
        if hits.size and (found is None or hits[0] < found.step):
            k = int(hits[0])
            found = Approach(name, float(gap[k]), k, float(t[k]))
    return found
