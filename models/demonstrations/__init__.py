"""Demonstrations: the training corpus of the verb and relation models.

The paper's corpus came from people steering a simulated robot; ours comes from scripted
demonstrator families, each a different hand with its own habits (:mod:`.steady`,
:mod:`.reactive`; relations :mod:`.relations` drawn by a route walker or a corner cutter),
on real maps, spoiled into negatives (:mod:`.corruptions`), labelled by intent
(:mod:`.labels`) and assembled by :mod:`.corpus`. Recorded demonstrations (``fgnl
demonstrate``) join them at training time.
"""

from factorgraph_nl.models.demonstrations.corpus import (
    RELATION_FAMILIES,
    VERB_FAMILIES,
    Corpus,
    CorpusConfig,
    RelationExample,
    VerbExample,
    generate_corpus,
)
from factorgraph_nl.models.demonstrations.labels import labels_for, positive_kinds

__all__ = [
    "RELATION_FAMILIES",
    "VERB_FAMILIES",
    "Corpus",
    "CorpusConfig",
    "RelationExample",
    "VerbExample",
    "generate_corpus",
    "labels_for",
    "positive_kinds",
]
