"""The grounding factor graph: variables, factors, the graph object, plans, specs.

A command grounded in a world (:func:`ground_command`) and the candidate paths of one
planning step (data, made in :mod:`factorgraph_nl.candidates`) make a
:class:`GroundingGraph`; every inference backend takes it and returns a :class:`Plan`.
"""

from factorgraph_nl.graph.evidence import Evidence
from factorgraph_nl.graph.factors import (
    Factor,
    FigureFactor,
    LandmarkFactor,
    PriorFactor,
    RelationFactor,
    TableFactor,
    VerbFactor,
)
from factorgraph_nl.graph.grounded_command import GraphStructure, ground_command
from factorgraph_nl.graph.grounding_graph import GroundingGraph
from factorgraph_nl.graph.plan import Plan
from factorgraph_nl.graph.spec import GraphSpec
from factorgraph_nl.graph.variables import Variable

__all__ = [
    "Evidence",
    "Factor",
    "FigureFactor",
    "GraphSpec",
    "GraphStructure",
    "GroundingGraph",
    "LandmarkFactor",
    "Plan",
    "PriorFactor",
    "RelationFactor",
    "TableFactor",
    "Variable",
    "VerbFactor",
    "ground_command",
]
