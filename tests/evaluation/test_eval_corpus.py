"""The shipped evaluation corpora (the paper-style one and the held-out building's): valid
index, enough scenarios, nothing shared with training or with another corpus."""

import glob
import re
from pathlib import Path

import pytest
import yaml

from factorgraph_nl.evaluation.corpus import CATEGORIES, builtin_corpus_dir, load_corpus
from factorgraph_nl.evaluation.demonstrators import demonstrate
from factorgraph_nl.sim.scenario import load_scenario

DATA = Path(__file__).resolve().parents[2] / "factorgraph_nl" / "data"
JUDGED = {"go", "follow", "meet", "avoid", "bring"}
#: corpus folder under data/: (scenarios per category at least, maps every category uses)
CORPORA = {
    "evaluation": (10, {"willow", "aws-small-house"}),
    "evaluation_tuw": (3, {"tuw-freihaus-eg"}),  # a building no other corpus uses
}


def _normalise(text: str) -> str:
    text = re.sub(r"\[[A-Z]+ ", "", text).replace("]", "")  # drop the corpus's SDC brackets
    text = re.sub(r"[^a-z0-9' -]+", " ", text.lower())
    return " ".join(text.split())


@pytest.fixture(scope="module", params=sorted(CORPORA))
def folder(request):
    return request.param


@pytest.fixture(scope="module")
def corpus(folder):
    return load_corpus(DATA / folder)


@pytest.fixture(scope="module")
def scenarios(corpus):
    return {entry.id: load_scenario(entry.path) for entry in corpus}


def test_every_scenario_loads_with_a_command(corpus, scenarios):
    assert len(scenarios) == len(corpus)
    assert all(s.command and s.command.strip() for s in scenarios.values())
    assert len({s.seed for s in scenarios.values()}) == len(scenarios)  # own seed each


def test_counts_per_category_and_maps(folder, corpus):
    at_least, maps = CORPORA[folder]
    for category in CATEGORIES:
        entries = [e for e in corpus if e.category == category]
        assert len(entries) >= at_least, category
        assert {e.map for e in entries} >= maps, category
        scenario_maps = {load_scenario(e.path, check_world=False).map for e in entries}
        assert scenario_maps == {e.map for e in entries}, category  # the index says the truth
        commands = {load_scenario(e.path, check_world=False).command for e in entries}
        assert len(commands) == len(entries)  # a new wording per scenario


def test_gold_clauses_match_the_category(corpus):
    for entry in corpus:
        verbs = [e["verb"] for e in entry.expected if e.get("verb")]
        assert set(verbs) <= JUDGED, entry.id
        if entry.category == "compound":
            assert len(verbs) >= 2, entry.id
        else:
            assert verbs == [entry.category], entry.id


def test_no_command_shared_with_the_training_corpora_or_the_developer_scenarios(corpus):
    seen = set()
    for path in glob.glob(str(DATA / "language" / "corpus" / "*.txt")):
        for line in Path(path).read_text(encoding="utf-8").splitlines():
            if line.strip() and not line.startswith("#"):
                seen.add(_normalise(line))
    developer = [
        yaml.safe_load(Path(p).read_text()) for p in glob.glob(str(DATA / "scenarios" / "*.yaml"))
    ]
    seen |= {_normalise(d.get("command") or "") for d in developer}
    assert len(seen) > 1000  # the corpora were found
    for entry in corpus:
        command = load_scenario(entry.path, check_world=False).command
        assert _normalise(command) not in seen, command

    # Nor with any other shipped corpus (evaluation, evaluation_beyond, evaluation_tuw, ...).
    ours = {entry.path.resolve() for entry in corpus}
    others = {
        _normalise(yaml.safe_load(Path(p).read_text(encoding="utf-8")).get("command") or "")
        for p in glob.glob(str(DATA / "evaluation*" / "*" / "*.yaml"))
        if Path(p).resolve() not in ours
    }
    assert len(others) >= 18  # the other corpora were found
    for entry in corpus:
        assert _normalise(load_scenario(entry.path, check_world=False).command) not in others

    # No scenario set-up (map, robot start, people) is a developer scenario's either.
    def setup(data):
        return yaml.safe_dump({k: data.get(k) for k in ("map", "robot", "people")})

    developer_setups = {setup(d) for d in developer}
    for entry in corpus:
        assert setup(yaml.safe_load(entry.path.read_text())) not in developer_setups, entry.id


@pytest.mark.parametrize(
    "scenario_id",
    ["go_aws_bedroom", "follow_aws_guest_study", "meet_aws_ann_dining", "avoid_aws_man",
     "bring_aws_guest_study", "compound_aws_follow_guest_bathroom"],
)  # fmt: skip
def test_demonstrators_obey_small_house_scenarios(scenario_id):
    """Fairness: the scripted demonstrators obey (the judge's conditions are achievable)."""
    entry = next(e for e in load_corpus() if e.id == scenario_id)
    scenario = load_scenario(entry.path)
    for style in "AB":
        demo = demonstrate(scenario, scenario.load_world(), entry.expected, style)
        assert demo.verdict.ok, (style, demo.verdict.summary)


def test_index_is_the_builtin_folder():
    assert (builtin_corpus_dir() / "corpus.yaml").is_file()
