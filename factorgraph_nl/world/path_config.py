"""How candidate paths are sampled: time step, horizon, speeds, budgets, landmark domains.

One frozen record the candidate generators, the grounding graph and the controller share.
"""

from __future__ import annotations

from dataclasses import dataclass

from factorgraph_nl.errors import GraphError

__all__ = ["CandidateConfig"]


@dataclass(frozen=True)
class CandidateConfig:
    """How candidate paths (and landmark candidates) are generated.

    Parameters
    ----------
    depth : int
        Pathlets a robot path may extend after the one it starts on.
    max_paths : int
        Robot candidates, "stay" included (the paper searched 400-1000).
    horizon_seconds, dt : float
        Planning horizon and the time between states.
    robot_speed, person_speed : float
        m/s (the robot's top speed, a person's walking speed).
    max_person_paths, person_depth : int
        Candidates per person ("stay" included) and how far they extend.
    history_seconds : float or None
        How much of the history the state sequences keep (None: all of it).
    segment_points : int
        K, the points each path piece is resampled to for the spatial relations.
    max_landmarks : int
        The most entities a landmark (or figure) variable ranges over.
    landmark_margin : float
        Entities scoring more than this many nats below the best match are dropped from
        the domain (1.2 keeps head-noun and shared-word matches beside an exact one, and
        drops object-room hints when some place is named by the phrase).

    Examples
    --------
    >>> CandidateConfig(horizon_seconds=10, dt=0.5).future_steps
    20
    >>> CandidateConfig(dt=0)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.GraphError: dt must be positive 0; fix: ...
    """

    depth: int = 10
    max_paths: int = 1000
    horizon_seconds: float = 30.0
    dt: float = 1.0
    robot_speed: float = 1.2
    person_speed: float = 0.8
    max_person_paths: int = 10
    person_depth: int = 4
    history_seconds: float | None = 30.0
    segment_points: int = 16
    max_landmarks: int = 8
    landmark_margin: float = 1.2

    def __post_init__(self) -> None:
        for name in ("dt", "horizon_seconds", "robot_speed", "person_speed"):
            if not getattr(self, name) > 0:
                raise GraphError(
                    f"{name} must be positive", value=getattr(self, name), fix="pass a value > 0"
                )
        for name in ("max_paths", "max_person_paths", "segment_points", "max_landmarks"):
            if getattr(self, name) < (2 if name == "segment_points" else 1):
                raise GraphError(f"{name} is too small", value=getattr(self, name))
        if self.depth < 0 or self.person_depth < 0:
            raise GraphError("depth must be >= 0", value=min(self.depth, self.person_depth))

    @property
    def future_steps(self) -> int:
        """F, the number of planned states after the current one.

        Examples
        --------
        >>> CandidateConfig(horizon_seconds=3, dt=1).future_steps
        3
        """
        return max(1, round(self.horizon_seconds / self.dt))

    @property
    def history_steps_kept(self) -> int | None:
        """How many history states are kept (the current one included), or None for all.

        Examples
        --------
        >>> CandidateConfig(history_seconds=10, dt=0.5).history_steps_kept
        21
        """
        if self.history_seconds is None:
            return None
        return 1 + round(self.history_seconds / self.dt)
