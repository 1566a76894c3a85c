"""Properties of the verb and relation features that must hold for any paths.

Coordinates are drawn on a 1/8 m grid and translations on a 1/4 m grid, so that adding a
translation and taking differences are exact in floating point: features computed from
differences must then be bit-identical, thresholds included.
"""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from factorgraph_nl.models.features import (
    BOOLEAN_NAMES,
    PAPER_FEATURE_NAMES,
    VerbFeatureConfig,
    verb_feature_names,
    verb_features,
)
from factorgraph_nl.models.geometry import relation_feature_names, relation_features

SETTINGS = settings(max_examples=60, deadline=None)
THIRDS = VerbFeatureConfig(temporal_thirds=True)
CONFIGS = st.sampled_from([VerbFeatureConfig(), THIRDS])
DT = st.sampled_from([0.1, 0.25, 0.5, 1.0])


def grid_arrays(shape, low=-64, high=64, step=8):
    return arrays(np.int64, shape, elements=st.integers(low, high)).map(lambda a: a / step)


translations = arrays(np.int64, 2, elements=st.integers(-4000, 4000)).map(lambda a: a / 4)


@st.composite
def path_pairs(draw, max_paths=4, max_steps=20):
    """(figure (N,T,2), landmark (N,T,2) or (T,2), lengths or None)."""
    n_paths = draw(st.integers(1, max_paths))
    n_steps = draw(st.integers(1, max_steps))
    figure = draw(grid_arrays((n_paths, n_steps, 2)))
    shared = draw(st.booleans())
    landmark = draw(grid_arrays((n_steps, 2) if shared else (n_paths, n_steps, 2)))
    lengths = None
    if draw(st.booleans()):
        lengths = np.array(
            draw(st.lists(st.integers(1, n_steps), min_size=n_paths, max_size=n_paths))
        )
    return figure, landmark, lengths


@SETTINGS
@given(path_pairs(), CONFIGS, DT)
def test_verb_features_are_fractions(pair, config, dt):
    figure, landmark, lengths = pair
    out = verb_features(figure, landmark, dt=dt, config=config, lengths=lengths)
    assert out.shape == (len(figure), len(verb_feature_names(config)))
    assert np.all((out >= 0) & (out <= 1))


@SETTINGS
@given(path_pairs(), translations, CONFIGS, DT)
def test_verb_features_ignore_translation(pair, shift, config, dt):
    figure, landmark, lengths = pair
    out = verb_features(figure, landmark, dt=dt, config=config, lengths=lengths)
    moved = verb_features(figure + shift, landmark + shift, dt=dt, config=config, lengths=lengths)
    np.testing.assert_array_equal(moved, out)


@SETTINGS
@given(path_pairs(), st.randoms(use_true_random=False), CONFIGS)
def test_permuting_paths_permutes_verb_rows(pair, random, config):
    figure, landmark, lengths = pair
    order = list(range(len(figure)))
    random.shuffle(order)
    out = verb_features(figure, landmark, dt=0.1, config=config, lengths=lengths)
    permuted = verb_features(
        figure[order],
        landmark if landmark.ndim == 2 else landmark[order],
        dt=0.1,
        config=config,
        lengths=None if lengths is None else lengths[order],
    )
    np.testing.assert_array_equal(permuted, out[order])


@SETTINGS
@given(path_pairs(), DT)
def test_conjunctions_are_bounded_by_their_parents(pair, dt):
    figure, landmark, lengths = pair
    out = verb_features(figure, landmark, dt=dt, lengths=lengths)
    column = dict(zip(PAPER_FEATURE_NAMES, out.T, strict=True))
    for i, first in enumerate(BOOLEAN_NAMES):
        for second in BOOLEAN_NAMES[i + 1 :]:
            both = column[f"{first}_and_{second}"]
            assert np.all(both <= column[first]) and np.all(both <= column[second])
            # ... and at least what the two parents must share (Frechet lower bound).
            assert np.all(both >= column[first] + column[second] - 1 - 1e-12)


# --- relation features --------------------------------------------------------------------

# Shapes on the 1/8 grid: a square, a rectangle, a triangle, an L and a rounded 12-gon.
_ANGLES = np.linspace(0, 2 * np.pi, 12, endpoint=False)
SHAPES = [
    np.array([[0, 0], [2, 0], [2, 2], [0, 2]], dtype=float),
    np.array([[0, 0], [8, 0], [8, 1.5], [0, 1.5]]),
    np.array([[0, 0], [3, 0], [1, 2.5]]),
    np.array([[0, 0], [4, 0], [4, 1], [1, 1], [1, 4], [0, 4]], dtype=float),
    np.round(np.stack([np.cos(_ANGLES), np.sin(_ANGLES)], axis=1) * 2 * 8) / 8,
]


@st.composite
def regions(draw):
    """(polygon, centroid): a shape scaled by a power of two and placed on the grid."""
    shape = SHAPES[draw(st.integers(0, len(SHAPES) - 1))]
    scale = draw(st.sampled_from([0.5, 1.0, 2.0, 4.0]))
    offset = draw(grid_arrays(2, -32, 32))
    polygon = shape * scale + offset
    centroid = draw(grid_arrays(2, -8, 8, step=4)) + polygon.mean(axis=0).round(2)
    return polygon, np.round(centroid * 8) / 8


@st.composite
def path_batches(draw, max_paths=4, max_steps=20):
    n_paths = draw(st.integers(1, max_paths))
    n_steps = draw(st.integers(1, max_steps))
    paths = draw(grid_arrays((n_paths, n_steps, 2), -96, 96))
    lengths = None
    if draw(st.booleans()):
        lengths = np.array(
            draw(st.lists(st.integers(1, n_steps), min_size=n_paths, max_size=n_paths))
        )
    return paths, lengths


@SETTINGS
@given(path_batches(), regions(), translations)
def test_relation_features_ignore_translation(batch, region, shift):
    paths, lengths = batch
    polygon, centroid = region
    out = relation_features(paths, polygon, centroid, lengths=lengths)
    moved = relation_features(paths + shift, polygon + shift, centroid + shift, lengths=lengths)
    np.testing.assert_array_equal(moved, out)


@SETTINGS
@given(path_batches(), regions(), st.randoms(use_true_random=False))
def test_permuting_paths_permutes_relation_rows(batch, region, random):
    paths, lengths = batch
    order = list(range(len(paths)))
    random.shuffle(order)
    out = relation_features(paths, *region, lengths=lengths)
    permuted = relation_features(
        paths[order], *region, lengths=None if lengths is None else lengths[order]
    )
    np.testing.assert_array_equal(permuted, out[order])


FRACTIONS = (
    "closest_approach_position",
    "fraction_inside",
    "fraction_near",
    "straightness",
    "axis_alignment",
    "displacement_axis_alignment",
)
FLAGS = ("starts_inside", "ends_inside", "entered_then_left")
COSINES = (
    "heading_towards_first_half",
    "heading_towards_second_half",
    "heading_towards_overall",
    "centroid_approach_per_length",
)


@SETTINGS
@given(path_batches(), regions())
def test_relation_features_stay_in_their_ranges(batch, region):
    paths, lengths = batch
    out = relation_features(paths, *region, lengths=lengths)
    assert np.isfinite(out).all()
    column = dict(zip(relation_feature_names(), out.T, strict=True))
    tolerance = 1e-9  # triangle inequalities hold up to roundoff
    for name in FRACTIONS:
        assert np.all((column[name] >= -tolerance) & (column[name] <= 1 + tolerance)), name
    for name in COSINES:
        assert np.all(np.abs(column[name]) <= 1 + tolerance), name
    for name in FLAGS:
        assert set(np.unique(column[name])) <= {0.0, 1.0}, name
    assert np.all(
        column["min_distance_m"] <= np.minimum(column["start_distance_m"], column["end_distance_m"])
    )
    assert np.all(column["inside_length_m"] <= column["path_length_m"] + tolerance)
    assert np.all(column["entries"] >= column["entered_then_left"])
    # Ending inside after starting outside needs an entry.
    entered = (column["starts_inside"] == 0) & (column["ends_inside"] == 1)
    assert np.all(column["entries"][entered] >= 1)
