"""Planner-like relation examples: the judge's rules on pieces, and the judge's features."""

import numpy as np
import pytest

from factorgraph_nl.models.demonstrations.corpus import _tiny_config, generate_corpus, labels_for
from factorgraph_nl.models.demonstrations.motion import Router
from factorgraph_nl.models.demonstrations.regions import derive_regions
from factorgraph_nl.models.demonstrations.relation_candidates import (
    CANDIDATE_RELATIONS,
    MARGINS,
    PIECE_RULES,
    Margins,
    piece_geometry,
    relation_candidate_examples,
)
from factorgraph_nl.models.geometry import (
    JUDGE_FEATURE_NAMES,
    TABLE2_FEATURE_NAMES,
    relation_feature_names,
    relation_features,
)
from factorgraph_nl.sim import regions as judge_regions
from factorgraph_nl.sim.rules import Segment, Thresholds, relation_check
from factorgraph_nl.world import load_world
from factorgraph_nl.world.entities import Region

SQUARE = Region(np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]))  # centre (2, 2)
#: The judge's own thresholds, no margins.
EXACT = Margins(
    inside_depth=0.0,
    outside_gap=0.0,
    towards_fraction=0.5,
    away_distance=5.0,
    past_distance=3.0,
    along_length=5.0,
)


def _line(a, b, points=16):
    t = np.linspace(0.0, 1.0, points)[:, None]
    return np.asarray(a, float) + t * (np.asarray(b, float) - np.asarray(a, float))


def _holds(relation, pieces, margins=MARGINS):
    return PIECE_RULES[relation](piece_geometry(np.stack(pieces), SQUARE), margins)[0].tolist()


def test_to_wants_the_end_well_inside():
    # Ends 0.5 m inside, 0.1 m inside, 0.5 m outside the left wall (x = 0); the margin is 0.35.
    pieces = [_line([-6.0, 2.0], [x, 2.0]) for x in (0.5, 0.1, -0.5)]
    assert _holds("to", pieces) == [True, False, False]
    assert _holds("to", pieces, EXACT) == [True, True, False]


def test_towards_needs_a_little_past_half_the_centre_distance():
    # Start 12 m from the centre (2, 2); end 4.8 m (0.40), 5.7 m (0.475), 7 m (0.58) from it.
    pieces = [_line([-10.0, 2.0], [2.0 - d, 2.0]) for d in (4.8, 5.7, 7.0)]
    assert _holds("towards", pieces) == [True, False, False]
    assert _holds("towards", pieces, EXACT) == [True, True, False]


def test_out_of_through_and_away_by_hand():
    leave = _line([2.0, 2.0], [2.0, 10.0])  # starts inside, ends 6 m out
    cross = _line([-3.0, 2.0], [7.0, 2.0])  # enters and leaves, ends 3 m out
    door = _line([2.0, 2.0], [2.0, 4.1])  # ends 0.1 m out
    assert _holds("out of", [leave, cross, door]) == [True, False, False]
    assert _holds("through", [leave, cross, door]) == [True, True, False]
    # Away: 0 -> 6 m from the region (gain 6 >= 5.5), 0 -> 3 m, 0 -> 0.1 m.
    assert _holds("away from", [leave, cross, door]) == [True, False, False]


def test_past_needs_closeness_and_beyond():
    by = _line([-8.0, 5.0], [8.0, 5.0])  # 1 m above the top edge, ends 4 m beyond the right
    short = _line([-8.0, 5.0], [5.0, 5.0])  # ends 1.4 m from the corner: not 3 m away
    far = _line([-8.0, 9.0], [8.0, 9.0])  # never within 3 m
    assert _holds("past", [by, short, far]) == [True, False, False]


def test_along_counts_the_path_within_half_a_metre():
    # A U inside the square (3 + 3 + 3 m), a 3 m stroke inside, a line 1 m outside it.
    legs = [((0.5, 0.5), (3.5, 0.5)), ((3.5, 0.5), (3.5, 3.5)), ((3.5, 3.5), (0.5, 3.5))]
    u_turn = np.concatenate([_line(a, b, 4)[:3] for a, b in legs] + [[[0.5, 3.5]]])
    short = _line([0.5, 0.5], [0.5, 3.5], 10)
    outside = _line([-1.0, -3.0], [-1.0, 8.0], 10)
    assert _holds("down", [u_turn, short, outside], EXACT) == [True, False, False]
    assert _holds("along", [u_turn, short, outside]) == [True, False, False]


def test_piece_rules_with_exact_margins_agree_with_the_judge():
    # Reference: the judge's rules (sim.rules) at the last step of each piece.
    rng = np.random.default_rng(4)
    pieces = [_line(rng.uniform(-8, 12, 2), rng.uniform(-8, 12, 2)) for _ in range(150)]
    pieces += [_line([2.0, 2.0], rng.uniform(-8, 12, 2)) for _ in range(50)]
    place = judge_regions.Region.of_place(SQUARE)
    judge = {"to": "to", "into": "into", "in": "in", "near": "near"}
    for relation in CANDIDATE_RELATIONS:
        mine = _holds(relation, pieces, EXACT)
        theirs = [
            bool(
                relation_check(
                    judge.get(relation, relation),
                    place,
                    Segment(0, np.arange(16.0), piece, Thresholds()),
                ).holds[-1]
            )
            for piece in pieces
        ]
        assert mine == theirs, relation


def _named(path):
    row = relation_features(path[None], SQUARE.polygon, [2.0, 2.0])[0]
    return dict(zip(relation_feature_names(), row, strict=True))


def test_judge_features_by_hand():
    # From 6 m left of the square's left wall (x=-6) to 1 m inside it (x=1), at y = 2.
    row = _named(_line([-6.0, 2.0], [1.0, 2.0]))
    assert row["end_depth_clipped_m"] == pytest.approx(1.0)
    assert row["start_depth_clipped_m"] == pytest.approx(-2.0)  # -6 clipped
    assert row["end_distance_clipped_m"] == pytest.approx(0.0)
    assert row["min_distance_clipped_m"] == pytest.approx(0.0)
    assert row["centroid_distance_ratio"] == pytest.approx(1.0 / 8.0)
    assert row["region_distance_gain_m"] == pytest.approx(-7.0)
    assert row["centroid_between_ends"] == 0.0  # ends short of the centre (x = 2)
    assert row["entered_ends_outside"] == 0.0
    # 0.5 m before the wall to the end: 1.5 m of path within 0.5 m (points every 7/15 m:
    # the steps from x = -0.4 on, 1.4 m).
    assert row["along_length_clipped_m"] == pytest.approx(1.4)
    across = _named(_line([-3.0, 2.0], [7.0, 2.0]))
    assert across["centroid_between_ends"] == 1.0 and across["entered_ends_outside"] == 1.0
    assert across["region_distance_gain_m"] == pytest.approx(0.0)
    assert across["end_distance_clipped_m"] == pytest.approx(3.0)


def test_table2_features_come_first_and_unchanged():
    names = relation_feature_names()
    assert names == TABLE2_FEATURE_NAMES + JUDGE_FEATURE_NAMES
    assert len(TABLE2_FEATURE_NAMES) == 31
    assert len(JUDGE_FEATURE_NAMES) == 9


@pytest.fixture(scope="module")
def willow():
    world = load_world("willow-2010")
    router = Router(world.roadmap)
    return world, router, derive_regions(world, router, np.random.default_rng(0))


def test_candidate_pieces_are_labelled_by_the_rule(willow):
    world, router, regions = willow
    rows = relation_candidate_examples(world, router, regions, np.random.default_rng(2), 3, 8)
    assert rows
    for relation, piece, landmark, label in rows:
        assert piece.shape == (16, 2)
        holds = PIECE_RULES[relation](piece_geometry(piece[None], landmark.region), MARGINS)[0]
        assert bool(holds[0]) == bool(label)
    # Both classes appear for the relations a robot near a room can always do or fail.
    for relation in ("to", "towards", "near"):
        assert {label for r, _, _, label in rows if r == relation} == {0, 1}


def test_candidate_relation_kinds_label_only_their_relation():
    corpus = generate_corpus(_tiny_config())
    kinds = [e.kind for e in corpus.relations]
    assert any(k == "candidate/to+" for k in kinds)
    labels = labels_for("relation", "to", ["candidate/to+", "candidate/to-", "candidate/in+"])
    assert labels.tolist() == [1, 0, -1]
    assert labels_for("relation", "away from", ["candidate/away from+"]).tolist() == [1]


def test_a_relation_file_fitted_on_table2_features_still_scores(tmp_path):
    # A model fitted on the 31 Table 2 columns alone (the shipped files before the judge's
    # features) reads those columns: its score equals the classifier on them by hand.
    import shutil

    from factorgraph_nl.models import learned
    from factorgraph_nl.models.classifiers import fit_classifier
    from factorgraph_nl.models.paramfile import params_dir, write_params
    from factorgraph_nl.models.registry import lookup

    rng = np.random.default_rng(0)
    x = rng.normal(size=(200, len(TABLE2_FEATURE_NAMES)))
    y = (x[:, 1] < 0).astype(int)  # "end_distance_m" small
    entry = {
        kind: fit_classifier(kind, x, y, TABLE2_FEATURE_NAMES).to_dict()
        for kind in ("naive_bayes", "logistic")
    }
    entry["shipped"] = "logistic"
    payload = {"segment_points": 16, "corpus": {}, "models": {n: entry for n in learned.RELATIONS}}
    write_params(tmp_path / "relations.json", "relation-models", payload)
    shutil.copy(params_dir() / "verbs.json", tmp_path / "verbs.json")
    paths = np.stack([_line([-6.0, 2.0], [1.0, 2.0]), _line([-6.0, 2.0], [-1.0, 2.0])])
    expected = fit_classifier("logistic", x, y, TABLE2_FEATURE_NAMES).predict_log_proba(
        relation_features(paths, SQUARE.polygon, SQUARE.centroid)[:, :31]
    )[:, 1]
    previous = learned.current_variant()
    try:
        learned.use_models("learned_relations", directory=tmp_path)
        scores = lookup("relation", "to")(paths, SQUARE)
    finally:
        learned.use_models(previous)
    np.testing.assert_allclose(scores, expected)
