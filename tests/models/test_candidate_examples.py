"""Planner-like verb examples: the judge's rules by hand, and candidates labelled by them."""

import numpy as np
import pytest

from factorgraph_nl.models.demonstrations.candidates import (
    CANDIDATE_DT,
    OBEYS,
    candidate_examples,
    obeys_avoid,
    obeys_bring,
    obeys_meet,
)
from factorgraph_nl.models.demonstrations.corpus import _tiny_config, generate_corpus, labels_for
from factorgraph_nl.models.demonstrations.motion import Router
from factorgraph_nl.world import load_world


@pytest.fixture(scope="module")
def world():
    return load_world("willow-2010")


def _line(a, b, steps):
    t = np.linspace(0.0, 1.0, steps)[:, None]
    return np.asarray(a, float) + t * (np.asarray(b, float) - np.asarray(a, float))


def test_avoid_rule_is_2_5_m_at_every_step():
    person = _line([0.0, 0.0], [10.0, 0.0], 11)
    passes = [person + np.array([0.0, d]) for d in (2.4, 2.5, 2.7, 1.8)]
    assert obeys_avoid(np.stack(passes), np.stack([person] * 4)).tolist() == [
        False,
        True,
        True,
        False,
    ]


def test_meet_rule_needs_far_start_and_close_end():
    person = np.zeros((11, 2))
    come = _line([8.0, 0.0], [1.4, 0.0], 11)
    short = _line([8.0, 0.0], [1.6, 0.0], 11)
    already = _line([2.9, 0.0], [1.0, 0.0], 11)
    result = obeys_meet(np.stack([come, short, already]), np.stack([person] * 3))
    assert result.tolist() == [True, False, False]


def test_bring_rule_needs_reach_then_company():
    person_at = np.array([5.0, 0.0])
    robot = np.concatenate([_line([0.0, 0.0], [4.0, 0.0], 5), _line([5.0, 0.0], [9.0, 0.0], 5)])
    along = np.concatenate([np.repeat(person_at[None], 6, 0), _line([5.0, 0], [8.0, 0], 4)])
    left = np.repeat(person_at[None], 10, 0)  # the robot drove on, the person stayed
    never = robot + np.array([0.0, 3.0])
    result = obeys_bring(np.stack([robot, robot, never]), np.stack([along, left, along]))
    assert result.tolist() == [True, False, False]


@pytest.mark.parametrize("verb", sorted(OBEYS))
def test_candidates_are_labelled_by_the_rule_and_deterministic(world, verb):
    router = Router(world.roadmap)
    rows = candidate_examples(world, router, np.random.default_rng(5), verb, 3, 8)
    again = candidate_examples(world, router, np.random.default_rng(5), verb, 3, 8)
    assert len(rows) == len(again) > 0
    for (figure, person, label), (f2, p2, l2) in zip(rows, again, strict=True):
        np.testing.assert_array_equal(figure, f2)
        np.testing.assert_array_equal(person, p2)
        assert label == l2
        assert figure.shape == person.shape and figure.shape[1] == 2
        gap = np.linalg.norm(figure - person, axis=1)
        if verb == "avoid":  # recomputed here from the distances, not by OBEYS
            assert label == int(gap.min() >= 2.5)
        elif verb == "go":  # the landmark is the figure's own end
            np.testing.assert_array_equal(person, np.repeat(figure[-1:], len(figure), 0))
            assert label == int(np.linalg.norm(figure[-1] - figure[0]) >= 1.0)
        elif verb == "meet":
            assert label == int(gap[0] > 3.0 and gap[-1] <= 1.5)
        else:
            assert label == 0 or gap.min() <= 1.5
    # Candidates move along the roadmap at no more than the robot's top speed.
    figure = rows[0][0]
    assert np.linalg.norm(np.diff(figure, axis=0), axis=1).max() <= 1.2 * CANDIDATE_DT + 1e-6


def test_corpus_candidates_label_only_their_own_verb():
    corpus = generate_corpus(_tiny_config())
    kinds = [e.kind for e in corpus.verbs]
    candidates = [k for k in kinds if k.startswith("candidate/")]
    assert candidates and all(
        e.dt == CANDIDATE_DT for e in corpus.verbs if e.kind.startswith("candidate/")
    )
    avoid = labels_for("verb", "avoid", candidates)
    for kind, label in zip(candidates, avoid, strict=True):
        expected = -1 if not kind.startswith("candidate/avoid") else int(kind.endswith("+"))
        assert label == expected
