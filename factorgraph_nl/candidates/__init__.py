"""Where the robot and each person may go: the candidate paths a grounding graph scores.

- :mod:`~factorgraph_nl.candidates.breadth_first`: the paper's breadth-first paths (Alg. 1)
  over the roadmap, for the robot and for people;
- :mod:`~factorgraph_nl.candidates.goals`: goal-directed candidates cut at a landmark;
- :mod:`~factorgraph_nl.candidates.trail`, :mod:`~factorgraph_nl.candidates.comes_along`,
  :mod:`~factorgraph_nl.candidates.pursuit`, :mod:`~factorgraph_nl.candidates.yield_paths`:
  candidates timed by someone else's motion (a trail behind a person, a person who comes
  along or pursues, a wait while someone passes);
- :mod:`~factorgraph_nl.candidates.prediction`: people's observations at the planner's rate;
- :mod:`~factorgraph_nl.candidates.building_prediction`: where people the command does not
  name are going, from the places their way may lead to, and
  :mod:`~factorgraph_nl.candidates.personal_spaces`: everyone's predicted motion and margin;
- :func:`command_candidates`: all of them for one command's graph.
"""

from factorgraph_nl.candidates.breadth_first import person_candidates, robot_candidates
from factorgraph_nl.candidates.command_paths import CommandCandidates, command_candidates
from factorgraph_nl.world.path_config import CandidateConfig as CandidateConfig

# CandidateConfig is re-exported for convenience; it is documented in world.path_config.
__all__ = [
    "CommandCandidates",
    "command_candidates",
    "person_candidates",
    "robot_candidates",
]
