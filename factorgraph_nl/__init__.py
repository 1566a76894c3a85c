"""factorgraph_nl: grounding verbs of motion in natural-language commands to robots.

A reimplementation of Kollar, Tellex, Roy & Roy (ISER 2010) as an explicit factor
graph: each spatial description clause (SDC) of a command becomes figure, verb,
relation and landmark factors over the robot's and people's state sequences and the
correspondence variables, and pluggable inference backends find the best plan.
"""

from factorgraph_nl.errors import FgnlError

__version__ = "0.1.0"
__all__ = ["FgnlError", "__version__"]
