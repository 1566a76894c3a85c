"""Every relation the parser's lexicon can emit, and every verb it normalises, grounds.

A relation is either a registered family (its own or an alias of one, with the reading
listed below by hand), or one of the documented unmodelled relations: then the clause has
no relation factor and the graph carries a warning. Never an exception.
"""

from __future__ import annotations

import warnings
from functools import lru_cache

import numpy as np
import pytest

from factorgraph_nl.control import build_graph
from factorgraph_nl.errors import UnknownNameError
from factorgraph_nl.graph.structure import UnmodelledWarning
from factorgraph_nl.language.lexicon import (
    KNOWN_VERBS,
    RELATION_NAMES,
    RELATIONS,
    VERB_NAMES,
    normalise_verb,
)
from factorgraph_nl.language.spelling import normalise_relation
from factorgraph_nl.models.registry import builtin_families, lookup, names
from factorgraph_nl.testing import corridor_world, sdc

# The reading chosen for each alias (docs/grounding_graph.md): alias -> modelled relation.
ALIASES = {
    "until": "to",
    "at": "in",
    "inside": "in",
    "within": "in",
    "on": "in",
    "on top of": "in",
    "among": "in",
    "toward": "towards",
    "before": "towards",
    "next to": "near",
    "beside": "near",
    "close to": "near",
    "behind": "near",
    "in front of": "near",
    "to the left of": "near",
    "to the right of": "near",
    "opposite": "near",
    "beyond": "past",
    "after": "past",
    "via": "through",
    "between": "through",
    "under": "through",
    "over": "across",
    "up": "down",
    "from behind": "from",
    "away": "away from",
    "out of the way of": "away from",
    "outside": "out of",
    "out": "out of",
    "with": "for",
}
UNMODELLED = {"forward", "backward", "back", "left", "right", "home", "upstairs", "downstairs"}
EMITTED = sorted({normalise_relation(r) for r in RELATIONS} | set(RELATION_NAMES.values()))


@lru_cache(maxsize=1)
def _world():
    return corridor_world()


def _build(clause):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        graph = build_graph([clause], _world(), history=[2.0, 1.0])
    return graph, [str(w.message) for w in caught if issubclass(w.category, UnmodelledWarning)]


def test_every_emitted_relation_is_a_family_or_documented_unmodelled() -> None:
    registered = set(names("relation"))
    for name in EMITTED:
        assert (name in registered) != (name in UNMODELLED), name
    assert set(EMITTED) >= UNMODELLED


@pytest.mark.parametrize("name", sorted(ALIASES))
def test_aliases_resolve_to_the_same_family_learned_or_geometric(name: str) -> None:
    assert lookup("relation", name) is lookup("relation", ALIASES[name])
    with builtin_families():
        assert lookup("relation", name) is lookup("relation", ALIASES[name])
        assert lookup("relation", name).module.startswith("factorgraph_nl.models.relations")


def test_until_is_to_under_both_model_sets() -> None:
    from factorgraph_nl.models.learned import current_variant, use_models

    before = current_variant()
    use_models("shipped")
    try:
        assert lookup("relation", "until") is lookup("relation", "to")
        assert lookup("relation", "until").function.__name__ == "learned_to"
    finally:
        use_models(before)
    with builtin_families():
        assert lookup("relation", "until") is lookup("relation", "to")
        assert lookup("relation", "until").function.__name__ == "to"


@pytest.mark.parametrize("name", EMITTED)
def test_a_clause_with_each_relation_builds_and_scores(name: str) -> None:
    graph, notes = _build(sdc("go", name, "the kitchen"))
    relation = [f for f in graph.factors if f.kind == "relation"]
    if name in UNMODELLED:
        assert not relation
        assert notes and f"relation {name!r} is not modelled" in notes[0]
        assert any(f"relation {name!r} is not modelled" in w for w in graph.warnings)
    else:
        assert [f.family for f in relation] == [name] and not notes
        table = graph.log_table(relation[0])
        assert np.isfinite(table).any()
    assert [f.kind for f in graph.factors if f.sdc == 0][-1] == "landmark"


@pytest.mark.parametrize("name", sorted(set(UNMODELLED) - {"forward"}))
def test_an_unmodelled_relation_without_landmark_still_grounds_the_verb(name: str) -> None:
    graph, notes = _build(sdc("go", name, None))
    assert [f.kind for f in graph.factors if f.sdc == 0] == ["figure", "verb"]
    assert notes


def test_go_forward_without_a_landmark_is_a_route() -> None:
    # "Go straight" / "go forward": straight on along the corridor (graph/routes.py).
    graph, notes = _build(sdc("go", "forward", None))
    assert [f.name for f in graph.factors if f.sdc == 0] == ["sdc0.figure", "sdc0.route"]
    assert not notes


def test_every_verb_synonym_grounds_its_modelled_verb() -> None:
    for lemma in sorted(VERB_NAMES):
        for kwargs in ({}, {"direct_object": True}, {"with_person": True}):
            verb = normalise_verb(lemma, **kwargs)
            assert lookup("verb", verb).name == verb, (lemma, kwargs)
    # one build per modelled verb (the synonyms share these families)
    for verb in sorted(set(VERB_NAMES.values())):
        graph, notes = _build(sdc(verb, None, "the kitchen"))
        assert [f.family for f in graph.factors if f.kind == "verb"] == [verb] and not notes


@pytest.mark.parametrize("lemma", ["dance", "spin", "clean", "turn", "wave"])
def test_an_unmodelled_verb_is_neutral_when_something_else_grounds(lemma: str) -> None:
    assert lemma not in names("verb")
    graph, notes = _build(sdc(lemma, "to", "the kitchen"))
    assert not [f for f in graph.factors if f.kind == "verb"]
    assert [f.kind for f in graph.factors if f.sdc == 0] == ["figure", "relation", "landmark"]
    modelled = ", ".join(sorted(names("verb")))
    assert notes == [
        f"verb {lemma!r} is not modelled; its factor is neutral (log 0) and the clause grounds "
        f"on its relation and landmark; modelled verbs: {modelled}"
    ]


def test_an_unmodelled_verb_alone_is_the_one_line_error() -> None:
    with pytest.raises(UnknownNameError, match=r"unknown verb 'dance'; valid choices: avoid"):
        _build(sdc("dance"))
    with pytest.raises(UnknownNameError, match="unknown verb 'spin'"):
        _build(sdc("spin", "left"))  # an unmodelled relation leaves nothing either


def test_unmodelled_verbs_the_lexicon_knows_never_crash_with_a_landmark() -> None:
    unmodelled = sorted(v for v in KNOWN_VERBS if normalise_verb(v) not in names("verb"))
    assert {"dance", "clean", "wave"} <= set(unmodelled)
    for lemma in unmodelled:
        _, notes = _build(sdc(lemma, None, "the kitchen"))
        assert notes and f"verb {lemma!r} is not modelled" in notes[0], lemma


def test_a_user_family_may_take_over_a_builtin_alias_and_give_it_back() -> None:
    from factorgraph_nl.models.registry import register, unregister

    def beyond(path, landmark):
        return np.zeros(len(path))

    past = lookup("relation", "past")
    register("relation", "beyond", beyond)
    try:
        assert lookup("relation", "beyond").function is beyond
        assert lookup("relation", "past") is past
    finally:
        unregister("relation", "beyond")
    assert lookup("relation", "beyond") is past
