"""Learned verb and relation families, loaded lazily from the shipped parameter files.

Importing this module registers, with ``replace=True`` and under the geometric built-ins'
names and aliases, one family per verb (go, follow, meet, avoid, bring) and per spatial
relation. Each turns its inputs into the features it was trained on (Table 2 verb features
with temporal thirds, configured per model by the ``feature_config`` of its entry in the
parameter file, or relation geometry) and returns ``log p(name = True | features)`` from the
classifier's ``predict_log_proba``. A verb entry with ``"landmark": "own end"`` (go) scores the
figure against its own end point whatever landmark it is given.

Which variant scores is chosen by the ``FGNL_MODELS`` environment variable, read when this
module is imported, or at run time by :func:`use_models`; ``FGNL_MODELS_DIR`` reads the
parameter files from another folder (one ``fgnl train --out-dir`` wrote):

=====================  ====================================================================
``learned``            (default) per model, the classifier with the lower cross-validated
                       log loss (``shipped`` is another name for it)
``logistic``           the calibrated logistic regression for every model
``naive_bayes``        the paper's naive Bayes for every model
``geometric``          the hand-written families of models.verbs / models.relations (a
                       baseline)
``learned_verbs``      the learned verbs with the geometric relations
``learned_relations``  the geometric verbs with the learned relations
=====================  ====================================================================

Every model was trained on demonstrations only (docs/models.md says which): the labels are
the demonstrators' intents. A verb that the parameter file has a model for but that is not
built in (one taught with ``fgnl demonstrate`` and ``fgnl train --demonstrations``) is
registered too, replacing any family declared under its name.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from functools import cache, lru_cache
from pathlib import Path

import numpy as np

from factorgraph_nl.errors import FgnlError, ModelFileError
from factorgraph_nl.models.classifiers import classifier_from_dict
from factorgraph_nl.models.features import VerbFeatureConfig, verb_features
from factorgraph_nl.models.geometry import relation_feature_names, relation_features
from factorgraph_nl.models.pair_features import verb_features_pairs
from factorgraph_nl.models.paramfile import params_dir, read_params
from factorgraph_nl.models.registry import lookup, names, register

__all__ = [
    "DEFAULT_VARIANT",
    "RELATIONS",
    "VARIANTS",
    "VERBS",
    "current_variant",
    "load_models",
    "resample_in_time",
    "use_models",
]

VERBS: tuple[str, ...] = ("go", "follow", "meet", "avoid", "bring")
RELATIONS: tuple[str, ...] = (
    "to",
    "towards",
    "from",
    "away from",
    "past",
    "through",
    "across",
    "along",
    "around",
    "into",
    "out of",
    "in",
    "near",
    "by",
    "down",
)
VARIANTS: tuple[str, ...] = (
    "learned",
    "shipped",
    "logistic",
    "naive_bayes",
    "geometric",
    "learned_verbs",
    "learned_relations",
)
VERB_FILE, RELATION_FILE = "verbs.json", "relations.json"
#: A verb model entry with ``"landmark": OWN_END`` scores the figure against its own end point.
OWN_END = "own end"

_state: dict[str, object] = {"variant": "learned", "dir": None}
_geometric: dict[tuple[str, str], tuple[object, tuple[str, ...]]] = {}


def resample_in_time(paths: np.ndarray, dt: float, target_dt: float) -> np.ndarray:
    """Resample (N, T, 2) paths from step ``dt`` to ``target_dt``, keeping the last state.

    The new steps are ``t_end, t_end - target_dt, ...`` back to the start (linear
    interpolation), so the current and final states are always samples.

    Examples
    --------
    >>> path = np.arange(5.0)[None, :, None].repeat(2, axis=2)   # 0..4 at dt 0.5
    >>> resample_in_time(path, 0.5, 1.0)[0, :, 0].tolist()
    [0.0, 2.0, 4.0]
    """
    paths = np.asarray(paths, dtype=np.float64)
    if abs(dt - target_dt) < 1e-9:
        return paths
    n_steps = paths.shape[1]
    end = (n_steps - 1) * dt
    times = end - target_dt * np.arange(int(np.floor(end / target_dt + 1e-9)) + 1)[::-1]
    position = np.clip(times / dt, 0.0, n_steps - 1)
    low = np.floor(position).astype(int)
    high = np.minimum(low + 1, n_steps - 1)
    frac = (position - low)[None, :, None]
    return paths[:, low] * (1.0 - frac) + paths[:, high] * frac


def _directory() -> Path:
    return Path(_state["dir"]) if _state["dir"] else params_dir()


@lru_cache(maxsize=8)
def _load(directory: str, filename: str, kind: str) -> dict:
    payload = read_params(Path(directory) / filename, kind)
    try:
        models = {
            name: {k: classifier_from_dict(entry[k]) for k in ("naive_bayes", "logistic")}
            | {"shipped": entry["shipped"]}
            for name, entry in payload["models"].items()
        }
    except (KeyError, TypeError) as exc:
        raise ModelFileError(
            "parameter file lacks a model field",
            value=str(exc),
            fix="run fgnl train",
            source=str(Path(directory) / filename),
        ) from None
    return {"payload": payload, "models": models}


def load_models(kind: str) -> dict:
    """The loaded ``"verb"`` or ``"relation"`` parameter file: payload and classifiers.

    Examples
    --------
    >>> sorted(load_models("verb")["models"]) == sorted(VERBS)
    True
    """
    filename = VERB_FILE if kind == "verb" else RELATION_FILE
    return _load(str(_directory()), filename, f"{kind}-models")


def _classifier(kind: str, name: str):
    models = load_models(kind)["models"][name]
    variant = _state["variant"]
    if variant in ("learned", "shipped") or variant not in models:  # or a mix
        variant = models["shipped"]
    return models[variant]


def _verb_config(payload: dict, name: str) -> VerbFeatureConfig:
    # Each model may carry its own configuration (IsClose at the verb's own distance);
    # files without one use the file-wide configuration.
    entry = payload["models"].get(name, {})
    return VerbFeatureConfig(**entry.get("feature_config", payload["feature_config"]))


def _own_end(payload: dict, name: str) -> bool:
    # A model trained with the figure's own end point as its landmark ("go": a going
    # happens; where to is the relation's part, so "go away from / past L" is not pulled
    # to L's centre) ignores the landmark it is given, and the visibility of its own end.
    return payload["models"].get(name, {}).get("landmark") == OWN_END


def _verb_family(name: str) -> Callable:
    def family(figure, landmark, *, dt: float, visibility=None) -> np.ndarray:
        loaded = load_models("verb")
        payload = loaded["payload"]
        figure = np.asarray(figure, dtype=np.float64)
        if _own_end(payload, name):
            landmark, visibility = None, None
        if landmark is None:
            if name != "go":  # a verb about a person with no person: uninformative
                return np.zeros(len(figure))
            landmark = np.broadcast_to(figure[:, -1:], figure.shape)  # go: heading to its end
        landmark = np.broadcast_to(np.asarray(landmark, dtype=np.float64), figure.shape)
        target = float(payload["feature_dt"])
        figure_r = resample_in_time(figure, float(dt), target)
        landmark_r = resample_in_time(landmark, float(dt), target)
        if figure_r.shape[1] < 2:
            figure_r, landmark_r, target = figure, landmark, float(dt)
        features = verb_features(
            figure_r,
            landmark_r,
            dt=target,
            visibility=visibility,
            config=_verb_config(payload, name),
        )
        return _classifier("verb", name).predict_log_proba(features)[:, 1]

    def pairs(figure, landmark, *, dt: float, visibility=None, scratch=None) -> np.ndarray:
        # Every (figure path, landmark path) pair: (A, B), equal to family() on the pairs
        # spelled out, with the per-path work done once per path.
        loaded = load_models("verb")
        payload = loaded["payload"]
        if _own_end(payload, name):  # the same score against every landmark path
            own = family(figure, None, dt=dt)
            return np.repeat(np.asarray(own)[:, None], len(landmark), axis=1)
        target = float(payload["feature_dt"])
        figure_r = resample_in_time(np.asarray(figure, dtype=np.float64), float(dt), target)
        landmark_r = resample_in_time(np.asarray(landmark, dtype=np.float64), float(dt), target)
        a, b = len(figure_r), len(landmark_r)
        if figure_r.shape[1] < 2:
            spelled = family(
                np.repeat(figure, b, axis=0),
                np.tile(landmark, (a, 1, 1)),
                dt=dt,
                visibility=visibility,
            )
            return np.asarray(spelled).reshape(a, b)
        features = verb_features_pairs(
            figure_r,
            landmark_r,
            dt=target,
            visibility=visibility,
            config=_verb_config(payload, name),
            scratch=scratch,
        )
        scores = _classifier("verb", name).predict_log_proba(features.reshape(a * b, -1))
        return scores[:, 1].reshape(a, b)

    family.pairs = pairs
    family.__name__ = family.__qualname__ = f"learned_{name.replace(' ', '_')}"
    family.__doc__ = (
        f'Learned "{name}": log p({name} | Table 2 features) from the trained classifier.\n\n'
        "The paths are resampled to the training time step, turned into the averaged\n"
        "Table 2 booleans with temporal thirds and extremes (IsClose at the verb's own\n"
        "distance), and scored by the shipped classifier."
    )
    return family


def _feature_columns(classifier) -> np.ndarray:
    """Where each feature a relation model was fitted on sits among the relation features.

    A model fitted on a subset (or on the Table 2 features alone, as older parameter files
    were) reads just those columns, in its own order.

    Examples
    --------
    >>> class Model:
    ...     feature_names = ("end_distance_m", "start_distance_m")
    >>> _feature_columns(Model()).tolist()
    [1, 0]
    """
    return _columns(tuple(classifier.feature_names))


@cache
def _columns(fitted: tuple[str, ...]) -> np.ndarray:
    # Worked out once per feature list: the family runs at every re-plan.
    index = {feature: i for i, feature in enumerate(relation_feature_names())}
    unknown = [f for f in fitted if f not in index]
    if unknown:
        raise ModelFileError(
            "relation model uses an unknown feature",
            value=unknown[0],
            choices=relation_feature_names(),
            fix="run fgnl train",
        )
    columns = np.array([index[f] for f in fitted], dtype=np.int64)
    columns.setflags(write=False)
    return columns


def _relation_family(name: str) -> Callable:
    def family(path, landmark) -> np.ndarray:
        path = np.asarray(path, dtype=np.float64)
        features = relation_features(path, landmark.polygon, landmark.centroid)
        classifier = _classifier("relation", name)
        return classifier.predict_log_proba(features[:, _feature_columns(classifier)])[:, 1]

    family.__name__ = family.__qualname__ = f"learned_{name.replace(' ', '_')}"
    family.__doc__ = (
        f'Learned "{name}": log p({name} | path geometry against the landmark region).\n\n'
        "The relation geometry features of the path (resampled by the graph) are scored\n"
        "by the shipped classifier."
    )
    return family


def _aliases_of(kind: str, name: str) -> tuple[str, ...]:
    try:
        old = lookup(kind, name)
    except FgnlError:
        return ()
    return tuple(n for n in names(kind) if n != name and lookup(kind, n) is old)


def _remember_geometric() -> None:
    for kind, group in (("verb", VERBS), ("relation", RELATIONS)):
        for name in group:
            if (kind, name) in _geometric:
                continue
            try:
                family = lookup(kind, name)
            except FgnlError:
                continue
            if not family.function.__name__.startswith("learned_"):
                _geometric[(kind, name)] = (family.function, _aliases_of(kind, name))


def use_models(variant: str, *, directory: str | Path | None = None) -> None:
    """Switch every verb and relation family to ``variant`` (see the module docstring).

    ``directory`` reads the parameter files from another folder (``fgnl train --out-dir``).

    Examples
    --------
    >>> use_models("geometric")
    >>> lookup("verb", "follow").function.__module__
    'factorgraph_nl.models.verbs.follow'
    >>> use_models("learned")
    >>> lookup("verb", "follow").function.__name__
    'learned_follow'
    """
    if variant not in VARIANTS:
        raise FgnlError(
            "unknown model variant",
            value=variant,
            choices=VARIANTS,
            fix="set FGNL_MODELS (or call use_models) with a valid variant",
        )
    _remember_geometric()
    _state["variant"] = variant
    _state["dir"] = str(directory) if directory is not None else None
    for kind, group in (("verb", VERBS), ("relation", RELATIONS)):
        for name in group:
            function, aliases = _geometric.get((kind, name), (None, ()))
            hand = {"geometric", f"learned_{'relations' if kind == 'verb' else 'verbs'}"}
            if variant in hand:
                if function is not None:
                    register(kind, name, function, aliases=aliases, replace=True)
                continue
            maker = _verb_family if kind == "verb" else _relation_family
            register(kind, name, maker(name), aliases=aliases, replace=True)
    if variant not in {"geometric", "learned_relations"}:
        for name in _taught_verbs():
            register("verb", name, _verb_family(name), replace=True)


def _taught_verbs() -> list[str]:
    """Verbs the parameter file has models for beyond the built-in ones."""
    try:
        models = load_models("verb")["models"]
    except FgnlError:
        return []
    return [name for name in models if name not in VERBS]


def current_variant() -> str:
    """The variant in use.

    Examples
    --------
    >>> current_variant() in VARIANTS
    True
    """
    return str(_state["variant"])


#: The variant used when FGNL_MODELS is unset. The models learned from demonstrations alone
#: (``learned``) are not yet as good in closed loop as the hand-written geometric families,
#: whose margins are the planner's own (docs/margins.md): 49/60, 14/18 and 12/18 obeyed on
#: the evaluation, TU Wien and beyond corpora against 60/60, 18/18 and 17/18
#: (docs/models.md). ``FGNL_MODELS=learned`` selects them.
DEFAULT_VARIANT = "geometric"

use_models(
    os.environ.get("FGNL_MODELS", DEFAULT_VARIANT).strip().lower() or DEFAULT_VARIANT,
    directory=os.environ.get("FGNL_MODELS_DIR") or None,
)
