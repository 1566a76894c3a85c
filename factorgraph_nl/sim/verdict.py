"""What the judge says: a run as arrays (:class:`Motion`), the verdict on each clause
(:class:`ClauseResult`) and on the whole command (:class:`Verdict`).

Each verdict is one of three: obeyed (``ok is True``), not obeyed (``ok is False``) or not
judged (``ok is None``: a verb with no judge rule).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from factorgraph_nl.sim.contact import Approach
from factorgraph_nl.sim.trace import Trace

__all__ = ["ClauseResult", "Motion", "Verdict"]


@dataclass(frozen=True)
class Motion:
    """A run as arrays: times (T,), robot (T, 2), people name -> (T, 2) (NaN when absent).

    Examples
    --------
    >>> m = Motion(np.arange(2.0), np.zeros((2, 2)), {"bob": np.ones((2, 2))})
    >>> m.size
    2
    """

    t: np.ndarray
    robot: np.ndarray
    people: Mapping[str, np.ndarray] = field(default_factory=dict)

    @classmethod
    def from_trace(cls, trace: Trace) -> Motion:
        """The arrays of a :class:`~factorgraph_nl.sim.trace.Trace`.

        Examples
        --------
        >>> from factorgraph_nl.sim.trace import TraceStep
        >>> trace = Trace("Go.", (), "willow", 0.1, "completed", (TraceStep(0.0, (1.0, 2.0)),))
        >>> Motion.from_trace(trace).robot.tolist()
        [[1.0, 2.0]]
        """
        return cls(trace.times(), trace.robot_xy(), trace.people_xy())

    def until(self, end: int) -> Motion:
        """The run's first ``end`` steps.

        Examples
        --------
        >>> Motion(np.arange(3.0), np.zeros((3, 2)), {"bob": np.ones((3, 2))}).until(2).size
        2
        """
        people = {name: track[:end] for name, track in self.people.items()}
        return Motion(self.t[:end], self.robot[:end], people)

    @property
    def size(self) -> int:
        """The number of steps.

        Examples
        --------
        >>> Motion(np.arange(3.0), np.zeros((3, 2))).size
        3
        """
        return len(self.t)


@dataclass(frozen=True)
class ClauseResult:
    """The verdict on one clause: which SDCs it covers, whether it held, why, and when.

    ``ok`` is ``True`` (held), ``False`` (did not) or ``None`` (not judged: its verb has no
    judge rule). ``start_step`` is where its part of the run begins; ``satisfied_step`` the
    first step at which it held (``None`` if never); ``failed_step`` the step at which its
    rule broke (``None`` when it held, was not judged or never started).

    Examples
    --------
    >>> ClauseResult(0, (0,), "go", "to", "the kitchen", True, "robot inside 'kitchen'", 0, 9).ok
    True
    >>> ClauseResult(0, (0,), "dance", None, None, None, "no rule", 0, None).status
    'not judged'
    """

    index: int
    sdcs: tuple[int, ...]
    verb: str
    relation: str | None
    landmark: str | None
    ok: bool | None
    reason: str
    start_step: int | None
    satisfied_step: int | None
    destination: str | None = None
    failed_step: int | None = None

    @property
    def status(self) -> str:
        """``"obeyed"``, ``"not obeyed"`` or ``"not judged"``.

        Examples
        --------
        >>> ClauseResult(0, (0,), "go", None, None, False, "moved 0.0 m", 0, None, None, 5).status
        'not obeyed'
        """
        return "not judged" if self.ok is None else ("obeyed" if self.ok else "not obeyed")

    def describe(self) -> str:
        """The clause in words: ``follow 'the person' to 'the kitchen'``.

        Examples
        --------
        >>> ClauseResult(0, (0, 1), "follow", None, "the person", True, "", 0, 5,
        ...              destination="to 'the kitchen'").describe()
        "follow 'the person' to 'the kitchen'"
        """
        words = [self.verb]
        if self.relation:
            words.append(self.relation)
        if self.landmark:
            words.append(repr(self.landmark))
        if self.destination:
            words.append(self.destination)
        return " ".join(words)


@dataclass(frozen=True)
class Verdict:
    """Whether the whole command was obeyed, clause by clause, with a one-line summary.

    ``ok`` is ``True`` (obeyed), ``False`` (not obeyed: a clause failed, or someone was
    touched) or ``None`` (not judged: no clause failed, nobody was touched, but some verb
    has no judge rule). ``closest`` is the robot's closest approach to anyone over the run;
    ``contact`` the first step within ``contact_distance`` of someone (``None``: nobody
    touched).

    Examples
    --------
    >>> Verdict(False, (), "not obeyed: no clauses to judge").ok
    False
    >>> Verdict(None, (), "not judged: ...").status
    'not judged'
    """

    ok: bool | None
    clauses: tuple[ClauseResult, ...]
    summary: str
    closest: Approach | None = None
    contact: Approach | None = None

    @property
    def status(self) -> str:
        """``"obeyed"``, ``"not obeyed"`` or ``"not judged"``.

        Examples
        --------
        >>> Verdict(True, (), "obeyed").status
        'obeyed'
        """
        return "not judged" if self.ok is None else ("obeyed" if self.ok else "not obeyed")
