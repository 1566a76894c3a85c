"""Helpers for tests and backend conformance: a reference optimum and small graphs.

- :func:`exhaustive_argmin`: the exact optimum of any (small) graph by broadcasting every
  factor table over the joint space. Every backend must agree with it.
- :func:`random_graph`: seeded random graphs of table factors, for property tests.
- :func:`corridor_world`: a tiny synthetic world (a corridor with a side branch, three
  places, one object) that builds in well under a second.
- :func:`sdc`: an SDC from plain words, without the language front end.
"""

from factorgraph_nl.graph.exhaustive import exhaustive_argmin, joint_cost_table
from factorgraph_nl.inference.exact import exact_argmin
from factorgraph_nl.testing.conformance import check_backend
from factorgraph_nl.testing.graphs import corridor_world, example_graph, random_graph, sdc

__all__ = [
    "check_backend",
    "corridor_world",
    "exact_argmin",
    "example_graph",
    "exhaustive_argmin",
    "joint_cost_table",
    "random_graph",
    "sdc",
]
