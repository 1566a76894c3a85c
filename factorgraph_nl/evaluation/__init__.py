"""The evaluation (the paper's Sec. 7): corpus, runs, Table 3 and Fig. 7.

A facade over :mod:`factorgraph_nl.evaluation` (corpus, runner, demonstrators, detector,
edit distance, table, figures); ``fgnl evaluate`` is its command line.

Examples
--------
>>> from factorgraph_nl.evaluation import load_corpus, levenshtein
>>> len(load_corpus()) >= 60, levenshtein("abc", "abd")
(True, 1)
"""

from factorgraph_nl.evaluation.corpus import CATEGORIES, CorpusEntry, load_corpus
from factorgraph_nl.evaluation.detector import DetectorRates, auto_world, detect_objects
from factorgraph_nl.evaluation.edit_distance import levenshtein, path_distance, pathlet_sequence
from factorgraph_nl.evaluation.runner import COLUMNS, evaluate_corpus, evaluate_entry
from factorgraph_nl.evaluation.table import PAPER_TABLE3, format_table3, table3

__all__ = [
    "CATEGORIES",
    "COLUMNS",
    "PAPER_TABLE3",
    "CorpusEntry",
    "DetectorRates",
    "auto_world",
    "detect_objects",
    "evaluate_corpus",
    "evaluate_entry",
    "format_table3",
    "levenshtein",
    "load_corpus",
    "path_distance",
    "pathlet_sequence",
    "table3",
]
