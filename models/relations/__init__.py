"""Built-in spatial-relation families (declared with ``@relation``).

Each scores a path, resampled to K points by arc length, against a landmark
:class:`~factorgraph_nl.world.entities.Region`, returning one log-score per path. They are
simple geometric stand-ins, written to agree with the judge's definitions (docs/judge.md),
until learned relation models replace them behind the same names.

Every relation the parser's lexicon can emit is handled: a modelled family, an alias of one
where the meaning for a path is the same (``until`` is ``to``, ``beyond`` and ``after`` are
``past``; ``behind``, ``in front of``, ``to the left/right of`` and ``opposite`` are read as
``near`` because a region has no front), or one of :data:`UNMODELLED_RELATIONS` below,
which make no spatial sense for a path against a landmark: the grounding graph gives them a
neutral factor (no relation factor: log 1 = 0) and a warning in ``graph.warnings``.
"""

from factorgraph_nl.models.relations import goal, route, sides, source

__all__ = ["UNMODELLED_RELATIONS", "goal", "route", "sides", "source"]

#: Relation words the parser emits that no family models, with the reason the graph reports.
UNMODELLED_RELATIONS: dict[str, str] = {
    "forward": "a direction relative to the robot's heading, not to a landmark",
    "backward": "a direction relative to the robot's heading, not to a landmark",
    "back": "a return to an earlier position the command does not name",
    "left": "a turn relative to the robot's heading, not to a landmark",
    "right": "a turn relative to the robot's heading, not to a landmark",
    "home": "the map names no home position",
    "upstairs": "the maps have one floor",
    "downstairs": "the maps have one floor",
}
