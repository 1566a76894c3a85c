"""The labelled demonstration corpus: verbs and relations on real maps, from a seed.

:func:`generate_corpus` plays demonstrator families on the maps of a :class:`CorpusConfig`
and returns the examples. The training maps get the training families; the held-out map
gets every family, so that a model can be measured on a hand and a building it never saw
(Fig. 3). Verb families: *steady* (:mod:`.steady`) and *reactive* (:mod:`.reactive`).
Relation families: *route*
(:mod:`~factorgraph_nl.models.demonstrations.relations` as drawn) and *corner-cutting*
(the same intents drawn by a hand that cuts corners and drifts, :func:`cut_corners`). Each
demonstration of a person verb is also spoiled into negatives (:mod:`.corruptions`).
Labels come from the demonstrator's intent
(:mod:`~factorgraph_nl.models.demonstrations.labels`). Each (map, family, kind) draws from
its own seeded
stream, so the corpus is deterministic and adding a kind does not change the others.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field

import numpy as np

from factorgraph_nl.models.demonstrations.corruptions import VERB_CORRUPTIONS, corrupt
from factorgraph_nl.models.demonstrations.episode import Episode, random_motion, stay, walk_away
from factorgraph_nl.models.demonstrations.labels import labels_for, positive_kinds
from factorgraph_nl.models.demonstrations.motion import Router, arc_positions, at_arc
from factorgraph_nl.models.demonstrations.reactive import (
    REACTIVE_DEMONSTRATORS,
    REACTIVE_NEAR_MISSES,
)
from factorgraph_nl.models.demonstrations.regions import LandmarkRegion, derive_regions
from factorgraph_nl.models.demonstrations.relation_paths import STILL_DEMONSTRATORS, random_path
from factorgraph_nl.models.demonstrations.relations import RELATION_DEMONSTRATORS
from factorgraph_nl.models.demonstrations.steady import STEADY_DEMONSTRATORS, STEADY_NEAR_MISSES
from factorgraph_nl.world.entities import Region

__all__ = [
    "RELATION_FAMILIES",
    "VERB_FAMILIES",
    "Corpus",
    "CorpusConfig",
    "RelationExample",
    "VerbExample",
    "cut_corners",
    "generate_corpus",
    "labels_for",
    "positive_kinds",
]

#: verb family -> (verb -> demonstrator, near-miss kind -> (verb, demonstrator)). The
#: steady family also plays the negatives every hand shares (standing still, walking away).
VERB_FAMILIES: dict[str, tuple[dict, dict]] = {
    "steady": (
        STEADY_DEMONSTRATORS,
        {**STEADY_NEAR_MISSES, "go/stay": ("go", stay), "follow/walk-away": ("follow", walk_away)},
    ),
    "reactive": (REACTIVE_DEMONSTRATORS, REACTIVE_NEAR_MISSES),
}
RELATION_FAMILIES: tuple[str, ...] = ("route", "corner-cutting")


@dataclass(frozen=True)
class CorpusConfig:
    """What to generate.

    Parameters
    ----------
    train_maps, test_map : built-in map names; the test map is held out entirely.
    train_families, train_relation_families : the demonstrator families trained on; the
        others are held out (played on the test map only).
    verb_positives, near_misses, corruptions, verb_random : per training map and family,
        examples of each verb, of each near-miss kind, of each (verb, corruption) and of
        random motion (the test map gets ``test_fraction`` of it).
    relation_positives, relation_random : the same for relations.
    dt : seconds per step of the demonstrations (the simulator's 0.1 s).
    seed : the root seed.

    Examples
    --------
    >>> CorpusConfig().test_map, CorpusConfig().train_families
    ('tuw-freihaus-eg', ('steady',))
    """

    train_maps: tuple[str, ...] = ("willow", "willow-2010", "aws-small-house")
    test_map: str = "tuw-freihaus-eg"
    train_families: tuple[str, ...] = ("steady",)
    train_relation_families: tuple[str, ...] = ("route",)
    verb_positives: int = 110
    near_misses: int = 30
    corruptions: int = 30
    verb_random: int = 60
    relation_positives: int = 105
    relation_random: int = 120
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

    @classmethod
    def from_dict(cls, stored: dict) -> CorpusConfig:
        """The config :meth:`to_dict` wrote (unknown keys ignored).

        Examples
        --------
        >>> CorpusConfig.from_dict(CorpusConfig().to_dict()) == CorpusConfig()
        True
        """
        known = {k: v for k, v in stored.items() if k in cls.__dataclass_fields__}
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in known.items()})


@dataclass(frozen=True, eq=False)
class VerbExample:
    """One verb example: figure and landmark paths (T, 2), its kind, map and demonstrator family.

    ``dt`` is None for the corpus's own time step; recorded demonstrations carry theirs.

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
    family: str = "steady"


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
    family: str = "route"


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


def _stream(seed: int, *names: str) -> np.random.Generator:
    return np.random.default_rng([seed, *(zlib.crc32(n.encode()) for n in names)])


def _draw(count: int, make, rng, attempts: int = 40):
    out = []
    for _ in range(count * attempts):
        if len(out) >= count:
            break
        result = make(rng)
        if result is not None:
            out.append(result)
    return out


def cut_corners(rng: np.random.Generator, path: np.ndarray) -> np.ndarray:
    """The corner-cutting hand: the path smoothed over 0.75-2.25 m, with a slow sideways drift.

    Start and end stay where they were (a still path stays still).

    Examples
    --------
    >>> corner = np.array([[0.0, 0.0], [5.0, 0.0], [5.0, 5.0]])
    >>> cut = cut_corners(np.random.default_rng(0), corner)
    >>> cut[0].tolist(), cut[-1].round(6).tolist()
    ([0.0, 0.0], [5.0, 5.0])
    >>> bool(np.linalg.norm(cut - [5.0, 0.0], axis=1).min() > 0.2)  # the corner is cut
    True
    """
    arc = arc_positions(path)
    if arc[-1] < 0.5:
        return path
    dense = at_arc(path, np.linspace(0.0, arc[-1], max(3, int(arc[-1] / 0.25) + 1)))
    half = int(rng.integers(1, 5))
    padded = np.concatenate([np.repeat(dense[:1], half, 0), dense, np.repeat(dense[-1:], half, 0)])
    kernel = np.ones(2 * half + 1) / (2 * half + 1)
    smooth = np.stack([np.convolve(padded[:, i], kernel, mode="valid") for i in (0, 1)], 1)
    tangent = np.gradient(smooth, axis=0)
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], 1)
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-9)
    phase = np.linspace(0.0, np.pi, len(smooth))
    drift = rng.uniform(0.05, 0.3) * np.sin(phase * rng.integers(1, 3)) * np.sin(phase)
    smooth = smooth + drift[:, None] * normal
    smooth[0], smooth[-1] = path[0], path[-1]
    return smooth


def _verb_examples(config, map_name, episode, family, fraction, progress=None):
    """Every verb example of one family on one map, with its spoiled copies."""

    def n(value: int) -> int:
        return max(1, round(value * fraction))

    demonstrators, near_misses = VERB_FAMILIES[family]
    out: list[VerbExample] = []
    kinds = [(k, f, config.verb_positives) for k, f in demonstrators.items()]
    kinds += [(k, f, config.near_misses) for k, (_, f) in near_misses.items()]
    kinds += [("random", random_motion, config.verb_random)]
    for kind, function, count in kinds:
        rng = _stream(config.seed, map_name, family, kind)
        for figure, landmark in _draw(n(count), lambda r, f=function: f(r, episode), rng):
            out.append(VerbExample(kind, figure, landmark, map_name, None, family))
        if progress is not None:
            progress.update(1)
    people = [e.landmark for e in out if e.kind in demonstrators and e.kind != "go"]
    for verb, names in VERB_CORRUPTIONS.items():
        shown = [e for e in out if e.kind == verb]
        for name in names:
            kind = f"{verb}~{name}"
            rng = _stream(config.seed, map_name, family, kind)
            made = 0
            for _ in range(n(config.corruptions) * 4 if shown else 0):
                if made >= n(config.corruptions):
                    break
                source = shown[int(rng.integers(len(shown)))]
                other = people[int(rng.integers(len(people)))]
                spoiled = corrupt(rng, name, source.figure, source.landmark, config.dt, other)
                if spoiled is not None:
                    out.append(VerbExample(kind, *spoiled, map_name, None, family))
                    made += 1
    return out


def _relation_examples(config, map_name, episode, regions, family, fraction, progress=None):
    def n(value: int) -> int:
        return max(1, round(value * fraction))

    out: list[RelationExample] = []
    kinds = [(k, f, config.relation_positives) for k, f in RELATION_DEMONSTRATORS.items()]
    kinds += [("random path", random_path, config.relation_random)]
    kinds += [(k, f, config.relation_random // 2) for k, f in STILL_DEMONSTRATORS.items()]
    for kind, function, count in kinds:
        rng = _stream(config.seed, map_name, f"relation {kind}")
        hand = _stream(config.seed, map_name, family, f"relation {kind}")

        def make(r, f=function, hand=hand):
            landmark: LandmarkRegion = regions[int(r.integers(len(regions)))]
            path = f(r, episode, landmark)
            if path is None or len(path) < 2:
                return None
            if family == "corner-cutting":
                path = cut_corners(hand, path)
            return path, landmark.region

        for path, region in _draw(n(count), make, rng):
            out.append(RelationExample(kind, path, region, map_name, family))
        if progress is not None:
            progress.update(1)
    return out


def _map_examples(config: CorpusConfig, map_name: str, held_out: bool, progress=None):
    from factorgraph_nl.world import load_world

    world = load_world(map_name)
    episode = Episode(Router(world.roadmap), config.dt)
    fraction = config.test_fraction if held_out else 1.0
    verb_families = list(VERB_FAMILIES) if held_out else list(config.train_families)
    relation_families = RELATION_FAMILIES if held_out else config.train_relation_families
    verbs = []
    for family in verb_families:
        verbs += _verb_examples(config, map_name, episode, family, fraction, progress)
    regions = derive_regions(world, episode.router, _stream(config.seed, map_name, "regions"))
    relations = []
    for family in relation_families:
        relations += _relation_examples(
            config, map_name, episode, regions, family, fraction, progress
        )
    return verbs, relations, [r.to_dict() for r in regions]


def _steps_per_map(config: CorpusConfig, held_out: bool) -> int:
    verb_families = list(VERB_FAMILIES) if held_out else list(config.train_families)
    relation_families = RELATION_FAMILIES if held_out else config.train_relation_families
    verbs = sum(len(VERB_FAMILIES[f][0]) + len(VERB_FAMILIES[f][1]) + 1 for f in verb_families)
    kinds = len(RELATION_DEMONSTRATORS) + 1 + len(STILL_DEMONSTRATORS)
    return verbs + kinds * len(relation_families)


def generate_corpus(config: CorpusConfig = CorpusConfig(), *, progress: bool = False) -> Corpus:
    """Generate the whole corpus (training maps, then the held-out map).

    Examples
    --------
    >>> corpus = generate_corpus(_tiny_config())
    >>> sorted({e.map for e in corpus.verbs})
    ['aws-small-house', 'willow-2010']
    >>> sorted({e.family for e in corpus.verbs if e.map == "aws-small-house"})
    ['reactive', 'steady']
    >>> bool(generate_corpus(_tiny_config()).verbs[5].figure.sum() == corpus.verbs[5].figure.sum())
    True
    """
    maps = [(m, False) for m in config.train_maps] + [(config.test_map, True)]
    bar = None
    if progress:
        from tqdm import tqdm

        total = sum(_steps_per_map(config, held) for _, held in maps)
        bar = tqdm(total=total, desc="demonstrations", unit="kind", leave=False)
    verbs, relations, regions = [], [], {}
    for map_name, held_out in maps:
        v, r, reg = _map_examples(config, map_name, held_out, bar)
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
        corruptions=1,
        verb_random=1,
        relation_positives=3,
        relation_random=2,
        test_fraction=0.5,
    )
