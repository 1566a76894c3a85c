"""A verb declared outside factorgraph_nl: "approach" (come closer and end near).

Load it with ``FGNL_PLUGINS=docs/examples/approach_verb.py fgnl graph "Approach the person." ...``
or, in Python, ``factorgraph_nl.models.registry.load_plugin("docs/examples/approach_verb.py")``
(a plain ``import approach_verb`` works too when the folder is on ``sys.path``).
"""

import numpy as np

from factorgraph_nl.models.registry import verb


@verb("approach")
def approach(figure, landmark, *, history_steps):
    """The figure ends within 2 m of the landmark, closer than it is now.

    figure, landmark: (N, T, 2) state sequences (history first; the current state is at
    index history_steps - 1). Returns (N,) log-scores: 0 is a perfect "approach".
    """
    if landmark is None:  # "approach" without an object: nothing to score
        return np.zeros(len(figure))
    now = np.linalg.norm(figure[:, history_steps - 1] - landmark[:, history_steps - 1], axis=-1)
    end = np.linalg.norm(figure[:, -1] - landmark[:, -1], axis=-1)
    return -np.maximum(end - 2.0, 0.0) - np.maximum(end - now, 0.0)
