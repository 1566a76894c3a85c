"""The labelled demonstration corpus: verbs and relations on real maps, from a seed.

:func:`generate_corpus` plays every demonstrator on every map of a :class:`CorpusConfig`
(training maps and one held-out map) and returns the examples. Labels come from the
demonstrator that produced an example (its ``kind``): for a verb or relation ``name`` the
positives are the kinds in :func:`positive_kinds`, the negatives are every other kind except
the ambiguous ones in :data:`VERB_AMBIGUOUS` / :data:`RELATION_AMBIGUOUS` (walking to a
person who stands still *is* going to them; a path into the kitchen is also towards it).
Each (map, kind) pair draws from its own seeded stream, so the corpus is deterministic and
adding a kind does not change the others.

Beside the demonstrations, each map gets planner-like examples
(:mod:`factorgraph_nl.models.demonstrations.candidates`): the planner's own candidate paths in
planner situations, labelled by the judge's rule of the verb they were made for. Their kinds
are ``"candidate/<verb>+"`` and ``"candidate/<verb>-"``; they are positives or negatives of
that verb only (left out of the others, whose rules were not applied to them). Likewise for
relations (:mod:`factorgraph_nl.models.demonstrations.relation_candidates`): pieces of the
planner's candidates near, inside and outside the map's landmark regions, labelled by the
judge's rule of each relation, kinds ``"candidate/<relation>+"`` / ``"candidate/<relation>-"``
(the same ``candidate_situations`` and ``candidate_rows`` counts)."""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field

import numpy as np

from factorgraph_nl.models.demonstrations.candidates import (
    CANDIDATE_DT,
    CANDIDATE_VERBS,
    candidate_examples,
)
from factorgraph_nl.models.demonstrations.motion import Router
from factorgraph_nl.models.demonstrations.regions import LandmarkRegion, derive_regions
from factorgraph_nl.models.demonstrations.relation_candidates import relation_candidate_examples
from factorgraph_nl.models.demonstrations.relations import (
    RELATION_DEMONSTRATORS,
    STILL_DEMONSTRATORS,
    random_path,
)
from factorgraph_nl.models.demonstrations.verbs import (
    NEAR_MISSES,
    VERB_DEMONSTRATORS,
    Episode,
    random_motion,
)
from factorgraph_nl.world.entities import Region

__all__ = [
    "RELATION_AMBIGUOUS",
    "VERB_AMBIGUOUS",
    "Corpus",
    "CorpusConfig",
    "RelationExample",
    "VerbExample",
    "generate_corpus",
    "labels_for",
    "positive_kinds",
]

#: verb -> kinds that are neither positive nor negative for it.
VERB_AMBIGUOUS: dict[str, frozenset[str]] = {
    "go": frozenset({"meet"}),
    "meet": frozenset({"go"}),
}
#: verb -> kinds that also count as its positives. "go" is scored against the figure's own
#: end point (the relation says where), so going elsewhere is still a going.
VERB_ALSO: dict[str, frozenset[str]] = {"go": frozenset({"go/elsewhere"})}
#: verb -> its only negative demonstration kinds (the rest are left out): every other
#: demonstrator moves the figure, and a move is a going.
VERB_NEGATIVES: dict[str, frozenset[str]] = {"go": frozenset({"go/stay", "meet/close"})}
#: relation -> kinds that also count as its positives.
RELATION_ALSO: dict[str, frozenset[str]] = {
    "to": frozenset({"into"}),
    "into": frozenset({"to"}),
    "towards": frozenset({"to", "into"}),
    "from": frozenset({"out of"}),
    "in": frozenset({"still/inside"}),
    "near": frozenset({"still/near"}),
}
#: relation -> kinds left out of its negatives (they could be described by it too).
RELATION_AMBIGUOUS: dict[str, frozenset[str]] = {
    "to": frozenset({"in", "still/inside"}),
    "into": frozenset({"in", "still/inside"}),
    "in": frozenset({"to", "into"}),
    "towards": frozenset({"near"}),
    "near": frozenset({"towards", "to", "into", "in", "by", "past", "around", "still/inside"}),
    "by": frozenset({"past", "near", "around", "still/near"}),
    "past": frozenset({"by"}),
    "through": frozenset({"across", "down", "along"}),
    "across": frozenset({"through"}),
    "along": frozenset({"down"}),
    "down": frozenset({"along", "through"}),
    "from": frozenset({"away from"}),
    "away from": frozenset({"from", "out of"}),
    "out of": frozenset({"from", "away from"}),
}


@dataclass(frozen=True)
class CorpusConfig:
    """What to generate.

    Parameters
    ----------
    train_maps, test_map : built-in map names; the test map is held out entirely.
    verb_positives, near_misses, verb_random : examples per training map of each verb, of
        each near-miss kind and of random motion (the test map gets ``test_fraction`` of it).
    relation_positives, relation_random : the same for relations.
    candidate_situations, candidate_rows : planner situations per training map and verb, and
        labelled candidates kept per situation
        (:mod:`factorgraph_nl.models.demonstrations.candidates`).
    dt : seconds per step of the demonstrations (the simulator's 0.1 s).
    seed : the root seed.

    Examples
    --------
    >>> CorpusConfig().test_map
    'tuw-freihaus-eg'
    """

    train_maps: tuple[str, ...] = ("willow", "willow-2010", "aws-small-house")
    test_map: str = "tuw-freihaus-eg"
    verb_positives: int = 110
    near_misses: int = 30
    verb_random: int = 60
    relation_positives: int = 105
    relation_random: int = 120
    candidate_situations: int = 120
    candidate_rows: int = 12
    test_fraction: float = 0.4
    dt: float = 0.1
    seed: int = 0

    def to_dict(self) -> dict:
        """JSON-ready fields.

        Examples
        --------
        >>> CorpusConfig().to_dict()["seed"]
        0
        """
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()}


@dataclass(frozen=True, eq=False)
class VerbExample:
    """One verb example: figure and landmark paths (T, 2), its kind, and its time step.

    ``dt`` is None for demonstrations (the corpus's ``dt``), :data:`.candidates.CANDIDATE_DT`
    for planner candidates.

    Examples
    --------
    >>> walk = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    >>> example = VerbExample("go", walk, np.array([[2.0, 0.0]] * 3), "willow-2010")
    >>> example.figure.shape, example.dt  # dt None: the corpus's time step
    ((3, 2), None)
    """

    kind: str
    figure: np.ndarray
    landmark: np.ndarray
    map: str
    dt: float | None = None


@dataclass(frozen=True, eq=False)
class RelationExample:
    """One relation demonstration: a path (T, 2) against a landmark region.

    Examples
    --------
    >>> region = Region.disc((2.0, 0.0), 0.5)
    >>> example = RelationExample("to", np.array([[0.0, 0.0], [2.0, 0.0]]), region, "willow-2010")
    >>> example.kind, example.path.shape
    ('to', (2, 2))
    """

    kind: str
    path: np.ndarray
    region: Region
    map: str


@dataclass(frozen=True, eq=False)
class Corpus:
    """Every example, with the config and the derived landmark regions per map.

    Examples
    --------
    >>> walk = np.array([[0.0, 0.0], [1.0, 0.0]])
    >>> verbs = (VerbExample("go", walk, walk[-1:].repeat(2, axis=0), "willow-2010"),)
    >>> relations = (RelationExample("to", walk, Region.disc((1.0, 0.0), 0.5), "willow-2010"),)
    >>> Corpus(CorpusConfig(), verbs, relations).counts()
    {'go': {'willow-2010': 1}, 'to': {'willow-2010': 1}}
    """

    config: CorpusConfig
    verbs: tuple[VerbExample, ...]
    relations: tuple[RelationExample, ...]
    regions: dict[str, list[dict]] = field(default_factory=dict)

    def counts(self) -> dict[str, dict[str, int]]:
        """kind -> map -> number of examples (verbs and relations together).

        Examples
        --------
        >>> tiny = generate_corpus(_tiny_config())
        >>> tiny.counts()["follow"]["willow-2010"]
        3
        """
        table: dict[str, dict[str, int]] = {}
        for example in (*self.verbs, *self.relations):
            row = table.setdefault(example.kind, {})
            row[example.map] = row.get(example.map, 0) + 1
        return table


def positive_kinds(kind: str, name: str) -> frozenset[str]:
    """The demonstrator kinds that are positives of verb or relation ``name``.

    Examples
    --------
    >>> sorted(positive_kinds("relation", "towards"))
    ['into', 'to', 'towards']
    """
    table = RELATION_ALSO if kind == "relation" else VERB_ALSO
    return frozenset({name}) | table.get(name, frozenset())


def labels_for(kind: str, name: str, example_kinds: list[str]) -> np.ndarray:
    """1 positive, 0 negative, -1 left out, for each example kind.

    Examples
    --------
    >>> labels_for("verb", "go", ["go", "meet", "follow", "go/stay"]).tolist()
    [1, -1, -1, 0]
    >>> labels_for("verb", "avoid", ["candidate/avoid+", "candidate/avoid-", "candidate/meet+"])
    array([ 1,  0, -1])
    """
    positives = positive_kinds(kind, name)
    table = VERB_AMBIGUOUS if kind == "verb" else RELATION_AMBIGUOUS
    ambiguous = table.get(name, frozenset())

    def label(k: str) -> int:
        if k.startswith("candidate/"):
            verb, sign = k[len("candidate/") : -1], k[-1]
            return -1 if verb != name else int(sign == "+")
        if k in positives:
            return 1
        if k in ambiguous or (only is not None and k not in only):
            return -1
        return 0

    only = VERB_NEGATIVES.get(name) if kind == "verb" else None
    return np.array([label(k) for k in example_kinds])


def _stream(seed: int, map_name: str, kind: str) -> np.random.Generator:
    return np.random.default_rng([seed, zlib.crc32(map_name.encode()), zlib.crc32(kind.encode())])


def _draw(count: int, make, rng, attempts: int = 40):
    out = []
    for _ in range(count * attempts):
        if len(out) >= count:
            break
        result = make(rng)
        if result is not None:
            out.append(result)
    return out


def _map_examples(config: CorpusConfig, map_name: str, fraction: float, progress=None):
    from factorgraph_nl.world import load_world

    world = load_world(map_name)
    router = Router(world.roadmap)
    episode = Episode(router, config.dt)

    def n(value: int) -> int:
        return max(1, round(value * fraction))

    verbs: list[VerbExample] = []
    kinds = [(k, f, config.verb_positives) for k, f in VERB_DEMONSTRATORS.items()]
    kinds += [(k, f, config.near_misses) for k, (_, f) in NEAR_MISSES.items()]
    kinds += [("random", random_motion, config.verb_random)]
    for kind, function, count in kinds:
        rng = _stream(config.seed, map_name, kind)
        for figure, landmark in _draw(n(count), lambda r, f=function: f(r, episode), rng):
            verbs.append(VerbExample(kind, figure, landmark, map_name))
        if progress is not None:
            progress.update(1)
    for verb in CANDIDATE_VERBS:
        rng = _stream(config.seed, map_name, f"candidates {verb}")
        rows = candidate_examples(
            world, router, rng, verb, n(config.candidate_situations), config.candidate_rows
        )
        for figure, landmark, label in rows:
            kind = f"candidate/{verb}{'+' if label else '-'}"
            verbs.append(VerbExample(kind, figure, landmark, map_name, CANDIDATE_DT))
        if progress is not None:
            progress.update(1)

    regions = derive_regions(world, router, _stream(config.seed, map_name, "regions"))
    relations: list[RelationExample] = []
    rel_kinds = [(k, f, config.relation_positives) for k, f in RELATION_DEMONSTRATORS.items()]
    rel_kinds += [("random path", random_path, config.relation_random)]
    rel_kinds += [(k, f, config.relation_random // 2) for k, f in STILL_DEMONSTRATORS.items()]
    for kind, function, count in rel_kinds:
        rng = _stream(config.seed, map_name, f"relation {kind}")

        def make(r, f=function):
            landmark: LandmarkRegion = regions[int(r.integers(len(regions)))]
            path = f(r, episode, landmark)
            return None if path is None or len(path) < 2 else (path, landmark.region)

        for path, region in _draw(n(count), make, rng):
            relations.append(RelationExample(kind, path, region, map_name))
        if progress is not None:
            progress.update(1)
    rng = _stream(config.seed, map_name, "relation candidates")
    rows = relation_candidate_examples(
        world, router, regions, rng, n(config.candidate_situations), config.candidate_rows
    )
    for relation, piece, landmark, label in rows:
        kind = f"candidate/{relation}{'+' if label else '-'}"
        relations.append(RelationExample(kind, piece, landmark.region, map_name))
    if progress is not None:
        progress.update(1)
    return verbs, relations, [r.to_dict() for r in regions]


def generate_corpus(config: CorpusConfig = CorpusConfig(), *, progress: bool = False) -> Corpus:
    """Generate the whole corpus (training maps, then the held-out map).

    Examples
    --------
    >>> corpus = generate_corpus(_tiny_config())
    >>> sorted({e.map for e in corpus.verbs})
    ['aws-small-house', 'willow-2010']
    >>> bool(generate_corpus(_tiny_config()).verbs[5].figure.sum() == corpus.verbs[5].figure.sum())
    True
    """
    maps = [(m, 1.0) for m in config.train_maps] + [(config.test_map, config.test_fraction)]
    bar = None
    if progress:
        from tqdm import tqdm

        total = len(maps) * (
            len(VERB_DEMONSTRATORS)
            + len(NEAR_MISSES)
            + 2
            + len(CANDIDATE_VERBS)
            + 1
            + len(RELATION_DEMONSTRATORS)
            + len(STILL_DEMONSTRATORS)
        )
        bar = tqdm(total=total, desc="demonstrations", unit="kind", leave=False)
    verbs, relations, regions = [], [], {}
    for map_name, fraction in maps:
        v, r, reg = _map_examples(config, map_name, fraction, bar)
        verbs += v
        relations += r
        regions[map_name] = reg
    if bar is not None:
        bar.close()
    return Corpus(config, tuple(verbs), tuple(relations), regions)


def _tiny_config() -> CorpusConfig:
    """A corpus small enough for doctests and unit tests."""
    return CorpusConfig(
        train_maps=("willow-2010",),
        test_map="aws-small-house",
        verb_positives=3,
        near_misses=1,
        verb_random=1,
        relation_positives=3,
        relation_random=2,
        candidate_situations=1,
        candidate_rows=4,
        test_fraction=0.5,
    )
