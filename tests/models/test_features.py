"""Verb features (Table 2, Eq. 7) on hand-made paths whose values are counted by hand."""

from __future__ import annotations

import numpy as np
import pytest

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.models.features import (
    BOOLEAN_NAMES,
    EXTREME_FEATURE_NAMES,
    PAPER_FEATURE_NAMES,
    TEMPORAL_FEATURE_NAMES,
    VerbFeatureConfig,
    verb_booleans,
    verb_feature_names,
    verb_features,
    window_half_steps,
)

DT = 0.1
THIRDS = VerbFeatureConfig(temporal_thirds=True)
EXTREMES = VerbFeatureConfig(temporal_thirds=True, extremes=True, close_distance=2.5)


def walk(start, velocity, n_steps, dt=DT):
    """Straight walk: position k is start + velocity * k * dt, as a (T, 2) array."""
    k = np.arange(n_steps)[:, None]
    return np.asarray(start, dtype=float) + np.asarray(velocity, dtype=float) * k * dt


def still(xy, n_steps):
    return np.tile(np.asarray(xy, dtype=float), (n_steps, 1))


def named(features_row, config=None):
    return dict(zip(verb_feature_names(config), features_row, strict=True))


class WallVisibility:
    """Line of sight blocked by a wall along x = wall_x; records what it was asked.

    Like the world's Visibility, b_xy is (M, 2) or a single (2,) point.
    """

    def __init__(self, wall_x: float) -> None:
        self.wall_x = wall_x
        self.calls: list[tuple[np.ndarray, np.ndarray]] = []

    def is_visible(self, a_xy: np.ndarray, b_xy: np.ndarray) -> np.ndarray:
        self.calls.append((a_xy.copy(), b_xy.copy()))
        b_x = np.broadcast_to(b_xy, a_xy.shape)[:, 0]
        return (a_xy[:, 0] < self.wall_x) == (b_x < self.wall_x)


def test_names_are_the_paper_21_then_the_temporal_extension():
    names = verb_feature_names()
    assert len(names) == 21 and names == PAPER_FEATURE_NAMES
    assert names[:6] == BOOLEAN_NAMES
    assert "close_and_figure_moving" in names
    assert "landmark_towards_figure_and_figure_towards_landmark" in names
    assert len(set(names)) == 21
    extended = verb_feature_names(THIRDS)
    assert extended[:21] == names and extended[21:] == TEMPORAL_FEATURE_NAMES
    assert "close_first_third" in extended and "close_last_third" in extended


def test_window_half_steps():
    # 1 s window at 10 Hz: 5 steps each side; never less than one step.
    assert window_half_steps(0.1) == 5
    assert window_half_steps(0.2) == 3  # 2.5 rounds half up
    assert window_half_steps(2.0) == 1


def test_walking_towards_a_still_landmark():
    # 1 m/s along +x for 5 s (51 samples); landmark still at x = 6.05.
    # Distance 6.05 - 0.1 k < 2 exactly for k = 41..50: 10 of 51 steps are close.
    figure = walk([0, 0], [1, 0], 51)
    row = named(verb_features(figure[None], still([6.05, 0], 51), dt=DT)[0])
    assert row["figure_moving"] == 1.0
    assert row["figure_towards_landmark"] == 1.0
    assert row["landmark_moving"] == 0.0
    assert row["landmark_towards_figure"] == 0.0
    assert row["visible"] == 1.0  # no visibility given: nothing occludes
    assert row["close"] == pytest.approx(10 / 51)
    assert row["close_and_figure_moving"] == pytest.approx(10 / 51)
    assert row["figure_towards_landmark_and_close"] == pytest.approx(10 / 51)
    assert row["visible_and_figure_moving"] == 1.0
    assert row["landmark_moving_and_figure_moving"] == 0.0


def test_walking_away_from_a_still_landmark():
    # Landmark 0.55 m behind: distance 0.55 + 0.1 k < 2 for k = 0..14, 15 of 51 steps.
    figure = walk([0, 0], [1, 0], 51)
    row = named(verb_features(figure[None], still([-0.55, 0], 51), dt=DT)[0])
    assert row["figure_moving"] == 1.0
    assert row["figure_towards_landmark"] == 0.0
    assert row["close"] == pytest.approx(15 / 51)
    assert row["close_and_figure_moving"] == pytest.approx(15 / 51)


def test_landmark_walking_towards_a_still_figure():
    landmark = walk([10, 0], [-1, 0], 51)
    row = named(verb_features(still([0, 0], 51)[None], landmark, dt=DT)[0])
    assert row["landmark_moving"] == 1.0
    assert row["landmark_towards_figure"] == 1.0
    assert row["figure_moving"] == 0.0
    assert row["figure_towards_landmark"] == 0.0
    assert row["close"] == 0.0  # ends 5 m apart


@pytest.mark.parametrize(("degrees", "towards"), [(0, 1.0), (45, 1.0), (55, 1.0), (70, 0.0)])
def test_towards_needs_an_angle_within_60_degrees(degrees, towards):
    # Landmark 1 km away along +x: the direction to it barely changes while walking 5 m.
    angle = np.radians(degrees)
    figure = walk([0, 0], [np.cos(angle), np.sin(angle)], 51)
    row = named(verb_features(figure[None], still([1000, 0], 51), dt=DT)[0])
    assert row["figure_moving"] == 1.0
    assert row["figure_towards_landmark"] == towards


@pytest.mark.parametrize(("speed", "moving"), [(0.1, 0.0), (0.2, 1.0)])
def test_moving_needs_the_minimum_speed(speed, moving):
    figure = walk([0, 0], [speed, 0], 51)
    row = named(verb_features(figure[None], still([50, 0], 51), dt=DT)[0])
    assert row["figure_moving"] == moving
    assert row["figure_towards_landmark"] == moving


def test_windows_are_clipped_at_the_ends():
    # Moves at 1 m/s for 1 s (steps 0..10), then stands still until step 30. With windows
    # [t-5, t+5] clipped to [0, 30], the window speed is 1 m/s for t <= 5 and
    # 0.1 (min(t+5, 10) - min(t-5, 10)) m/s after: above 0.15 up to t = 13. 14 of 31 steps.
    x = np.minimum(np.arange(31), 10) * 0.1
    figure = np.stack([x, np.zeros(31)], axis=1)
    booleans, valid = verb_booleans(figure[None], still([100, 0], 31), dt=DT)
    moving = booleans[0, :, BOOLEAN_NAMES.index("figure_moving")]
    assert moving.tolist() == [True] * 14 + [False] * 17
    assert valid.all()


def test_visibility_stub_blocks_behind_a_wall():
    # Figure walks x = 0.1 k for k = 0..100; landmark still at x = 8.05; wall at x = 5.05.
    # Visible once the figure is past the wall: k = 51..100, 50 of 101 steps.
    figure = walk([0, 0], [1, 0], 101)
    landmark = still([8.05, 0], 101)
    wall = WallVisibility(5.05)
    row = named(verb_features(figure[None], landmark, dt=DT, visibility=wall)[0])
    assert row["visible"] == pytest.approx(50 / 101)
    # Close (distance < 2) for x > 6.05: k = 61..100, all of them visible.
    assert row["visible_and_close"] == pytest.approx(40 / 101)
    ((a_xy, b_xy),) = wall.calls
    np.testing.assert_array_equal(a_xy, figure)  # figure first, one batched call
    np.testing.assert_array_equal(b_xy, [8.05, 0])  # a still landmark is passed as one point


def test_moving_landmark_is_passed_point_by_point():
    # Figure still at x = 6, landmark walks from x = 0 at 1 m/s: k = 0..100; wall at 5.05.
    # The landmark is on the figure's side once 0.1 k > 5.05: k = 51..100.
    landmark = walk([0, 0], [1, 0], 101)
    wall = WallVisibility(5.05)
    row = named(verb_features(still([6, 0], 101)[None], landmark, dt=DT, visibility=wall)[0])
    assert row["visible"] == pytest.approx(50 / 101)
    ((_, b_xy),) = wall.calls
    np.testing.assert_array_equal(b_xy, landmark)


def test_visibility_asked_only_about_real_steps():
    rng = np.random.default_rng(2)
    figure = rng.uniform(0, 10, size=(2, 20, 2))
    wall = WallVisibility(100.0)
    verb_features(figure, still([3, 0], 20), dt=DT, visibility=wall, lengths=np.array([20, 7]))
    ((a_xy, _),) = wall.calls
    assert a_xy.shape == (27, 2)


def test_steps_shared_by_every_candidate_are_asked_once():
    # Two candidates with a common 7-step history, then different futures, and a moving
    # landmark: 7 shared pairs plus 2 x 13 others.
    rng = np.random.default_rng(7)
    figure = rng.uniform(0, 10, size=(2, 20, 2))
    figure[1, :7] = figure[0, :7]
    landmark = walk([0, 0], [1, 0], 20)
    wall = WallVisibility(4.05)
    together = verb_features(figure, landmark, dt=DT, visibility=wall)
    ((a_xy, _),) = wall.calls
    assert a_xy.shape == (7 + 26, 2)
    for row in range(2):
        alone = verb_features(figure[row : row + 1], landmark, dt=DT, visibility=wall)
        np.testing.assert_array_equal(together[row], alone[0])


def test_repeated_pairs_are_asked_once():
    # Two identical candidates against a moving landmark: 30 distinct pairs, not 60.
    figure = walk([0, 0], [1, 0], 30)
    landmark = walk([6, 0], [-0.5, 0], 30)
    wall = WallVisibility(2.05)
    twice = verb_features(np.stack([figure, figure]), landmark, dt=DT, visibility=wall)
    ((a_xy, _),) = wall.calls
    assert a_xy.shape == (30, 2)
    once = verb_features(figure[None], landmark, dt=DT, visibility=WallVisibility(2.05))
    np.testing.assert_array_equal(twice, np.vstack([once, once]))
    assert 0 < once[0, BOOLEAN_NAMES.index("visible")] < 1


@pytest.mark.parametrize("still_landmark", [True, False])
def test_visibility_with_wrong_answer_shape_is_an_error(still_landmark):
    class Broken:
        def is_visible(self, a_xy, b_xy):
            return np.ones(3, dtype=bool)

    landmark = np.zeros((5, 2)) if still_landmark else walk([0, 0], [1, 0], 5)
    with pytest.raises(FgnlError, match="is_visible returned the wrong shape"):
        verb_features(np.zeros((2, 5, 2)), landmark, dt=DT, visibility=Broken())


def test_meet_like_path_in_thirds():
    # Approach from 6.05 m: close for k = 41..50 of 51. Thirds are ceil(51 / 3) = 17 steps:
    # first third k = 0..16 never close, last third k = 34..50 close on 10 of 17.
    figure = walk([0, 0], [1, 0], 51)
    row = named(verb_features(figure[None], still([6.05, 0], 51), dt=DT, config=THIRDS)[0], THIRDS)
    assert row["close_first_third"] == 0.0
    assert row["close_last_third"] == pytest.approx(10 / 17)
    assert row["figure_moving_first_third"] == 1.0 and row["figure_moving_last_third"] == 1.0
    assert row["distance_end_share"] == pytest.approx(1.05 / (6.05 + 1.05))


def test_leave_like_path_differs_from_meet_like_only_in_thirds():
    meet = walk([0, 0], [1, 0], 51)  # ends 1.05 m from x = 6.05
    leave = walk([4.1, 0], [-1, 0], 51)  # starts 1.95 m away, walks away to 6.95 m
    landmark = still([6.05, 0], 51)
    rows = verb_features(np.stack([meet, leave]), landmark, dt=DT, config=THIRDS)
    meet_row, leave_row = named(rows[0], THIRDS), named(rows[1], THIRDS)
    # Leaving: distance 1.95 + 0.1 k < 2 only at k = 0.
    assert leave_row["close"] == pytest.approx(1 / 51)
    assert leave_row["close_first_third"] == pytest.approx(1 / 17)
    assert leave_row["close_last_third"] == 0.0
    assert meet_row["close_last_third"] > meet_row["close_first_third"]


def test_masking_with_lengths_equals_truncating():
    rng = np.random.default_rng(3)
    figure = np.cumsum(rng.normal(scale=0.2, size=(4, 30, 2)), axis=1)
    landmark = np.cumsum(rng.normal(scale=0.2, size=(4, 30, 2)), axis=1) + 1.0
    lengths = np.array([30, 12, 1, 20])
    padded_figure, padded_landmark = figure.copy(), landmark.copy()
    for row, length in enumerate(lengths):
        padded_figure[row, length:] = np.nan  # padding may hold anything
        padded_landmark[row, length:] = 1e9
    for config in (VerbFeatureConfig(), THIRDS):
        wall = WallVisibility(0.3)
        masked = verb_features(
            padded_figure,
            padded_landmark,
            dt=DT,
            lengths=lengths,
            config=config,
            visibility=wall,
        )
        for row, length in enumerate(lengths):
            alone = verb_features(
                figure[row : row + 1, :length],
                landmark[row : row + 1, :length],
                dt=DT,
                config=config,
                visibility=wall,
            )
            np.testing.assert_allclose(masked[row], alone[0], atol=1e-12)


def test_shared_landmark_broadcasts_like_tiling():
    rng = np.random.default_rng(4)
    figure = np.cumsum(rng.normal(scale=0.3, size=(5, 25, 2)), axis=1)
    landmark = np.cumsum(rng.normal(scale=0.3, size=(25, 2)), axis=0)
    shared = verb_features(figure, landmark, dt=DT, config=THIRDS)
    tiled = verb_features(figure, np.tile(landmark, (5, 1, 1)), dt=DT, config=THIRDS)
    np.testing.assert_array_equal(shared, tiled)


def test_empty_batch_and_single_step():
    assert verb_features(np.zeros((0, 10, 2)), np.zeros((10, 2)), dt=DT).shape == (0, 21)
    one = named(verb_features(np.zeros((1, 1, 2)), np.ones((1, 2)), dt=DT)[0])
    assert one["figure_moving"] == 0.0 and one["close"] == 1.0 and one["visible"] == 1.0


@pytest.mark.parametrize(
    ("figure", "landmark", "expected"),
    [
        (
            np.zeros((10, 2)),
            np.zeros((10, 2)),
            r"figure has the wrong shape \(10, 2\).*\(N, T, 2\)",
        ),
        (np.zeros((2, 10, 3)), np.zeros((10, 2)), r"figure has the wrong shape \(2, 10, 3\)"),
        (np.zeros((2, 10, 2)), np.zeros((9, 2)), r"landmark has the wrong shape.*\(2, 10, 2\)"),
        (np.zeros((2, 10, 2)), np.zeros((3, 10, 2)), r"landmark has the wrong shape.*\(10, 2\)"),
        ("abc", np.zeros((10, 2)), r"figure is not a numeric array"),
    ],
)
def test_wrong_shapes_are_one_line_errors(figure, landmark, expected):
    with pytest.raises(FgnlError, match=expected) as caught:
        verb_features(figure, landmark, dt=DT)
    assert "\n" not in str(caught.value)


@pytest.mark.parametrize(
    ("kwargs", "expected"),
    [
        ({"dt": 0.0}, "dt must be a positive number"),
        ({"dt": float("nan")}, "dt must be a positive number"),
        ({"dt": DT, "lengths": np.array([3])}, "lengths has the wrong shape"),
        ({"dt": DT, "lengths": np.array([3.0, 2.0])}, "lengths has the wrong shape"),
        ({"dt": DT, "lengths": np.array([0, 2])}, "lengths out of range"),
        ({"dt": DT, "lengths": np.array([11, 2])}, "lengths out of range"),
    ],
)
def test_bad_dt_and_lengths_are_errors(kwargs, expected):
    with pytest.raises(FgnlError, match=expected):
        verb_features(np.zeros((2, 10, 2)), np.zeros((10, 2)), **kwargs)


def test_non_finite_real_points_are_errors():
    figure = np.zeros((2, 10, 2))
    figure[1, 4, 0] = np.nan
    with pytest.raises(FgnlError, match="figure has non-finite points 'path 1 step 4'"):
        verb_features(figure, np.zeros((10, 2)), dt=DT)
    # ... but NaN in the padding is fine.
    verb_features(figure, np.zeros((10, 2)), dt=DT, lengths=np.array([10, 4]))


@pytest.mark.parametrize(
    "kwargs",
    [{"window_seconds": 0}, {"moving_speed": -0.1}, {"towards_cos": 1.0}, {"close_distance": 0}],
)
def test_bad_config_is_an_error(kwargs):
    with pytest.raises(FgnlError):
        VerbFeatureConfig(**kwargs)


BANKED = VerbFeatureConfig(temporal_thirds=True, extremes=True, distance_bank=(0.5, 1.0, 3.0))


def test_distance_bank_counts_steps_within_each_distance():
    t = np.arange(11.0)
    figure = np.stack([t, np.zeros_like(t)], axis=1)[None]  # walks from 0 to 10 m
    landmark = np.zeros((11, 2))  # standing at the start
    config = VerbFeatureConfig(distance_bank=(0.5, 3.0))
    named = dict(
        zip(
            verb_feature_names(config),
            verb_features(figure, landmark, dt=1.0, config=config)[0],
            strict=True,
        )
    )
    assert named["within_0.5m"] == pytest.approx(1 / 11)  # only t = 0
    assert named["within_3m"] == pytest.approx(3 / 11)  # 0, 1, 2 m
    assert named["within_3m_ever"] == 1.0 and named["within_3m_at_end"] == 0.0


def _shared_prefix_paths(rng, n_paths, n_steps, branch_at):
    """Paths that share a start and a prefix, then branch (like roadmap candidates)."""
    base = np.cumsum(rng.normal(0, 0.5, (n_steps, 2)), axis=0)
    paths = np.repeat(base[None], n_paths, axis=0)
    for i in range(n_paths):
        paths[i, branch_at[i] :] += np.cumsum(rng.normal(0, 0.5, (n_steps - branch_at[i], 2)), 0)
    return paths


@pytest.mark.parametrize("landmark_moves", [True, False])
def test_pair_features_equal_the_pairwise_extractor_bit_for_bit(landmark_moves):
    from factorgraph_nl.models.pair_features import verb_features_pairs

    rng = np.random.default_rng(3)
    figures = _shared_prefix_paths(rng, 7, 12, [0, 3, 3, 5, 8, 11, 12])
    if landmark_moves:
        landmarks = _shared_prefix_paths(rng, 3, 12, [1, 6, 12])
    else:
        landmarks = np.tile([[0.3, -0.2]], (2, 12, 1))
    for visibility in (None, WallVisibility(0.5)):
        for config in (VerbFeatureConfig(), THIRDS, EXTREMES, BANKED):
            pairs = verb_features_pairs(
                figures, landmarks, dt=0.5, visibility=visibility, config=config
            )
            spelled = verb_features(
                np.repeat(figures, len(landmarks), axis=0),
                np.tile(landmarks, (len(figures), 1, 1)),
                dt=0.5,
                visibility=visibility,
                config=config,
            )
            assert pairs.shape == (len(figures), len(landmarks), spelled.shape[1])
            np.testing.assert_array_equal(pairs.reshape(spelled.shape), spelled)


def test_pair_features_ask_visibility_once_per_distinct_question():
    from factorgraph_nl.models.pair_features import verb_features_pairs

    # Two identical figure paths and a landmark that moves: each (point, point) pair once.
    figure = np.repeat(walk([0, 0], [1, 0], 4, dt=1.0)[None], 2, axis=0)
    landmark = walk([5, 0], [0, 1], 4, dt=1.0)[None]
    visibility = WallVisibility(10.0)
    verb_features_pairs(figure, landmark, dt=1.0, visibility=visibility)
    asked = sum(len(a) for a, _ in visibility.calls)
    assert asked == 4  # 4 steps, not 2 paths x 4 steps


def test_extremes_say_whether_and_how_it_ends():
    # The figure walks 1 m/s along y = 2.4 past a still person at the origin (x = -5..5 in
    # 0.5 m steps): closer than 2.5 m only where |x| < 0.7, at x = -0.5, 0 and 0.5.
    figure = walk([-5.0, 2.4], [1.0, 0.0], 21, dt=0.5)
    features = verb_features(figure[None], still([0.0, 0.0], 21), dt=0.5, config=EXTREMES)
    row = named(features[0], EXTREMES)
    assert len(features[0]) == 21 + 13 + 12
    assert verb_feature_names(EXTREMES)[-12:] == EXTREME_FEATURE_NAMES
    assert row["close"] == pytest.approx(3 / 21)  # the mean moves little...
    assert row["close_ever"] == 1.0 and row["close_at_end"] == 0.0  # ...the extreme does
    assert row["figure_moving_at_end"] == 1.0 and row["landmark_moving_ever"] == 0.0
    farther = verb_features(figure[None] + [0, 0.2], still([0.0, 0.0], 21), dt=0.5, config=EXTREMES)
    assert named(farther[0], EXTREMES)["close_ever"] == 0.0


def test_extremes_respect_lengths():
    # Truncated at step 5 (x = -2.5, 3.5 m away): never close, and the end is step 4.
    figure = walk([-5.0, 2.4], [1.0, 0.0], 21, dt=0.5)
    masked = verb_features(
        figure[None], still([0.0, 0.0], 21), dt=0.5, config=EXTREMES, lengths=np.array([5])
    )
    cut = verb_features(figure[None, :5], still([0.0, 0.0], 5), dt=0.5, config=EXTREMES)
    np.testing.assert_array_equal(masked, cut)
    assert named(cut[0], EXTREMES)["close_ever"] == 0.0
