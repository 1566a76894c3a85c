"""Re-plans a backend refuses are counted (``fallback_replans``) and reported under Table 3."""

from pathlib import Path

import pandas as pd
import pytest

from factorgraph_nl.evaluation.corpus import load_corpus
from factorgraph_nl.evaluation.runner import evaluate_entry
from factorgraph_nl.evaluation.table import format_table3

TINY = Path(__file__).resolve().parent / "tiny_corpus"


@pytest.fixture
def meet_rows(refusing_backend):
    # "meet" grounds on a person's whole path: no SDC decomposes over pathlets, which the
    # "picky" test backend refuses; max_product plans it.
    (entry,) = [e for e in load_corpus(TINY) if e.id == "tiny_meet_guest"]
    return {
        backend: evaluate_entry(entry, backend=backend, demonstrators=False)
        for backend in ("max_product", refusing_backend)
    }


def test_refused_replans_are_counted(meet_rows):
    assert meet_rows["max_product"]["fallback_replans"] == 0
    refused = meet_rows["picky"]
    assert refused["replans"] > 0 and refused["fallback_replans"] == refused["replans"]


def test_the_table_says_what_planned_instead(meet_rows):
    frame = pd.DataFrame([meet_rows["picky"]])
    last = format_table3(frame, backend="picky").splitlines()[-1]
    n = meet_rows["picky"]["replans"]
    assert last == (
        f"picky refused {n} of {n} re-plans (100%) in 1 of 1 runs; enumerate planned those"
    )
    assert "refused" not in format_table3(pd.DataFrame([meet_rows["max_product"]]))
