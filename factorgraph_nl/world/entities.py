"""What language can refer to: the robot, people, places and objects (the groundings of Φ).

An :class:`Entity` is one thing a figure or landmark phrase may ground to. Places and
objects are stationary (the prior's "stationary objects": they have no state variable);
the robot and people move and own a state variable. A :class:`Region` is the geometry a
spatial relation is judged against.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from factorgraph_nl.errors import GraphError

__all__ = ["ENTITY_KINDS", "NEARBY_PREFIX", "Entity", "PersonObservation", "Region"]

#: Kinds of entity; "place", "object" and "person" are the trace's grounding kinds.
ENTITY_KINDS: tuple[str, ...] = ("robot", "person", "place", "object")
#: Marks an entry of :attr:`Entity.contents` as an object just outside the place.
NEARBY_PREFIX = "near:"


@dataclass(frozen=True, eq=False)
class Region:
    """A landmark's extent: a polygon (a disc is a 32-gon with ``center`` and ``radius``).

    Examples
    --------
    >>> square = Region(np.array([[0.0, 0], [2, 0], [2, 2], [0, 2]]))
    >>> square.distance(np.array([[1.0, 1.0], [4.0, 1.0]])).tolist()
    [0.0, 2.0]
    >>> square.contains(np.array([[1.0, 1.0], [4.0, 1.0]])).tolist()
    [True, False]
    >>> Region.disc((0.0, 0.0), 1.0).distance(np.array([3.0, 4.0])).round(6).tolist()
    4.0
    """

    polygon: np.ndarray
    centroid: np.ndarray = field(default=None)  # type: ignore[assignment]
    center: np.ndarray | None = None
    radius: float | None = None

    def __post_init__(self) -> None:
        polygon = np.asarray(self.polygon, dtype=float).reshape(-1, 2)
        object.__setattr__(self, "polygon", polygon)
        if self.centroid is None:
            object.__setattr__(self, "centroid", polygon.mean(axis=0))
        else:
            object.__setattr__(self, "centroid", np.asarray(self.centroid, dtype=float))
        if self.center is not None:
            object.__setattr__(self, "center", np.asarray(self.center, dtype=float))

    @classmethod
    def disc(cls, center: np.ndarray | tuple[float, float], radius: float) -> Region:
        """A disc, stored as a 32-gon with its exact centre and radius.

        Examples
        --------
        >>> Region.disc((1.0, 2.0), 0.5).polygon.shape
        (32, 2)
        """
        c = np.asarray(center, dtype=float)
        angle = np.linspace(0.0, 2 * np.pi, 32, endpoint=False)
        polygon = c + radius * np.stack([np.cos(angle), np.sin(angle)], axis=-1)
        return cls(polygon, c, c, float(radius))

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """Whether each point (..., 2) lies inside (even-odd rule).

        Examples
        --------
        >>> Region.disc((0, 0), 1.0).contains(np.array([[0.5, 0.0], [2.0, 0.0]])).tolist()
        [True, False]
        """
        xy = np.asarray(xy, dtype=float)
        if self.center is not None:
            return np.linalg.norm(xy - self.center, axis=-1) <= self.radius
        x, y = xy[..., 0, None], xy[..., 1, None]
        a, b = self.polygon, np.roll(self.polygon, -1, axis=0)
        crosses = (a[:, 1] > y) != (b[:, 1] > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            x_cross = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        return (np.count_nonzero(crosses & (x < x_cross), axis=-1) % 2) == 1

    def boundary_distance(self, xy: np.ndarray) -> np.ndarray:
        """Distance from each point (..., 2) to the boundary (inside or out).

        Examples
        --------
        >>> square = Region(np.array([[0.0, 0], [2, 0], [2, 2], [0, 2]]))
        >>> square.boundary_distance(np.array([1.0, 0.5])).tolist()
        0.5
        """
        xy = np.asarray(xy, dtype=float)
        if self.center is not None:
            return np.abs(np.linalg.norm(xy - self.center, axis=-1) - self.radius)
        a = self.polygon
        edge = np.roll(a, -1, axis=0) - a
        length2 = np.maximum((edge**2).sum(axis=-1), 1e-12)
        rel = xy[..., None, :] - a
        t = np.clip((rel * edge).sum(axis=-1) / length2, 0.0, 1.0)
        gap = rel - t[..., None] * edge
        return np.sqrt((gap**2).sum(axis=-1)).min(axis=-1)

    def distance(self, xy: np.ndarray) -> np.ndarray:
        """Distance from each point (..., 2) to the region: 0 inside, else to the boundary.

        Examples
        --------
        >>> Region.disc((0, 0), 1.0).distance(np.array([[0.0, 0.0], [0.0, 3.0]])).tolist()
        [0.0, 2.0]
        """
        xy = np.asarray(xy, dtype=float)
        if self.center is not None:
            return np.maximum(np.linalg.norm(xy - self.center, axis=-1) - self.radius, 0.0)
        return np.where(self.contains(xy), 0.0, self.boundary_distance(xy))


@dataclass(frozen=True, eq=False)
class Entity:
    """One thing a phrase may ground to.

    Parameters
    ----------
    label : str
        Unique within a graph; the label of correspondence variables (usually ``name``).
    kind : str
        One of :data:`ENTITY_KINDS`.
    name : str
        How commands refer to it ("kitchen", "refrigerator 1", "bob", "you").
    aliases : tuple of str
        Other names (places' aliases; a person's role nouns such as "visitor").
    class_name : str or None
        An object's class ("refrigerator"); for a place, the classes of the objects in it.
    region : Region or None
        The extent of a place or object; ``None`` for the robot and people (they move).
    speaker : bool
        For a person: whether "me" refers to them.
    contents : tuple of str
        For a place: the classes of the objects inside it, then those within a short
        distance outside it, prefixed with :data:`NEARBY_PREFIX` ("near:couch"). One
        field, so that code copying an entity field by field keeps both.

    Examples
    --------
    >>> Entity("kitchen", "place", "kitchen", region=Region.disc((0, 0), 2.0)).kind
    'place'
    """

    label: str
    kind: str
    name: str
    aliases: tuple[str, ...] = ()
    class_name: str | None = None
    region: Region | None = None
    speaker: bool = False
    contents: tuple[str, ...] = ()

    @property
    def moves(self) -> bool:
        """Whether the entity has a state sequence (robot, person).

        Examples
        --------
        >>> Entity("you", "robot", "you").moves
        True
        """
        return self.kind in ("robot", "person")

    @property
    def inside(self) -> tuple[str, ...]:
        """Classes of the objects inside a place.

        Examples
        --------
        >>> Entity("k", "place", "k", contents=("sink", "near:couch")).inside
        ('sink',)
        """
        return tuple(c for c in self.contents if not c.startswith(NEARBY_PREFIX))

    @property
    def nearby(self) -> tuple[str, ...]:
        """Classes of the objects just outside a place (within the grounding's margin).

        Examples
        --------
        >>> Entity("k", "place", "k", contents=("sink", "near:couch")).nearby
        ('couch',)
        """
        n = len(NEARBY_PREFIX)
        return tuple(c[n:] for c in self.contents if c.startswith(NEARBY_PREFIX))


@dataclass(frozen=True, eq=False)
class PersonObservation:
    """A person the robot sees: their observed positions so far and how to refer to them.

    Parameters
    ----------
    name : str
        A proper name ("bob") or a role noun ("visitor"); every person is also "the person".
    observed : array (T0, 2)
        Observed positions at the graph's ``dt``, oldest first; the last is the current one.
    speaker : bool
        Whether "me" refers to this person.
    aliases : tuple of str
        Other ways to refer to them (role nouns).
    nameless : bool
        No command can name them (a bystander the robot only sees): they are kept clear of
        but never ground a phrase, not even "the person".

    Examples
    --------
    >>> p = PersonObservation("bob", np.array([[1.0, 2.0]]))
    >>> p.position.tolist()
    [1.0, 2.0]
    """

    name: str
    observed: np.ndarray
    speaker: bool = False
    aliases: tuple[str, ...] = ()
    nameless: bool = False

    def __post_init__(self) -> None:
        observed = np.asarray(self.observed, dtype=float)
        if observed.shape == (2,):
            observed = observed.reshape(1, 2)
        if observed.ndim != 2 or observed.shape[1] != 2 or not len(observed):
            raise GraphError(
                "observed positions must be (T, 2)",
                value=f"{self.name}: {observed.shape}",
                fix="pass the person's positions as rows of (x, y)",
            )
        if not np.isfinite(observed).all():
            raise GraphError("observed positions must be finite", value=self.name)
        object.__setattr__(self, "observed", observed)

    @property
    def position(self) -> np.ndarray:
        """The current (last observed) position.

        Examples
        --------
        >>> PersonObservation("a", np.array([[0.0, 0], [1, 2]])).position.tolist()
        [1.0, 2.0]
        """
        return self.observed[-1]
