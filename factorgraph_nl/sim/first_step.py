"""The grounding graph of a command at the first planning step of a scenario.

What ``fgnl graph`` draws and ``fgnl compare`` plans on, and the check ``fgnl run`` makes
before simulating: every landmark phrase must match a place, object or person of the
scenario. Public, so a user's script can get the same graph::

    from factorgraph_nl.sim.first_step import first_step_graph
    graph = first_step_graph("Follow the person to the kitchen.")
"""

from __future__ import annotations

import re
import warnings
from typing import Any

from factorgraph_nl.errors import UnknownNameError

__all__ = ["first_step_graph", "scenario_graph"]

_UNMATCHED = re.compile(r"no place, object or person matches '(?P<phrase>.*?)'")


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
    from factorgraph_nl.control.graph_building import build_graph
    from factorgraph_nl.graph.structure import GroundingWarning
    from factorgraph_nl.world.entities import PersonObservation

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
        graph = build_graph(parsed, world, history=robot, people=people)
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
