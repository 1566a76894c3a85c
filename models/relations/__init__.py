"""Built-in spatial-relation families (declared with ``@relation``).

Each scores a path, resampled to K points by arc length, against a landmark
:class:`~factorgraph_nl.entities.Region`, returning one log-score per path. They are
simple geometric stand-ins, written to agree with the judge's definitions (DESIGN.md §6),
until learned relation models replace them behind the same names.
"""

from factorgraph_nl.models.relations import goal, route, source

__all__ = ["goal", "route", "source"]
