"""Binary classifiers behind the learned verb and relation families, rebuilt from plain numbers.

Two kinds, both fitted with scikit-learn and then reduced to arrays that numpy alone scores
(the shipped files never hold a pickle):

- :class:`NaiveBayes` — the paper's choice (Sec. 4.1): Gaussian naive Bayes over the
  averaged-boolean features. It treats the strongly correlated features as independent, so
  its probabilities are over-confident (docs/inference.md).
- :class:`Logistic` — the calibrated alternative: standardised logistic regression with an
  L2 penalty; its probabilities are fitted by maximum likelihood, so they are calibrated.

Both give ``predict_log_proba(x) -> (N, 2)`` (columns: class 0, class 1), exactly as the
scikit-learn estimators they came from, and round-trip through ``to_dict`` / ``from_dict``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from factorgraph_nl.errors import ModelFileError

__all__ = [
    "CLASSIFIER_KINDS",
    "Logistic",
    "NaiveBayes",
    "classifier_from_dict",
    "fit_classifier",
    "log_loss",
    "roc_auc",
    "roc_curve",
]

CLASSIFIER_KINDS: tuple[str, ...] = ("naive_bayes", "logistic")


def _array(payload: dict, key: str, shape: tuple[int, ...] | None = None) -> np.ndarray:
    try:
        value = np.asarray(payload[key], dtype=np.float64)
    except (KeyError, TypeError, ValueError):
        raise ModelFileError(
            "classifier parameters lack a field", value=key, fix="run fgnl train"
        ) from None
    if shape is not None and value.shape != shape:
        raise ModelFileError(
            f"classifier field {key} has the wrong shape", value=value.shape, fix="run fgnl train"
        )
    return value


def _log_normalise(joint: np.ndarray) -> np.ndarray:
    top = joint.max(axis=1, keepdims=True)
    return joint - (top + np.log(np.exp(joint - top).sum(axis=1, keepdims=True)))


@dataclass(frozen=True, eq=False)
class NaiveBayes:
    """Gaussian naive Bayes: class log-priors (2,), means and variances (2, F).

    Examples
    --------
    >>> x = np.array([[0.0], [0.2], [0.9], [1.0]]); y = np.array([0, 0, 1, 1])
    >>> model = NaiveBayes.fit(x, y, ("f",))
    >>> model.predict_log_proba(np.array([[0.95]])).argmax(axis=1).tolist()
    [1]
    """

    feature_names: tuple[str, ...]
    class_log_prior: np.ndarray
    means: np.ndarray
    variances: np.ndarray
    kind: str = "naive_bayes"

    @classmethod
    def fit(cls, x: np.ndarray, y: np.ndarray, feature_names, var_smoothing: float = 1e-3):
        """Fit with :class:`sklearn.naive_bayes.GaussianNB` and keep its parameters.

        Examples
        --------
        >>> x = np.array([[0.0], [0.2], [0.9], [1.0]]); y = np.array([0, 0, 1, 1])
        >>> model = NaiveBayes.fit(x, y, ("f",))
        >>> model.means.round(3).tolist(), np.exp(model.class_log_prior).tolist()
        ([[0.1], [0.95]], [0.5, 0.5])
        """
        from sklearn.naive_bayes import GaussianNB

        model = GaussianNB(var_smoothing=var_smoothing).fit(x, y)
        return cls(
            tuple(feature_names),
            np.log(model.class_prior_),
            model.theta_.copy(),
            model.var_.copy(),
        )

    def predict_log_proba(self, x: np.ndarray) -> np.ndarray:
        """log p(class | x), (N, 2).

        Examples
        --------
        >>> m = NaiveBayes(("f",), np.log([0.5, 0.5]), np.array([[0.0], [1.0]]), np.ones((2, 1)))
        >>> np.exp(m.predict_log_proba(np.array([[0.5], [3.0]]))).round(3).tolist()
        [[0.5, 0.5], [0.076, 0.924]]
        """
        x = np.asarray(x, dtype=np.float64)
        inverse = 1.0 / self.variances
        # sum_f (x - m)^2 / v  = x^2 . (1/v) - 2 x . (m/v) + sum(m^2/v), one matmul each.
        quad = (x * x) @ inverse.T - 2.0 * x @ (self.means * inverse).T
        quad += (self.means**2 * inverse).sum(axis=1)
        joint = self.class_log_prior - 0.5 * (np.log(2 * np.pi * self.variances).sum(axis=1) + quad)
        return _log_normalise(joint)

    def to_dict(self) -> dict:
        """JSON-ready parameters.

        Examples
        --------
        >>> m = NaiveBayes(("f",), np.log([0.5, 0.5]), np.zeros((2, 1)), np.ones((2, 1)))
        >>> NaiveBayes.from_dict(m.to_dict()).variances.tolist()
        [[1.0], [1.0]]
        """
        return {
            "kind": self.kind,
            "feature_names": list(self.feature_names),
            "class_log_prior": self.class_log_prior.tolist(),
            "means": self.means.tolist(),
            "variances": self.variances.tolist(),
        }

    @classmethod
    def from_dict(cls, payload: dict) -> NaiveBayes:
        """Rebuild from :meth:`to_dict` output (ModelFileError when fields are missing).

        Examples
        --------
        >>> NaiveBayes.from_dict({"feature_names": ["f"], "means": [[0.0], [1.0]]})
        Traceback (most recent call last):
        ...
        factorgraph_nl.errors.ModelFileError: classifier parameters lack a field 'variances'; \
fix: run fgnl train
        """
        names = tuple(payload.get("feature_names", ()))
        f = len(names)
        variances = _array(payload, "variances", (2, f))
        if not (variances > 0).all():
            raise ModelFileError("naive Bayes variances must be positive", fix="run fgnl train")
        return cls(
            names,
            _array(payload, "class_log_prior", (2,)),
            _array(payload, "means", (2, f)),
            variances,
        )


@dataclass(frozen=True, eq=False)
class Logistic:
    """Standardised logistic regression: ``z = ((x - mean) / scale) . coef + intercept``.

    Examples
    --------
    >>> x = np.array([[0.0], [0.2], [0.9], [1.0]]); y = np.array([0, 0, 1, 1])
    >>> model = Logistic.fit(x, y, ("f",))
    >>> np.exp(model.predict_log_proba(x)).sum(axis=1).round(6).tolist()
    [1.0, 1.0, 1.0, 1.0]
    """

    feature_names: tuple[str, ...]
    mean: np.ndarray
    scale: np.ndarray
    coef: np.ndarray
    intercept: float
    kind: str = "logistic"

    @classmethod
    def fit(cls, x: np.ndarray, y: np.ndarray, feature_names, c: float = 1.0):
        """Fit StandardScaler + LogisticRegression (lbfgs) and keep the numbers.

        Examples
        --------
        >>> x = np.array([[0.0], [0.2], [0.9], [1.0]]); y = np.array([0, 0, 1, 1])
        >>> model = Logistic.fit(x, y, ("f",))
        >>> model.mean.round(3).tolist(), bool(model.coef[0] > 0)  # larger f: class 1
        ([0.525], True)
        """
        from sklearn.linear_model import LogisticRegression
        from sklearn.preprocessing import StandardScaler

        scaler = StandardScaler().fit(x)
        model = LogisticRegression(C=c, max_iter=5000).fit(scaler.transform(x), y)
        return cls(
            tuple(feature_names),
            scaler.mean_.copy(),
            scaler.scale_.copy(),
            model.coef_[0].copy(),
            float(model.intercept_[0]),
        )

    def decision(self, x: np.ndarray) -> np.ndarray:
        """The log-odds z of class 1, (N,).

        Examples
        --------
        >>> m = Logistic(("f",), np.zeros(1), np.ones(1), np.array([2.0]), -1.0)
        >>> m.decision(np.array([[0.0], [0.5], [1.0]])).tolist()  # z = 2 f - 1
        [-1.0, 0.0, 1.0]
        """
        x = np.asarray(x, dtype=np.float64)
        return ((x - self.mean) / self.scale) @ self.coef + self.intercept

    def predict_log_proba(self, x: np.ndarray) -> np.ndarray:
        """log p(class | x), (N, 2): ``(-log(1 + e^z), -log(1 + e^-z))``.

        Examples
        --------
        >>> m = Logistic(("f",), np.zeros(1), np.ones(1), np.array([2.0]), -1.0)
        >>> np.exp(m.predict_log_proba(np.array([[0.5], [1.0]]))).round(3).tolist()
        [[0.5, 0.5], [0.269, 0.731]]
        """
        z = self.decision(x)
        return np.stack([-np.logaddexp(0.0, z), -np.logaddexp(0.0, -z)], axis=1)

    def to_dict(self) -> dict:
        """JSON-ready parameters.

        Examples
        --------
        >>> m = Logistic(("f",), np.zeros(1), np.ones(1), np.array([2.0]), -1.0)
        >>> Logistic.from_dict(m.to_dict()).intercept
        -1.0
        """
        return {
            "kind": self.kind,
            "feature_names": list(self.feature_names),
            "mean": self.mean.tolist(),
            "scale": self.scale.tolist(),
            "coef": self.coef.tolist(),
            "intercept": self.intercept,
        }

    @classmethod
    def from_dict(cls, payload: dict) -> Logistic:
        """Rebuild from :meth:`to_dict` output (ModelFileError when fields are missing).

        Examples
        --------
        >>> payload = {"feature_names": ["f"], "mean": [0.0], "scale": [1.0], "coef": [2.0]}
        >>> Logistic.from_dict({**payload, "intercept": -1.0}).coef.tolist()
        [2.0]
        >>> Logistic.from_dict(payload)
        Traceback (most recent call last):
        ...
        factorgraph_nl.errors.ModelFileError: classifier parameters lack a field 'intercept'; \
fix: run fgnl train
        """
        names = tuple(payload.get("feature_names", ()))
        f = len(names)
        return cls(
            names,
            _array(payload, "mean", (f,)),
            _array(payload, "scale", (f,)),
            _array(payload, "coef", (f,)),
            float(_array(payload, "intercept", ())),
        )


def fit_classifier(kind: str, x: np.ndarray, y: np.ndarray, feature_names):
    """Fit a ``"naive_bayes"`` or ``"logistic"`` classifier.

    Examples
    --------
    >>> fit_classifier("logistic", np.array([[0.0], [1.0]]), np.array([0, 1]), ("f",)).kind
    'logistic'
    """
    if kind == "naive_bayes":
        return NaiveBayes.fit(x, y, feature_names)
    if kind == "logistic":
        return Logistic.fit(x, y, feature_names)
    raise ModelFileError("unknown classifier kind", value=kind, choices=CLASSIFIER_KINDS)


def classifier_from_dict(payload: dict):
    """Rebuild either classifier from its ``to_dict`` output.

    Examples
    --------
    >>> m = Logistic(("f",), np.zeros(1), np.ones(1), np.array([2.0]), -1.0)
    >>> classifier_from_dict(m.to_dict()).kind
    'logistic'
    """
    kind = payload.get("kind") if isinstance(payload, dict) else None
    if kind == "naive_bayes":
        return NaiveBayes.from_dict(payload)
    if kind == "logistic":
        return Logistic.from_dict(payload)
    raise ModelFileError(
        "unknown classifier kind", value=kind, choices=CLASSIFIER_KINDS, fix="run fgnl train"
    )


def log_loss(log_proba: np.ndarray, y: np.ndarray, floor: float = -30.0) -> float:
    """Mean negative log-likelihood of the true classes (log-probabilities floored).

    Examples
    --------
    >>> round(log_loss(np.log([[0.5, 0.5], [0.1, 0.9]]), np.array([0, 1])), 4)
    0.3993
    """
    if len(y) == 0:
        return float("nan")
    picked = np.asarray(log_proba)[np.arange(len(y)), np.asarray(y, dtype=int)]
    return float(-np.maximum(picked, floor).mean())


def roc_auc(scores: np.ndarray, y: np.ndarray) -> float:
    """Area under the ROC curve: P(score of a positive > a negative's), ties half.

    Examples
    --------
    >>> roc_auc(np.array([0.1, 0.4, 0.35, 0.8]), np.array([0, 0, 1, 1]))
    0.75
    """
    scores, y = np.asarray(scores, dtype=float), np.asarray(y).astype(bool)
    order = np.argsort(scores, kind="mergesort")
    ranks = np.empty(len(scores))
    sorted_scores = scores[order]
    # Average ranks over ties.
    boundaries = np.flatnonzero(np.diff(sorted_scores)) + 1
    starts = np.concatenate([[0], boundaries])
    ends = np.concatenate([boundaries, [len(scores)]])
    for s, e in zip(starts, ends, strict=True):
        ranks[order[s:e]] = 0.5 * (s + e - 1) + 1
    positives, negatives = y.sum(), (~y).sum()
    if positives == 0 or negatives == 0:
        return float("nan")
    return float((ranks[y].sum() - positives * (positives + 1) / 2) / (positives * negatives))


def roc_curve(scores: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """False- and true-positive rates at every threshold, from (0, 0) to (1, 1).

    Examples
    --------
    >>> fpr, tpr = roc_curve(np.array([0.9, 0.1]), np.array([1, 0]))
    >>> fpr.tolist(), tpr.tolist()
    ([0.0, 0.0, 1.0], [0.0, 1.0, 1.0])
    """
    scores, y = np.asarray(scores, dtype=float), np.asarray(y).astype(bool)
    order = np.argsort(-scores, kind="mergesort")
    scores, y = scores[order], y[order]
    last = np.concatenate([np.flatnonzero(np.diff(scores)), [len(scores) - 1]])
    tp = np.cumsum(y)[last]
    fp = np.cumsum(~y)[last]
    tpr = np.concatenate([[0.0], tp / max(1, y.sum())])
    fpr = np.concatenate([[0.0], fp / max(1, (~y).sum())])
    return fpr, tpr
