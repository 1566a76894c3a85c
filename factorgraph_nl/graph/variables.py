"""Variables of a grounding graph (the paper's Table 1).

State variables are the movers' state sequences: ``robot_path`` (r, the robot's
s_1..s_T) and ``person_path[<name>]`` (p) for each person a command refers to; their
labels are candidate path labels. Correspondence variables make up Φ: ``figure[k]`` and
``landmark[k]`` (which entity grounds SDC k's figure and landmark; labels are entity
labels) and ``segment[k]`` (which piece of the robot's path grounds SDC k's relation:
``pathlet 0`` .. ``pathlet D-1`` or ``whole``).
"""

from __future__ import annotations

from dataclasses import dataclass

from factorgraph_nl.errors import GraphError

__all__ = ["VARIABLE_KINDS", "Variable", "person_path", "segment_labels"]

VARIABLE_KINDS: tuple[str, ...] = ("state", "correspondence")


@dataclass(frozen=True)
class Variable:
    """A discrete variable: its name, kind ("state" or "correspondence") and labels.

    Examples
    --------
    >>> v = Variable("landmark[0]", "correspondence", ("kitchen", "lounge"))
    >>> v.size, v.index("lounge"), v.sdc
    (2, 1, 0)
    """

    name: str
    kind: str
    labels: tuple[str, ...]

    def __post_init__(self) -> None:
        if self.kind not in VARIABLE_KINDS:
            raise GraphError("unknown variable kind", value=self.kind, choices=VARIABLE_KINDS)
        if not self.labels:
            raise GraphError("a variable needs at least one label", value=self.name)
        if len(set(self.labels)) != len(self.labels):
            raise GraphError("variable labels must be unique", value=self.name)
        object.__setattr__(self, "labels", tuple(self.labels))

    @property
    def size(self) -> int:
        """The domain size.

        Examples
        --------
        >>> Variable("x", "state", ("a", "b")).size
        2
        """
        return len(self.labels)

    @property
    def sdc(self) -> int | None:
        """The SDC index in a name like ``landmark[2]`` (None for state variables).

        Examples
        --------
        >>> Variable("segment[2]", "correspondence", ("whole",)).sdc
        2
        """
        head, _, rest = self.name.partition("[")
        if head in ("figure", "landmark", "segment") and rest.rstrip("]").isdigit():
            return int(rest.rstrip("]"))
        return None

    def index(self, label: str) -> int:
        """The position of ``label``; GraphError listing the labels otherwise.

        Examples
        --------
        >>> Variable("x", "state", ("a",)).index("b")
        Traceback (most recent call last):
        ...
        factorgraph_nl.errors.GraphError: unknown label of x 'b'; valid choices: a
        """
        try:
            return self.labels.index(label)
        except ValueError:
            raise GraphError(
                f"unknown label of {self.name}", value=label, choices=self.labels
            ) from None


def person_path(name: str) -> str:
    """The state variable name of a person.

    Examples
    --------
    >>> person_path("bob")
    'person_path[bob]'
    """
    return f"person_path[{name}]"


def segment_labels(depth: int) -> tuple[str, ...]:
    """Labels of a segment variable for paths of ``depth`` pathlet slots.

    Examples
    --------
    >>> segment_labels(2)
    ('pathlet 0', 'pathlet 1', 'whole')
    """
    return (*(f"pathlet {d}" for d in range(depth)), "whole")
