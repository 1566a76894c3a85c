"""Where the history a clause is planned on begins.

A clause is planned on the robot's history since it began (or since the clause it continues
began). A route clause ("take the second door on your right", "turn left") also sees the
motion of the clause before it: the heading it counts doors and junctions along is the way
the robot was going when the clause began, not a guess from a standstill.
"""

from __future__ import annotations

from collections.abc import Sequence

from factorgraph_nl.language.routes import route_steps
from factorgraph_nl.sdc import SDC

__all__ = ["window_start"]


def window_start(sdcs: Sequence[SDC], started: Sequence[int], first: int) -> int:
    """The log step the planning history starts at, for the clauses from ``first`` on.

    ``started[k]`` is the step clause ``k`` began at.

    Examples
    --------
    >>> from factorgraph_nl.testing import sdc
    >>> sdcs = [sdc("go", "down", "the hall"), sdc("take", "on your right", "the second door")]
    >>> window_start(sdcs, [0, 40], 1), window_start(sdcs, [0, 40], 0)
    (0, 0)
    >>> window_start([sdc("go", "to", "the lab"), sdc("go", "to", "the kitchen")], [0, 40], 1)
    40
    """
    back = first > 0 and route_steps(sdcs)[first] is not None
    return started[first - 1] if back else started[first]
