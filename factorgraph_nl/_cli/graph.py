"""``fgnl graph``: draw the factor graph of a command's first planning step.

The command is parsed into SDCs, grounded in the scenario's world (the built-in default
scenario without ``--scenario``: Willow, one person named "person"), turned into a
:class:`~factorgraph_nl.graph.GroundingGraph` for the first planning step, and rendered
from its plain spec by :func:`factorgraph_nl.render.render`.
"""

from __future__ import annotations

import re
import warnings
from typing import Any

import click

from factorgraph_nl.errors import FgnlError, UnknownNameError

_UNMATCHED = re.compile(r"no place, object or person matches '(?P<phrase>.*?)'")


def _check_out_path(out_path: str, engine: str) -> None:
    # Fail before the (slow) world is loaded; render() checks again when writing.
    from factorgraph_nl._io import check_output_path
    from factorgraph_nl.render import SUFFIXES, graphviz_available

    target = check_output_path(out_path, option="--out", suffixes=SUFFIXES)
    if engine == "graphviz" and target.suffix.lower() != ".dot" and not graphviz_available():
        raise FgnlError(
            "the graphviz engine needs graphviz's 'dot' program on PATH",
            fix="install graphviz, or use --engine auto or --engine matplotlib",
        )


def scenario_graph(parsed: Any, scenario: Any, world: Any = None) -> Any:
    """The first-step grounding graph of a parsed command in a loaded scenario.

    Raises UnknownNameError (one line) when a landmark phrase matches no place, object or
    person of the scenario: the same test the controller fails a run on, made up front.
    ``fgnl run`` calls it before simulating, ``fgnl graph`` and ``fgnl compare`` to build
    the graph they show.

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> scenario_graph(parse_command("Follow Bob."), default_scenario())
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.UnknownNameError: nothing in the world matches 'bob'; ...
    """
    from factorgraph_nl.entities import PersonObservation
    from factorgraph_nl.graph import GroundingGraph
    from factorgraph_nl.grounding import GroundingWarning

    world = scenario.load_world() if world is None else world
    robot = scenario.resolve(scenario.robot_at, world)
    people = {
        person.name: PersonObservation(
            person.name, scenario.resolve(person.at, world), person.speaker
        )
        for person in scenario.people
    }
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", GroundingWarning)
        graph = GroundingGraph.build(parsed, world, history=robot, people=people)
    for warning in caught:
        if issubclass(warning.category, GroundingWarning):
            match = _UNMATCHED.search(str(warning.message))
            if match is None:
                continue  # an unmodelled verb or relation: neutral, shown as a note
            raise _unknown_landmark(match.group("phrase"), scenario, world)
    return graph


def _unknown_landmark(phrase: str, scenario: Any, world: Any) -> UnknownNameError:
    people = [person.name for person in scenario.people]
    if phrase.strip().lower() == "me":
        fix = "mark the person who speaks with speaker: true in the scenario (--scenario FILE)"
    else:
        who = f"a person of the scenario ({', '.join(people)})" if people else "a person"
        fix = f"name {who} or a place of the map, or give a --scenario FILE with them"
    return UnknownNameError(
        "nothing in the world matches",
        value=phrase,
        choices=list(world.places.names()) + people,
        fix=fix,
    )


def first_step_graph(command_text: str, scenario_path: str | None = None) -> Any:
    """The grounding graph of ``command_text`` at the first planning step of a scenario.

    The robot's history is its start; each scenario person is observed once, at their
    start. A landmark or figure phrase that matches nothing in the world is an error here
    (the planner would only warn): a picture of a graph grounded in nothing misleads.

    Examples
    --------
    >>> first_step_graph("")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.LanguageError: empty command; ...
    """
    from factorgraph_nl.language import parse_command
    from factorgraph_nl.sim.scenario import default_scenario, load_scenario

    parsed = parse_command(command_text)
    scenario = load_scenario(scenario_path) if scenario_path else default_scenario(command_text)
    return scenario_graph(parsed, scenario)


@click.command("graph")
@click.argument("command_text", metavar="COMMAND")
@click.option(
    "--scenario",
    "scenario_path",
    default=None,
    help="A scenario@1 YAML file (default: the built-in Willow scenario with one person).",
)
@click.option(
    "--out", "out_path", required=True, help="The file to write: FILE.svg, FILE.png or FILE.dot."
)
@click.option(
    "--engine",
    type=click.Choice(["auto", "graphviz", "matplotlib"]),
    default="auto",
    show_default=True,
    help="Layout for pictures: graphviz's dot when installed (auto), or matplotlib.",
)
def command(command_text: str, scenario_path: str | None, out_path: str, engine: str) -> None:
    """Render the factor graph of COMMAND's first planning step (SVG, PNG or DOT)."""
    _check_out_path(out_path, engine)
    graph = first_step_graph(command_text, scenario_path)
    for note in graph.warnings:  # unmodelled verbs and relations (their factors are neutral)
        click.echo(f"fgnl: warning: {note}", err=True)
    from factorgraph_nl.render import render

    spec = graph.to_spec()
    if not spec.title:
        spec = type(spec)(command_text, spec.nodes, spec.edges)
    result = render(spec, out_path, engine=engine)
    if result.note:
        click.echo(f"fgnl: note: {result.note}", err=True)
    click.echo(
        f"wrote {out_path}: {len(spec.sdc_indices)} SDC(s), {len(spec.variables)} variables, "
        f"{len(spec.factors)} factors, {len(spec.edges)} edges ({result.engine})"
    )
