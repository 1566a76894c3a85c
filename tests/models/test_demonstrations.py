"""Demonstrations do what their verb or relation means (checked with the judge's geometry),
the corpus is deterministic and big enough, and training twice gives the same bytes."""

import json

import numpy as np
import pytest

from factorgraph_nl.models.demonstrations import CorpusConfig, generate_corpus, labels_for
from factorgraph_nl.models.demonstrations.corpus import VERB_FAMILIES, _tiny_config
from factorgraph_nl.models.demonstrations.corruptions import corrupt
from factorgraph_nl.models.demonstrations.episode import Episode
from factorgraph_nl.models.demonstrations.motion import Router
from factorgraph_nl.models.demonstrations.relations import RELATION_DEMONSTRATORS
from factorgraph_nl.models.paramfile import params_dir, read_params
from factorgraph_nl.world import load_world

DT = 0.1


@pytest.fixture(scope="module")
def episode():
    return Episode(Router(load_world("willow-2010").roadmap), DT)


def _draw(function, episode, count=12, seed=0):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        result = function(rng, episode)
        if result is not None:
            out.append(result)
    return out


def _gap(pair):
    figure, landmark = pair
    return np.linalg.norm(figure - landmark, axis=1)


FAMILIES = sorted(VERB_FAMILIES)


def _hand(family, verb):
    return VERB_FAMILIES[family][0][verb]


@pytest.mark.parametrize("family", FAMILIES)
def test_follow_stays_near_the_person(episode, family):
    for figure, person in _draw(_hand(family, "follow"), episode):
        gap = _gap((figure, person))
        assert np.median(gap) <= 5.0 and gap[-1] <= 6.0
        assert 8 <= len(figure) * DT <= 70


@pytest.mark.parametrize("family", FAMILIES)
def test_meet_starts_far_and_ends_close(episode, family):
    for pair in _draw(_hand(family, "meet"), episode):
        gap = _gap(pair)
        assert gap[0] > 3.0 and gap[-1] <= 1.6


@pytest.mark.parametrize("family", FAMILIES)
def test_avoid_is_never_reached(episode, family):
    for pair in _draw(_hand(family, "avoid"), episode, 12):
        assert _gap(pair).min() > 1.0


@pytest.mark.parametrize("family", FAMILIES)
def test_bring_collects_then_arrives_together(episode, family):
    for figure, person in _draw(_hand(family, "bring"), episode):
        gap = np.linalg.norm(figure - person, axis=1)
        assert gap.min() <= 1.6
        assert gap[-1] <= 3.0  # together at the end
        assert np.linalg.norm(person[-1] - person[0]) > 4.0  # the person was brought somewhere


def test_the_two_hands_differ(episode):
    # Asked to avoid, the steady hand leaves within about 2 s; the reactive one stands until
    # the person comes within its comfort radius.
    def first_move(pair):
        figure = pair[0]
        return np.argmax(np.linalg.norm(figure - figure[0], axis=1) > 0.3) * DT

    starts = {
        family: np.median([first_move(p) for p in _draw(_hand(family, "avoid"), episode, 12)])
        for family in FAMILIES
    }
    assert starts["steady"] < 2.5 < starts["reactive"]


def test_ahead_corruption_puts_the_robot_in_front(episode):
    rng = np.random.default_rng(0)
    shares = []
    for figure, person in _draw(_hand("steady", "follow"), episode, 6):
        spoiled, _ = corrupt(rng, "ahead", figure, person, DT, person)
        k = 20
        later = np.linalg.norm(spoiled[k:-k] - person[2 * k :], axis=1)
        earlier = np.linalg.norm(spoiled[k:-k] - person[: -2 * k], axis=1)
        walking = np.linalg.norm(person[2 * k :] - person[: -2 * k], axis=1) > 1.0
        shares.append((later < earlier)[walking].mean())
    assert np.mean(np.array(shares) > 0.8) >= 0.8


def test_stopped_early_holds_still_after_the_cut(episode):
    rng = np.random.default_rng(1)
    figure, person = _draw(_hand("steady", "meet"), episode, 1)[0]
    spoiled, same_person = corrupt(rng, "stopped-early", figure, person, DT, person)
    assert same_person is person
    assert np.allclose(spoiled[-1], spoiled[len(spoiled) // 2])
    assert _gap((spoiled, person))[-1] > _gap((figure, person))[-1] + 1.0


@pytest.fixture(scope="module")
def regions(episode):
    from factorgraph_nl.models.demonstrations.regions import derive_regions

    return derive_regions(load_world("willow-2010"), episode.router, np.random.default_rng(0))


def _relation_paths(name, episode, regions, count=10):
    rng = np.random.default_rng(1)
    out = []
    for _ in range(400):
        landmark = regions[int(rng.integers(len(regions)))]
        path = RELATION_DEMONSTRATORS[name](rng, episode, landmark)
        if path is not None:
            out.append((path, landmark.region))
        if len(out) == count:
            break
    assert len(out) == count
    return out


def test_relation_demonstrations_mean_their_relation(episode, regions):
    for path, region in _relation_paths("to", episode, regions):
        assert not region.contains(path[0]) and region.contains(path[-1])
    for path, region in _relation_paths("out of", episode, regions):
        assert region.contains(path[0]) and not region.contains(path[-1])
    for path, region in _relation_paths("through", episode, regions):
        inside = region.contains(path)
        assert inside.any() and not inside[-1]
    for path, region in _relation_paths("away from", episode, regions):
        centre = np.linalg.norm(path - region.centroid, axis=1)
        assert centre[-1] >= centre[0] + 4.5  # 5 m, less the wobble
    for path, region in _relation_paths("towards", episode, regions):
        centre = np.linalg.norm(path - region.centroid, axis=1)
        assert centre[-1] <= 0.6 * centre[0] and not region.contains(path[-1])
    for path, region in _relation_paths("past", episode, regions):
        distance = region.distance(path)
        assert distance.min() <= 3.2 and distance[-1] >= 2.5


def test_corpus_is_deterministic():
    one, two = generate_corpus(_tiny_config()), generate_corpus(_tiny_config())
    assert [e.kind for e in one.verbs] == [e.kind for e in two.verbs]
    for a, b in zip(one.verbs + one.relations, two.verbs + two.relations, strict=True):
        first = a.figure if hasattr(a, "figure") else a.path
        second = b.figure if hasattr(b, "figure") else b.path
        np.testing.assert_array_equal(first, second)


def test_labels_leave_ambiguous_kinds_out():
    assert labels_for("verb", "meet", ["meet", "go", "meet/pass"]).tolist() == [1, -1, 0]
    # A spoiled demonstration is a negative of its own verb only.
    kinds = ["follow~ahead", "follow~mirrored", "meet~ahead", "follow"]
    assert labels_for("verb", "follow", kinds).tolist() == [0, 0, -1, 1]
    assert labels_for("verb", "meet", kinds).tolist() == [-1, -1, 0, 0]
    # go is a going: going elsewhere counts, other movers are left out, staying is not.
    kinds = ["go", "go/elsewhere", "follow", "go/stay", "meet/close", "random"]
    assert labels_for("verb", "go", kinds).tolist() == [1, 1, -1, 0, 0, -1]
    assert labels_for("relation", "towards", ["to", "near", "from"]).tolist() == [1, -1, 0]


def test_shipped_corpus_sizes_and_held_out_map():
    report = read_params(params_dir() / "training_report.json", "training-report")
    config = report["corpus"]["config"]
    assert config["test_map"] not in config["train_maps"] and len(config["train_maps"]) >= 3
    # A demonstrator family is held out of training, for verbs and for relations.
    assert set(VERB_FAMILIES) - set(config["train_families"])
    for group, minimum in (("verbs", 300), ("relations", 200)):
        for name, entry in report[group].items():
            assert entry["train_positives"] >= minimum, name
            assert entry["test_positives"] > 0 and entry["test_negatives"] > 0
            by_family = entry[entry["shipped"]]["held_out_auc_by_family"]
            assert len(by_family) == 2, name


def test_training_twice_gives_identical_files(tmp_path):
    from factorgraph_nl.models.training import train

    config = _tiny_config()
    first = train(out_dir=tmp_path / "a", config=config, progress=False)
    second = train(out_dir=tmp_path / "b", config=config, progress=False)
    for a, b in zip(first, second, strict=True):
        assert a.read_bytes() == b.read_bytes()
        assert json.loads(a.read_text())["sha256"] == json.loads(b.read_text())["sha256"]


def test_default_config_is_documented():
    config = CorpusConfig()
    assert config.dt == 0.1 and config.seed == 0
