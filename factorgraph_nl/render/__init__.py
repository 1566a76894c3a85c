"""Pictures: factor graphs (DOT, SVG, PNG, matplotlib), maps, and runs.

- :mod:`~factorgraph_nl.render.factor_graph`: a graph's spec to a file by its suffix;
- :mod:`~factorgraph_nl.render.map_picture`: a map, its roadmap, places and objects;
- :mod:`~factorgraph_nl.render.run_picture`: a run's paths, switches and verdict.
"""

from factorgraph_nl.render.factor_graph import render, to_dot

__all__ = ["render", "to_dot"]
