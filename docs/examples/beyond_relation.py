"""A spatial relation declared outside factorgraph_nl: "beyond" ("Go beyond the kitchen.").

Load it with ``FGNL_PLUGINS=docs/examples/beyond_relation.py fgnl compare "Go beyond the kitchen."``
or, in Python, ``factorgraph_nl.models.registry.load_plugin("docs/examples/beyond_relation.py")``.
"""

import numpy as np

from factorgraph_nl.models.registry import relation


def _log_sigmoid(x):
    # log(1 / (1 + e^-x)) without overflow for large |x|
    return -np.logaddexp(0.0, -x)


@relation("beyond", aliases=("farther than",))
def beyond(path, landmark):
    """The path ends past the landmark, seen from where it starts.

    path: (N, K, 2) pieces of candidate paths (metres); landmark: a Region (``centroid``,
    ``distance(points)``, ``contains(points)``). Returns (N,) log-scores: near 0 when the
    end is at least 2 m farther from the start than the landmark's centre and lies in the
    landmark's direction, very negative otherwise.
    """
    start, end = path[:, 0], path[:, -1]
    travelled = np.linalg.norm(end - start, axis=-1)
    to_landmark = landmark.centroid - start
    reach = np.linalg.norm(to_landmark, axis=-1)
    # how much farther than the landmark the path ends, in metres
    farther = travelled - reach
    # cosine between the path's overall direction and the landmark's direction
    cosine = np.einsum("nd,nd->n", end - start, to_landmark) / np.maximum(travelled * reach, 1e-9)
    return _log_sigmoid((farther - 2.0) / 0.5) + _log_sigmoid((cosine - 0.7) / 0.1)
