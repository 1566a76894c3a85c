"""Scripted demonstrations: the training corpus of the verb and relation models.

The paper's corpus came from people steering a simulated robot; ours comes from scripted
demonstrators with human-like variation on real maps (:mod:`.verbs`, :mod:`.relations`,
:mod:`.motion`, :mod:`.regions`), assembled and labelled by :mod:`.corpus`.
"""

from factorgraph_nl.models.demonstrations.corpus import (
    Corpus,
    CorpusConfig,
    RelationExample,
    VerbExample,
    generate_corpus,
    labels_for,
    positive_kinds,
)

__all__ = [
    "Corpus",
    "CorpusConfig",
    "RelationExample",
    "VerbExample",
    "generate_corpus",
    "labels_for",
    "positive_kinds",
]
