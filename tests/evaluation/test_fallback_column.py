"""Re-plans a backend refuses are counted (``fallback_replans``) and reported under Table 3."""

from pathlib import Path

import pandas as pd
import pytest

from factorgraph_nl.evaluation.corpus import load_corpus
from factorgraph_nl.evaluation.runner import evaluate_entry
from factorgraph_nl.evaluation.table import format_table3

TINY = Path(__file__).resolve().parent / "tiny_corpus"


@pytest.fixture(scope="module")
def meet_rows():
    # "meet" grounds on a person's whole path: max_product cannot decompose it over pathlets.
    (entry,) = [e for e in load_corpus(TINY) if e.id == "tiny_meet_guest"]
    return {
        backend: evaluate_entry(entry, backend=backend, demonstrators=False)
        for backend in ("enumerate", "max_product")
    }


def test_refused_replans_are_counted(meet_rows):
    assert meet_rows["enumerate"]["fallback_replans"] == 0
    refused = meet_rows["max_product"]
    assert refused["replans"] > 0 and refused["fallback_replans"] == refused["replans"]


def test_the_table_says_what_planned_instead(meet_rows):
    frame = pd.DataFrame([meet_rows["max_product"]])
    last = format_table3(frame, backend="max_product").splitlines()[-1]
    n = meet_rows["max_product"]["replans"]
    assert last == (
        f"max_product refused {n} of {n} re-plans (100%) in 1 of 1 runs; enumerate planned those"
    )
    assert "refused" not in format_table3(pd.DataFrame([meet_rows["enumerate"]]))
