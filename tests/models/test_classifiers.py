"""The numpy reconstructions equal scikit-learn, and the metrics match hand values."""

import numpy as np
import pytest
from sklearn.linear_model import LogisticRegression
from sklearn.metrics import roc_auc_score
from sklearn.naive_bayes import GaussianNB
from sklearn.preprocessing import StandardScaler

from factorgraph_nl.errors import ModelFileError
from factorgraph_nl.models.classifiers import (
    Logistic,
    NaiveBayes,
    classifier_from_dict,
    fit_classifier,
    log_loss,
    roc_auc,
    roc_curve,
)


@pytest.fixture(scope="module")
def data():
    rng = np.random.default_rng(3)
    x = rng.random((300, 6))
    y = (x[:, 0] + 0.5 * x[:, 3] + rng.normal(0, 0.2, 300) > 0.8).astype(int)
    return x, y, tuple(f"f{i}" for i in range(6))


def test_naive_bayes_equals_sklearn(data):
    x, y, names = data
    ours = NaiveBayes.fit(x, y, names, var_smoothing=1e-3)
    theirs = GaussianNB(var_smoothing=1e-3).fit(x, y)
    np.testing.assert_allclose(ours.predict_log_proba(x), theirs.predict_log_proba(x), atol=1e-9)


def test_logistic_equals_sklearn(data):
    x, y, names = data
    ours = Logistic.fit(x, y, names)
    scaler = StandardScaler().fit(x)
    theirs = LogisticRegression(C=1.0, max_iter=5000).fit(scaler.transform(x), y)
    expected = theirs.predict_log_proba(scaler.transform(x))
    np.testing.assert_allclose(ours.predict_log_proba(x), expected, atol=1e-9)


@pytest.mark.parametrize("kind", ["naive_bayes", "logistic"])
def test_round_trip_through_dict(data, kind):
    x, y, names = data
    model = fit_classifier(kind, x, y, names)
    again = classifier_from_dict(model.to_dict())
    np.testing.assert_array_equal(again.predict_log_proba(x), model.predict_log_proba(x))
    assert again.feature_names == names


def test_bad_parameters_are_model_file_errors(data):
    x, y, names = data
    payload = NaiveBayes.fit(x, y, names).to_dict()
    payload["means"] = [[0.0]]
    with pytest.raises(ModelFileError, match="wrong shape"):
        classifier_from_dict(payload)
    with pytest.raises(ModelFileError, match="unknown classifier kind"):
        classifier_from_dict({"kind": "forest"})
    del payload["variances"]
    with pytest.raises(ModelFileError):
        NaiveBayes.from_dict(payload)


def test_log_loss_by_hand():
    log_proba = np.log(np.array([[0.8, 0.2], [0.25, 0.75]]))
    expected = -(np.log(0.8) + np.log(0.75)) / 2
    assert log_loss(log_proba, np.array([0, 1])) == pytest.approx(expected)


def test_auc_matches_sklearn_with_ties():
    rng = np.random.default_rng(0)
    scores = np.round(rng.random(200), 1)  # many ties
    y = (rng.random(200) < scores).astype(int)
    assert roc_auc(scores, y) == pytest.approx(roc_auc_score(y, scores))
    # Perfect separation, and its mirror.
    assert roc_auc(np.array([0.1, 0.9]), np.array([0, 1])) == 1.0
    assert roc_auc(np.array([0.9, 0.1]), np.array([0, 1])) == 0.0


def test_roc_curve_ends_at_corners():
    fpr, tpr = roc_curve(np.array([0.3, 0.2, 0.9, 0.5]), np.array([0, 1, 1, 0]))
    assert (fpr[0], tpr[0], fpr[-1], tpr[-1]) == (0.0, 0.0, 1.0, 1.0)
    # Trapezoid area under the curve equals the rank AUC (here 0.5: 2 of 4 pairs ordered).
    assert np.trapezoid(tpr, fpr) == pytest.approx(0.5)
