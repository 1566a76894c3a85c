"""``fgnl train`` for the models: corpus -> features -> classifiers -> parameter files.

:func:`train` generates the demonstration corpus (:mod:`.demonstrations`), computes the
features the learned families use, fits both classifiers per verb and relation on the
training maps, ships the one with the lower log loss in leave-one-map-out cross-validation over
the training maps, and writes ``verbs.json``, ``relations.json`` and
``training_report.json`` (corpus
sizes, held-out log losses and AUCs on the held-out map, derived landmark regions). Same
config and seed, same bytes.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from factorgraph_nl.models.classifiers import CLASSIFIER_KINDS, fit_classifier, log_loss, roc_auc
from factorgraph_nl.models.demonstrations import CorpusConfig, generate_corpus, labels_for
from factorgraph_nl.models.features import VerbFeatureConfig, verb_feature_names, verb_features
from factorgraph_nl.models.geometry import relation_feature_names, relation_features
from factorgraph_nl.models.learned import (
    OWN_END,
    RELATION_FILE,
    RELATIONS,
    VERB_FILE,
    VERBS,
    resample_in_time,
)
from factorgraph_nl.models.paramfile import params_dir, write_params

__all__ = [
    "FEATURE_DT",
    "SEGMENT_POINTS",
    "relation_columns",
    "relation_matrix",
    "train",
    "train_models",
    "verb_matrix",
]

#: Time step (s) the verb features are computed at (the grounding graph's default step).
FEATURE_DT = 1.0
#: Points a relation path is resampled to by arc length (the graph's segment_points).
SEGMENT_POINTS = 16
#: The paper's features with temporal thirds (the configuration of the first shipped models).
VERB_CONFIG = VerbFeatureConfig(temporal_thirds=True)
#: Per verb. Avoid, meet and bring add the extremes (ever / at the end) and put IsClose at
#: the distance the judge uses (docs/judge.md): 2.5 m to avoid, 1.5 m to reach for meet and
#: bring. Go and follow keep :data:`VERB_CONFIG` (follow measured worse in closed loop with
#: IsClose at 4 m).
VERB_CONFIGS: dict[str, VerbFeatureConfig] = {
    "go": VERB_CONFIG,
    "follow": VERB_CONFIG,
    **{
        name: VerbFeatureConfig(temporal_thirds=True, extremes=True, close_distance=close)
        for name, close in (("meet", 1.5), ("avoid", 2.5), ("bring", 1.5))
    },
}


#: relation -> the relation features its models are fitted on, where not all of them (the
#: Table 2 ones, :data:`~factorgraph_nl.models.geometry.TABLE2_FEATURE_NAMES`, and the
#: judge's, :data:`~factorgraph_nl.models.geometry.JUDGE_FEATURE_NAMES`).
RELATION_FEATURES: dict[str, tuple[str, ...]] = {}

#: verb -> what its landmark is in training and scoring, where not the example's own.
VERB_LANDMARKS: dict[str, str] = {"go": OWN_END}


def verb_matrix(
    examples,
    dt: float,
    *,
    visibility_of=None,
    config: VerbFeatureConfig = VERB_CONFIG,
    own_end: bool = False,
) -> np.ndarray:
    """Verb features (N, F) of verb examples, resampled to :data:`FEATURE_DT`.

    ``dt`` is the step of the examples that do not carry their own (``VerbExample.dt``);
    ``visibility_of(map_name)`` gives the IsVisible object of a map (None: always visible).
    ``own_end`` replaces each landmark by the figure's own end point (and sees it always),
    as the learned family does for such a model.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.corpus import _tiny_config
    >>> corpus = generate_corpus(_tiny_config())
    >>> verb_matrix(corpus.verbs[:3], 0.1).shape
    (3, 34)
    >>> verb_matrix(corpus.verbs[:3], 0.1, config=VERB_CONFIGS["avoid"]).shape
    (3, 46)
    """
    rows = np.zeros((len(examples), len(verb_feature_names(config))))
    by_map: dict[str, list[int]] = {}
    for i, example in enumerate(examples):
        by_map.setdefault(example.map, []).append(i)
    for map_name, indices in by_map.items():
        figures, landmarks = [], []
        for i in indices:
            pair = np.stack([examples[i].figure, examples[i].landmark])
            own = examples[i].dt if getattr(examples[i], "dt", None) is not None else dt
            if own_end:
                pair[1] = pair[0][-1]
            resampled = resample_in_time(pair, own, FEATURE_DT)
            figures.append(resampled[0])
            landmarks.append(resampled[1])
        lengths = np.array([len(f) for f in figures])
        longest = lengths.max()

        def pad(p: np.ndarray, longest: int = int(longest)) -> np.ndarray:
            return np.concatenate([p, np.repeat(p[-1:], longest - len(p), 0)])

        visibility = visibility_of(map_name) if visibility_of and not own_end else None
        rows[indices] = verb_features(
            np.stack([pad(f) for f in figures]),
            np.stack([pad(p) for p in landmarks]),
            dt=FEATURE_DT,
            visibility=visibility,
            config=config,
            lengths=lengths,
        )
    return rows


def _verb_matrices(examples, dt: float, visibility_of) -> dict[str, np.ndarray]:
    """Verb name -> the features of every example under that verb's configuration."""
    by_config: dict[tuple, np.ndarray] = {}
    for name in VERBS:
        key = (VERB_CONFIGS[name], VERB_LANDMARKS.get(name) == OWN_END)
        if key not in by_config:
            by_config[key] = verb_matrix(
                examples, dt, visibility_of=visibility_of, config=key[0], own_end=key[1]
            )
    return {
        name: by_config[(VERB_CONFIGS[name], VERB_LANDMARKS.get(name) == OWN_END)] for name in VERBS
    }


def relation_matrix(examples) -> np.ndarray:
    """Relation features (N, G): each path resampled to :data:`SEGMENT_POINTS` by arc length.

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.corpus import _tiny_config
    >>> relation_matrix(generate_corpus(_tiny_config()).relations[:2]).shape
    (2, 40)
    """
    from factorgraph_nl.world.paths import whole_pieces

    rows = np.zeros((len(examples), len(relation_feature_names())))
    # Rows are independent: batch the paths of one region and length together.
    groups: dict[tuple[int, int], list[int]] = {}
    for i, example in enumerate(examples):
        groups.setdefault((id(example.region), len(example.path)), []).append(i)
    for indices in groups.values():
        region = examples[indices[0]].region
        paths = whole_pieces(np.stack([examples[i].path for i in indices]), SEGMENT_POINTS)
        rows[indices] = relation_features(paths, region.polygon, region.centroid)
    return rows


def relation_columns(name: str) -> np.ndarray:
    """The columns of :func:`relation_matrix` relation ``name`` is fitted on.

    Examples
    --------
    >>> len(relation_columns("to")) == len(relation_feature_names())
    True
    """
    wanted = RELATION_FEATURES.get(name, relation_feature_names())
    return np.array([relation_feature_names().index(f) for f in wanted], dtype=np.int64)


def _columns_of(model) -> np.ndarray:
    # A relation model reads the columns it was fitted on (older files: Table 2 only).
    names = relation_feature_names()
    return np.array([names.index(f) for f in model.feature_names], dtype=np.int64)


def _finite(value: float) -> float | None:
    """Rounded, or None where undefined (no positives or negatives on the held-out map)."""
    return round(value, 6) if np.isfinite(value) else None


def _or_inf(value: float | None) -> float:
    return np.inf if value is None else value


def _map_cross_validation(x, labels, maps, train_rows, train_maps, classifier, names) -> float:
    """Mean log loss on each training map of the model fitted on the other training maps."""
    losses = []
    for held in train_maps:
        fit_rows = train_rows & (maps != held)
        rows = train_rows & (maps == held)
        if rows.any() and len(set(labels[fit_rows])) == 2:
            model = fit_classifier(classifier, x[fit_rows], labels[fit_rows], names)
            losses.append(log_loss(model.predict_log_proba(x[rows]), labels[rows]))
    return float(np.mean(losses)) if losses else float("inf")


def _fit_one(x, kinds, maps, kind, name, train_maps, test_map, seed, feature_names):
    labels = labels_for(kind, name, kinds)
    usable = labels >= 0
    train_rows = usable & np.isin(maps, train_maps)
    test_rows = usable & (maps == test_map)
    if len(set(labels[train_rows].tolist())) < 2:
        from factorgraph_nl.errors import FgnlError

        raise FgnlError(
            f"the training maps have no positive and negative examples of {kind}",
            value=name,
            fix="generate more demonstrations (CorpusConfig counts) or add a training map",
        )
    entry: dict = {}
    report: dict = {
        "train_positives": int((labels[train_rows] == 1).sum()),
        "train_negatives": int((labels[train_rows] == 0).sum()),
        "test_positives": int((labels[test_rows] == 1).sum()),
        "test_negatives": int((labels[test_rows] == 0).sum()),
    }
    for classifier in CLASSIFIER_KINDS:
        val_loss = _map_cross_validation(
            x, labels, maps, train_rows, train_maps, classifier, feature_names
        )
        model = fit_classifier(classifier, x[train_rows], labels[train_rows], feature_names)
        held = model.predict_log_proba(x[test_rows])
        report[classifier] = {
            "cross_validation_log_loss": _finite(val_loss),
            "held_out_log_loss": _finite(log_loss(held, labels[test_rows])),
            "held_out_auc": _finite(roc_auc(held[:, 1], labels[test_rows])),
        }
        entry[classifier] = model.to_dict()
    losses = {c: _or_inf(report[c]["cross_validation_log_loss"]) for c in CLASSIFIER_KINDS}
    entry["shipped"] = min(CLASSIFIER_KINDS, key=lambda c: (losses[c], c))
    report["shipped"] = entry["shipped"]
    return entry, report


def train_models(config: CorpusConfig | None = None, *, progress: bool = True):
    """Fit every verb and relation model; returns (verb payload, relation payload, report).

    Examples
    --------
    >>> from factorgraph_nl.models.demonstrations.corpus import _tiny_config
    >>> verbs, relations, report = train_models(_tiny_config(), progress=False)
    >>> sorted(verbs["models"]) == sorted(VERBS)
    True
    >>> verbs["models"]["go"]["shipped"] in CLASSIFIER_KINDS
    True
    """
    from factorgraph_nl.world import load_world

    config = config or CorpusConfig()
    corpus = generate_corpus(config, progress=progress)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=2 + len(VERBS) + len(RELATIONS), desc="models", unit="step", leave=False)
    visibility_of = lambda name: load_world(name).visibility  # noqa: E731
    verb_rows = _verb_matrices(corpus.verbs, config.dt, visibility_of)
    rel_rows = relation_matrix(corpus.relations)
    if bar is not None:
        bar.update(2)
    train_maps, test_map = list(config.train_maps), config.test_map
    verb_kinds = [e.kind for e in corpus.verbs]
    verb_maps = np.array([e.map for e in corpus.verbs])
    rel_kinds = [e.kind for e in corpus.relations]
    rel_maps = np.array([e.map for e in corpus.relations])
    rel_names = relation_feature_names()
    verb_models, rel_models, report = {}, {}, {"verbs": {}, "relations": {}}
    for name in VERBS:
        verb_models[name], report["verbs"][name] = _fit_one(
            verb_rows[name],
            verb_kinds,
            verb_maps,
            "verb",
            name,
            train_maps,
            test_map,
            config.seed,
            verb_feature_names(VERB_CONFIGS[name]),
        )
        verb_models[name]["feature_config"] = VERB_CONFIGS[name].__dict__.copy()
        if name in VERB_LANDMARKS:
            verb_models[name]["landmark"] = VERB_LANDMARKS[name]
        if bar is not None:
            bar.update(1)
    for name in RELATIONS:
        columns = relation_columns(name)
        rel_models[name], report["relations"][name] = _fit_one(
            rel_rows[:, columns],
            rel_kinds,
            rel_maps,
            "relation",
            name,
            train_maps,
            test_map,
            config.seed,
            tuple(rel_names[c] for c in columns),
        )
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    corpus_info = {"config": config.to_dict(), "counts": corpus.counts()}
    verb_payload = {
        "feature_dt": FEATURE_DT,
        "feature_config": VERB_CONFIG.__dict__.copy(),
        "corpus": corpus_info["config"],
        "models": verb_models,
    }
    rel_payload = {
        "segment_points": SEGMENT_POINTS,
        "corpus": corpus_info["config"],
        "models": rel_models,
    }
    report["corpus"] = corpus_info
    report["regions"] = corpus.regions
    return verb_payload, rel_payload, report


def train(
    *,
    out_dir: str | Path | None = None,
    config: CorpusConfig | None = None,
    seed: int = 0,
    progress: bool = True,
) -> list[Path]:
    """Regenerate ``verbs.json``, ``relations.json`` and ``training_report.json``.

    Into the package (no ``out_dir``) it also rebuilds ``object_rooms.json`` when the
    third-party source data is at hand (see :func:`_shared_data`).

    Examples
    --------
    >>> import tempfile
    >>> from factorgraph_nl.models.demonstrations.corpus import _tiny_config
    >>> paths = train(out_dir=tempfile.mkdtemp(), config=_tiny_config(), progress=False)
    >>> [p.name for p in paths]
    ['verbs.json', 'relations.json', 'training_report.json']
    """
    config = replace(config or CorpusConfig(), seed=seed) if seed else (config or CorpusConfig())
    target = Path(out_dir) if out_dir is not None else params_dir()
    target.mkdir(parents=True, exist_ok=True)
    verbs, relations, report = train_models(config, progress=progress)
    written = [
        write_params(target / VERB_FILE, "verb-models", verbs),
        write_params(target / RELATION_FILE, "relation-models", relations),
        write_params(target / "training_report.json", "training-report", report),
    ]
    source = _shared_data()
    if source is not None and out_dir is None:
        from factorgraph_nl.models.object_rooms import write_table

        written.append(write_table(target, source))
    return written


def _shared_data() -> Path | None:
    """The third-party data folder the object-room table is derived from, if present.

    ``FGNL_SHARED_DATA``, else ``../shared/data`` beside the source tree (see
    :func:`factorgraph_nl.fileio.shared_data.shared_data_dir`); a user's install has neither and
    keeps
    the shipped table.
    """
    from factorgraph_nl.fileio.shared_data import shared_data_dir

    return shared_data_dir("housekeep-object-room")


def held_out_scores(directory: str | Path | None = None) -> dict[str, dict]:
    """Scores of every shipped model on the held-out map, for ROC curves (``fgnl roc``).

    Regenerates the held-out part of the corpus the files were trained with (its streams are
    seeded per map, so it is the same data) and returns, per model name, the labels, both
    classifiers' ``log p(True)`` and which one is shipped.

    Examples
    --------
    >>> scores = held_out_scores()   # doctest: +SKIP
    >>> sorted(scores["follow"])     # doctest: +SKIP
    ['group', 'labels', 'logistic', 'naive_bayes', 'shipped']
    """
    from factorgraph_nl.models.classifiers import classifier_from_dict
    from factorgraph_nl.models.paramfile import read_params
    from factorgraph_nl.world import load_world

    folder = Path(directory) if directory is not None else params_dir()
    verbs = read_params(folder / VERB_FILE, "verb-models")
    relations = read_params(folder / RELATION_FILE, "relation-models")
    stored = dict(verbs["corpus"])
    stored["train_maps"] = ()
    config = CorpusConfig(**{k: tuple(v) if isinstance(v, list) else v for k, v in stored.items()})
    corpus = generate_corpus(config)
    visibility_of = lambda m: load_world(m).visibility  # noqa: E731
    verb_rows = {
        name: verb_matrix(
            corpus.verbs,
            config.dt,
            visibility_of=visibility_of,
            config=VerbFeatureConfig(**entry.get("feature_config", verbs["feature_config"])),
            own_end=entry.get("landmark") == OWN_END,
        )
        for name, entry in verbs["models"].items()
    }
    rel_rows = relation_matrix(corpus.relations)
    out: dict[str, dict] = {}
    for group, payload, matrices, examples in (
        ("verb", verbs, verb_rows, corpus.verbs),
        ("relation", relations, None, corpus.relations),
    ):
        for name, entry in payload["models"].items():
            x = matrices[name] if matrices is not None else rel_rows
            labels = labels_for(group, name, [e.kind for e in examples])
            rows = labels >= 0
            result = {"group": group, "labels": labels[rows], "shipped": entry["shipped"]}
            for classifier in CLASSIFIER_KINDS:
                model = classifier_from_dict(entry[classifier])
                columns = x if matrices is not None else x[:, _columns_of(model)]
                result[classifier] = model.predict_log_proba(columns[rows])[:, 1]
            out[name] = result
    return out
