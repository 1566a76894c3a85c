"""Polygon geometry and relation features on hand-made paths and regions."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.path import Path as MplPath

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.models import polygon as polygon_module
from factorgraph_nl.models.geometry import (
    RELATION_FEATURE_NAMES,
    RelationFeatureConfig,
    disc_polygon,
    points_in_polygon,
    region_shape,
    relation_feature_names,
    relation_features,
    signed_distance,
)

UNIT_SQUARE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
SQUARE_2 = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])  # area 4, centre 0
CORRIDOR = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 2.0], [0.0, 2.0]])  # 10 m x 2 m
L_SHAPE = np.array([[0, 0], [4, 0], [4, 1], [1, 1], [1, 4], [0, 4]], dtype=float)


def line(start, end, n_points):
    return np.linspace(start, end, n_points)


def features_of(path, polygon, centroid, **kwargs):
    row = relation_features(np.asarray(path)[None], polygon, centroid, **kwargs)[0]
    return dict(zip(relation_feature_names(), row, strict=True))


# --- polygon primitives -------------------------------------------------------------------


def test_signed_distance_by_hand():
    square = 2 * UNIT_SQUARE  # [0, 2] x [0, 2]
    points = [[1, 1], [3, 1], [3, 3], [1, -0.5], [0.5, 1.0], [2, 1]]
    expected = [-1, 1, np.sqrt(2), 0.5, -0.5, 0.0]
    np.testing.assert_allclose(signed_distance(points, square), expected, atol=1e-12)


def test_concave_polygon_notch_is_outside():
    # The L's notch (2, 2) is outside, 1 m from the inner corner (1, 1)... nearest edge points:
    # (1, 2) on the vertical inner edge and (2, 1) on the horizontal one, both 1 m away.
    inside = points_in_polygon([[0.5, 3.5], [3.5, 0.5], [2, 2], [0.5, 0.5]], L_SHAPE)
    assert inside.tolist() == [True, True, False, True]
    assert signed_distance([[2, 2]], L_SHAPE)[0] == pytest.approx(1.0)


def test_orientation_and_closing_vertex_do_not_matter():
    points = np.random.default_rng(0).uniform(-1, 5, size=(50, 2))
    forward = signed_distance(points, L_SHAPE)
    # Reversed edges project from the other end: equal up to roundoff.
    np.testing.assert_allclose(signed_distance(points, L_SHAPE[::-1]), forward, atol=1e-12)
    closed = np.vstack([L_SHAPE, L_SHAPE[:1]])
    np.testing.assert_array_equal(signed_distance(points, closed), forward)


def _reference_distance(point, polygon):
    """Point-to-segment distance, one segment at a time."""
    best = np.inf
    for a, b in zip(polygon, np.roll(polygon, -1, axis=0), strict=True):
        t = np.clip(np.dot(point - a, b - a) / np.dot(b - a, b - a), 0, 1)
        best = min(best, float(np.linalg.norm(point - (a + t * (b - a)))))
    return best


@pytest.mark.parametrize("n_points", [50, 5000])  # the broadcast and the edge-loop code paths
def test_signed_distance_matches_references(n_points):
    rng = np.random.default_rng(n_points)
    angles = np.sort(rng.uniform(0, 2 * np.pi, 12))
    star = np.stack([np.cos(angles), np.sin(angles)], axis=1) * rng.uniform(1, 3, (12, 1))
    points = rng.uniform(-4, 4, size=(n_points, 2))
    result = signed_distance(points, star)
    inside = MplPath(star).contains_points(points)
    np.testing.assert_array_equal(result < 0, inside)
    sample = slice(0, 50)
    expected = [_reference_distance(p, star) for p in points[sample]]
    np.testing.assert_allclose(np.abs(result[sample]), expected, atol=1e-12)


def test_small_and_large_batches_agree_exactly():
    points = np.random.default_rng(1).uniform(-2, 6, size=(3000, 2))
    large = signed_distance(points, L_SHAPE)
    small = np.concatenate(
        [signed_distance(points[i : i + 1000], L_SHAPE) for i in range(0, 3000, 1000)]
    )
    assert len(points) > polygon_module._SMALL >= 1000
    np.testing.assert_array_equal(large, small)


def test_region_shape_of_a_rectangle():
    shape = region_shape([[0, 0], [4, 0], [4, 1], [0, 1]])
    assert shape.area == pytest.approx(4.0)
    assert shape.radius == pytest.approx(np.sqrt(4 / np.pi))
    np.testing.assert_allclose(shape.centroid, [2.0, 0.5])
    np.testing.assert_allclose(np.abs(shape.major_axis), [1.0, 0.0], atol=1e-12)
    # Second moments 4^2 / 12 and 1^2 / 12: elongation sqrt(16) = 4.
    assert shape.elongation == pytest.approx(4.0)


def test_region_shape_of_a_rotated_rectangle_and_reversed_polygon():
    rotation = np.array([[1, -1], [1, 1]]) / np.sqrt(2)  # 45 degrees
    rectangle = np.array([[0, 0], [4, 0], [4, 1], [0, 1]], dtype=float) @ rotation.T
    for polygon in (rectangle, rectangle[::-1]):
        shape = region_shape(polygon)
        assert shape.area == pytest.approx(4.0)
        assert abs(shape.major_axis @ np.array([1, 1]) / np.sqrt(2)) == pytest.approx(1.0)


def test_disc_polygon_area_tends_to_pi_r_squared():
    # A regular n-gon of circumradius r has area n r^2 sin(2 pi / n) / 2.
    shape = region_shape(disc_polygon([3, 4], 2.0, sides=32))
    assert shape.area == pytest.approx(32 * 4 * np.sin(2 * np.pi / 32) / 2)
    np.testing.assert_allclose(shape.centroid, [3, 4], atol=1e-12)
    assert shape.elongation == pytest.approx(1.0)


@pytest.mark.parametrize(
    ("polygon", "expected"),
    [
        ([[0, 0], [1, 1]], "region_polygon has the wrong shape"),
        ([[0, 0, 0], [1, 0, 0], [1, 1, 0]], "region_polygon has the wrong shape"),
        ([[0, 0], [1, 1], [2, 2]], "region_polygon has zero area"),
        ([[0, 0], [1, np.nan], [1, 1]], "region_polygon has non-finite vertices"),
    ],
)
def test_bad_polygons_are_errors(polygon, expected):
    with pytest.raises(FgnlError, match=expected):
        relation_features(np.zeros((1, 3, 2)), polygon, [0, 0])


def test_bad_paths_and_centroid_are_errors():
    with pytest.raises(FgnlError, match=r"paths has the wrong shape \(3, 2\)"):
        relation_features(np.zeros((3, 2)), UNIT_SQUARE, [0, 0])
    with pytest.raises(FgnlError, match="region_centroid has the wrong shape"):
        relation_features(np.zeros((1, 3, 2)), UNIT_SQUARE, [0, 0, 0])
    with pytest.raises(FgnlError, match="lengths out of range"):
        relation_features(np.zeros((1, 3, 2)), UNIT_SQUARE, [0, 0], lengths=np.array([4]))


# --- relation features --------------------------------------------------------------------


def test_names():
    names = relation_feature_names()
    assert names == RELATION_FEATURE_NAMES and len(set(names)) == len(names)
    out = relation_features(np.zeros((3, 4, 2)), UNIT_SQUARE, [0.5, 0.5])
    assert out.shape == (3, len(names))


def test_straight_across_the_unit_square():
    # x = -1.45 + 0.1 k, k = 0..40, at y = 0.5: inside (0 < x < 1) for k = 15..24.
    x = -1.45 + 0.1 * np.arange(41)
    path = np.stack([x, np.full(41, 0.5)], axis=1)
    row = features_of(path, UNIT_SQUARE, [0.5, 0.5])
    assert row["fraction_inside"] == pytest.approx(10 / 41)  # time inside / total
    assert row["starts_inside"] == 0 and row["ends_inside"] == 0
    assert row["entered_then_left"] == 1 and row["entries"] == 1
    assert row["start_distance_m"] == pytest.approx(1.45)
    assert row["end_distance_m"] == pytest.approx(1.55)
    # Deepest inside: x = 0.45 (k = 19) and x = 0.55, both 0.45 m from the left/right edge.
    assert row["min_distance_m"] == pytest.approx(-0.45)
    assert row["closest_approach_position"] == pytest.approx(1.9 / 4.0)
    assert row["path_length_m"] == pytest.approx(4.0)
    assert row["straightness"] == pytest.approx(1.0)
    # 9 full steps inside plus two half steps: 0.9 + 0.1 = 1.0 m, the square's width.
    assert row["inside_length_m"] == pytest.approx(1.0)
    assert row["inside_length_over_extent"] == pytest.approx(1.0)
    # The chord passes straight through the centroid, at 1.95 / 4 of its length.
    assert row["chord_offset_norm"] == pytest.approx(0.0, abs=1e-12)
    assert row["chord_centroid_position"] == pytest.approx(1.95 / 4.0)
    assert row["region_radius_m"] == pytest.approx(np.sqrt(1 / np.pi))
    assert row["fraction_near"] == pytest.approx(1.0)  # never 2 m from the square


def test_walking_towards_and_away_from_a_square():
    towards = line([-10, 0], [-2, 0], 9)
    away = towards[::-1]
    radius = np.sqrt(4 / np.pi)
    eps = 0.1 * radius
    row = features_of(towards, SQUARE_2, [0, 0])
    assert row["heading_towards_first_half"] == pytest.approx(1.0)
    assert row["heading_towards_second_half"] == pytest.approx(1.0)
    assert row["heading_towards_overall"] == pytest.approx(1.0)
    assert row["centroid_approach_per_length"] == pytest.approx(1.0)
    assert row["log_centroid_distance_ratio"] == pytest.approx(np.log((2 + eps) / (10 + eps)))
    assert row["start_distance_m"] == pytest.approx(9.0)
    assert row["end_distance_m"] == pytest.approx(1.0)
    assert row["end_distance_norm"] == pytest.approx(1.0 / radius)
    assert row["closest_approach_position"] == pytest.approx(1.0)
    assert row["fraction_near"] == pytest.approx(1 / 9)  # only x = -2 is closer than 2 m
    back = features_of(away, SQUARE_2, [0, 0])
    assert back["heading_towards_overall"] == pytest.approx(-1.0)
    assert back["centroid_approach_per_length"] == pytest.approx(-1.0)
    assert back["closest_approach_position"] == 0.0


def test_to_then_back_splits_the_halves():
    # 8 m towards the centroid, then the same 8 m back: halves of the arc length disagree.
    there = line([-10, 0], [-2, 0], 9)
    path = np.vstack([there, there[-2::-1]])
    row = features_of(path, SQUARE_2, [0, 0])
    assert row["heading_towards_first_half"] == pytest.approx(1.0)
    assert row["heading_towards_second_half"] == pytest.approx(-1.0)
    assert row["heading_towards_overall"] == pytest.approx(0.0, abs=1e-12)
    assert row["straightness"] == pytest.approx(0.0)
    assert row["closest_approach_position"] == pytest.approx(0.5)


def test_passing_a_square():
    # y = 3 from x = -10 to 10 in 1 m steps: 2 m from the square over x in [-1, 1]; the
    # first point at that distance is x = -1, 9 m into the 20 m path.
    path = line([-10, 3], [10, 3], 21)
    row = features_of(path, SQUARE_2, [0, 0])
    radius = np.sqrt(4 / np.pi)
    assert row["min_distance_m"] == pytest.approx(2.0)
    assert row["closest_approach_position"] == pytest.approx(9 / 20)
    assert row["chord_centroid_position"] == pytest.approx(0.5)
    assert row["chord_offset_norm"] == pytest.approx(3.0 / radius)
    assert row["fraction_inside"] == 0 and row["entries"] == 0 and row["entered_then_left"] == 0
    # The angle around the centroid goes from atan2(3, -10) to atan2(3, 10), clockwise.
    swept = np.arctan2(3, -10) - np.arctan2(3, 10)
    assert row["turns_around_centroid"] == pytest.approx(swept / (2 * np.pi))


@pytest.mark.parametrize("turns", [0.5, 1.0, 2.0])
def test_circling_the_centroid_sweeps_the_turns(turns):
    angles = np.linspace(0, 2 * np.pi * turns, int(100 * turns) + 1)
    centre = np.array([2.0, 3.0])
    path = centre + 5 * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    row = features_of(path, disc_polygon(centre, 1.0), centre)
    assert row["turns_around_centroid"] == pytest.approx(turns)
    assert row["centroid_distance_cv"] == pytest.approx(0.0, abs=1e-9)
    assert row["heading_towards_overall"] == pytest.approx(0.0, abs=1e-2)
    # The 32-gon's vertices are 1 m out, its edges' midpoints cos(pi / 32) m.
    assert 4.0 <= row["min_distance_m"] <= 5 - np.cos(np.pi / 32) + 1e-9


def test_start_and_end_inside_flags():
    into = features_of(line([-2, 0.5], [0.5, 0.5], 6), UNIT_SQUARE, [0.5, 0.5])
    assert (into["starts_inside"], into["ends_inside"], into["entered_then_left"]) == (0, 1, 0)
    out_of = features_of(line([0.5, 0.5], [3, 0.5], 6), UNIT_SQUARE, [0.5, 0.5])
    assert (out_of["starts_inside"], out_of["ends_inside"], out_of["entries"]) == (1, 0, 0)
    stay = features_of(line([0.2, 0.5], [0.8, 0.5], 4), UNIT_SQUARE, [0.5, 0.5])
    assert (stay["starts_inside"], stay["ends_inside"], stay["fraction_inside"]) == (1, 1, 1)


def test_along_and_across_a_corridor():
    along = features_of(line([0.5, 1], [9.5, 1], 10), CORRIDOR, [5, 1])
    assert along["axis_alignment"] == pytest.approx(1.0)
    assert along["displacement_axis_alignment"] == pytest.approx(1.0)
    assert along["inside_length_over_extent"] == pytest.approx(9 / 10)
    # Second moments 100 / 12 and 4 / 12: elongation 5.
    assert along["region_elongation"] == pytest.approx(5.0)
    # y = -1.25 + 0.5 k: inside for y = 0.25 .. 1.75; 3 full steps + 2 half steps = 2 m.
    across = features_of(line([5, -1.25], [5, 2.75], 9), CORRIDOR, [5, 1])
    assert across["axis_alignment"] == pytest.approx(0.0, abs=1e-12)
    assert across["inside_length_m"] == pytest.approx(2.0)
    assert across["inside_length_over_extent"] == pytest.approx(1.0)


def test_near_distance_is_configurable():
    path = line([-10, 0], [-2, 0], 9)  # 9, 8, ..., 1 m from the square
    near = features_of(path, SQUARE_2, [0, 0], config=RelationFeatureConfig(near_distance=4.5))
    assert near["fraction_near"] == pytest.approx(4 / 9)
    with pytest.raises(FgnlError, match="near_distance must be > 0"):
        RelationFeatureConfig(near_distance=0)


def test_still_and_single_point_paths_are_finite():
    out = relation_features(np.array([[[5.0, 5.0]], [[0.5, 0.5]]]), UNIT_SQUARE, [0.5, 0.5])
    assert np.isfinite(out).all()
    still = relation_features(np.full((1, 10, 2), 3.0), UNIT_SQUARE, [0.5, 0.5])
    assert np.isfinite(still).all()
    row = dict(zip(relation_feature_names(), still[0], strict=True))
    assert (
        row["path_length_m"] == 0 and row["straightness"] == 0 and row["turns_around_centroid"] == 0
    )


def test_masking_with_lengths_equals_truncating():
    rng = np.random.default_rng(5)
    paths = np.cumsum(rng.normal(scale=0.4, size=(5, 40, 2)), axis=1)
    lengths = np.array([40, 1, 2, 17, 33])
    padded = paths.copy()
    for row, length in enumerate(lengths):
        padded[row, length:] = np.nan
    polygon = disc_polygon([0.5, -0.5], 1.5, sides=20)
    masked = relation_features(padded, polygon, [0.5, -0.5], lengths=lengths)
    for row, length in enumerate(lengths):
        alone = relation_features(paths[row : row + 1, :length], polygon, [0.5, -0.5])
        np.testing.assert_allclose(masked[row], alone[0], atol=1e-12)


def test_every_feature_is_finite_on_random_paths():
    rng = np.random.default_rng(6)
    paths = np.cumsum(rng.normal(scale=0.5, size=(200, 30, 2)), axis=1)
    out = relation_features(paths, L_SHAPE, [1.0, 1.0])
    assert np.isfinite(out).all()
