"""A verb declared outside factorgraph_nl, for the planner and the judge: "retreat".

"Retreat from the person": end at least 3 m farther from them than at the start. The verb
family scores candidate paths for the planner; the judge rule says whether a run obeyed.
The two are written separately on purpose: the judge is the examiner, so the family uses
its own margin (2 m), not the judge's 3 m.

Load it with ``FGNL_PLUGINS=docs/examples/retreat_verb.py fgnl run "Retreat from the person."``
or, in Python, ``factorgraph_nl.models.registry.load_plugin("docs/examples/retreat_verb.py")``.
"""

import numpy as np

from factorgraph_nl.models.registry import verb
from factorgraph_nl.sim.judge_rules import judge_rule
from factorgraph_nl.sim.rules import Check


@verb("retreat")
def retreat(figure, landmark, *, history_steps):
    """The figure ends farther from the landmark than it is now, by 2 m or more.

    figure, landmark: (N, T, 2) state sequences. Returns (N,) log-scores.
    """
    if landmark is None:
        return np.zeros(len(figure))
    now = np.linalg.norm(figure[:, history_steps - 1] - landmark[:, history_steps - 1], axis=-1)
    end = np.linalg.norm(figure[:, -1] - landmark[:, -1], axis=-1)
    return -np.maximum(now + 2.0 - end, 0.0)


@judge_rule("retreat", person=True)
def judge_retreat(clause):
    """Obeyed when the robot ends at least 3 m farther from the person than it started."""
    gap = clause.distance()  # robot-to-person distance at every step of the clause
    need = gap[0] + 3.0
    return Check(
        gap >= need,
        lambda j: f"{gap[0]:.1f} m from the person -> {gap[j]:.1f} m (need >= {need:.1f} m)",
    )
