"""max_product on graphs built from commands, verb factors included: no refusals, and never
worse than enumeration, beam search or the optimum over every pathlet sequence."""

from __future__ import annotations

import pytest

from factorgraph_nl.inference.beam import BeamSearch
from factorgraph_nl.inference.enumerate import Enumerate
from factorgraph_nl.inference.max_product import MaxProduct
from factorgraph_nl.models.learned import use_models
from factorgraph_nl.testing.conformance import (
    built_graphs,
    check_built_graphs,
    every_path_optimum,
)


@pytest.mark.parametrize("variant", ["learned", "geometric"])
def test_max_product_reaches_the_optimum_over_every_pathlet_sequence(variant) -> None:
    use_models(variant)
    report = check_built_graphs(MaxProduct(), n_graphs=12, seed=0)
    assert report.ran == 12 and report.max_error <= 1e-9


def test_the_check_fails_a_search_that_stays_within_the_graphs_candidates() -> None:
    # The built graphs' breadth-first candidates are one pathlet deep: enumeration of them
    # misses deeper plans, which the check must notice.
    use_models("geometric")
    with pytest.raises(AssertionError, match="optimum over every path"):
        check_built_graphs(Enumerate(), n_graphs=12, seed=0)


@pytest.mark.parametrize("variant", ["learned", "geometric"])
def test_never_costlier_than_enumerate_or_beam(variant) -> None:
    use_models(variant)
    for i, graph in enumerate(built_graphs(10, seed=1)):
        product = MaxProduct().plan(graph).cost
        assert product <= Enumerate().plan(graph).cost + 1e-9, f"graph {i}"
        assert product <= BeamSearch().plan(graph).cost + 1e-9, f"graph {i}"
        assert product <= every_path_optimum(graph) + 1e-9, f"graph {i}"


def test_the_graphs_have_verb_factors_about_a_person() -> None:
    graphs = built_graphs(12, seed=0)
    verbs = {f.family for g in graphs for f in g.factors if f.kind == "verb"}
    assert {"follow", "meet", "avoid"} & verbs
    assert any("person_path[person]" in f.variables for g in graphs for f in g.factors)


def test_on_willow_never_costlier_than_enumerate() -> None:
    # Willow graphs hold 100-2,000 pathlet sequences; max_product is not exact over them
    # all (docs/inference.md), but it scores every candidate enumeration does.
    use_models("learned")
    for i, graph in enumerate(built_graphs(4, seed=0, world="willow")):
        product = MaxProduct().plan(graph)
        assert product.cost <= Enumerate().plan(graph).cost + 1e-9, f"graph {i}"
        assert product.cost == pytest.approx(sum(product.factor_costs.values()))
