"""``fgnl doctor``: what is installed, what is missing and what to install, places that fit."""

from __future__ import annotations

from pathlib import Path

from factorgraph_nl._cli.doctor import requirements
from factorgraph_nl.cli import main
from factorgraph_nl.world.places import builtin_places_path


def test_doctor_reports_versions_extras_and_graphviz(capsys) -> None:
    assert main(["doctor"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("python 3.")
    assert "numpy " in out and "optional extras:" in out and "graphviz: " in out
    assert "  test: installed" in out  # the suite runs with the test extra


def test_a_missing_extra_says_what_to_install() -> None:
    reqs = requirements(["numpy>=1", 'no-such-pkg-xyz>=1; extra == "fancy"'])
    assert [(r.name, r.extra, r.installed() is None) for r in reqs][1] == (
        "no-such-pkg-xyz",
        "fancy",
        True,
    )


def test_places_of_another_map_do_not_fit(capsys) -> None:
    repo = Path(__file__).resolve().parents[1]
    house = str(repo / "factorgraph_nl/data/maps/aws-small-house/aws-small-house.yaml")
    willow_places = str(builtin_places_path("willow"))
    assert main(["doctor", "--map", house, "--places", willow_places]) == 1
    out = capsys.readouterr().out
    assert "do NOT fit" in out and "leaves the map" in out
    assert main(["doctor", "--map", "willow"]) == 0
    assert "places of map 'willow': fit the map" in capsys.readouterr().out
