"""The beyond-the-paper corpus (factorgraph_nl/data/evaluation_beyond): it loads, it is fair to
the parser (every command parses to its gold SDCs), and it is what its README says."""

from collections import Counter
from pathlib import Path

import pytest

from factorgraph_nl.evaluation.corpus import load_corpus
from factorgraph_nl.evaluation.runner import _parse_matches
from factorgraph_nl.language import parse_command
from factorgraph_nl.sim.scenario import load_scenario

FOLDER = Path(__file__).resolve().parents[2] / "factorgraph_nl" / "data" / "evaluation_beyond"


@pytest.fixture(scope="module")
def corpus():
    return load_corpus(FOLDER)


def test_it_loads_with_one_seed_and_one_wording_per_scenario(corpus):
    scenarios = [load_scenario(entry.path, check_world=False) for entry in corpus]
    assert len(scenarios) == 18
    assert len({s.seed for s in scenarios}) == len(scenarios)
    assert len({s.command for s in scenarios}) == len(scenarios)


def test_the_counts_are_the_readmes(corpus):
    counts = Counter(entry.category for entry in corpus)
    assert counts == {"go": 8, "follow": 2, "meet": 2, "avoid": 2, "bring": 2, "compound": 2}


def test_every_command_parses_to_its_gold_sdcs(corpus):
    for entry in corpus:
        command = load_scenario(entry.path, check_world=False).command
        parsed = [sdc.to_json() for sdc in parse_command(command).sdcs]
        assert _parse_matches(parsed, entry.expected), (entry.id, parsed)
