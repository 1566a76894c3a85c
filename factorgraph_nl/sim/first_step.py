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
from dataclasses import replace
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
    from factorgraph_nl.control.references import resolve_references
    from factorgraph_nl.graph.structure import GroundingWarning
    from factorgraph_nl.world.entities import PersonObservation

    world = scenario.load_world() if world is None else world
    robot = scenario.resolve(scenario.robot_at, world)
    people = {
        person.name: PersonObservation(
            person.name,
            scenario.resolve(person.at, world),
            person.speaker,
            aliases=person.description,  # "the woman in the red shirt" names her
            nameless=getattr(person, "crowd", False),
        )
        for person in scenario.people
    }
    # Pronouns with nobody mentioned before them: the person in view (or refused here).
    sdcs = resolve_references(
        getattr(parsed, "sdcs", parsed),
        world,
        robot,
        {name: p.position for name, p in people.items()},
        speaker=scenario.speaker,
    )
    parsed = replace(parsed, sdcs=sdcs) if hasattr(parsed, "sdcs") else sdcs
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", GroundingWarning)
        graph = build_graph(parsed, world, history=robot, people=people)
    for warning in caught:
        if issubclass(warning.category, GroundingWarning):
            match = _UNMATCHED.search(str(warning.message))
            if match is None:
                continue  # an unmodelled verb or relation: neutral, shown as a note
            raise _unknown_landmark(match.group("phrase"), scenario, world)
    _check_reachable(graph, world, robot)
    _check_turn_places(getattr(parsed, "sdcs", parsed), world)
    return graph


def _check_turn_places(sdcs: Any, world: Any) -> None:
    """Refuse a turn "at" a landmark that is neither a part of the corridors nor a place of
    the map: the planner would turn at whichever junction comes, as if it were not said.

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> world = default_scenario().load_world()
    >>> _check_turn_places(parse_command("Turn left at the kitchen.").sdcs, world)
    >>> _check_turn_places(parse_command("At the dry erase board turn left.").sdcs, world)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.UnknownNameError: clause 1 turns at a landmark that is no place \
of the map 'the dry erase board'; ...
    """
    from factorgraph_nl.language.routes import names_a_junction, route_steps
    from factorgraph_nl.world.places import place_named_in

    for k, step in enumerate(route_steps(sdcs)):
        if step is None or step.kind != "turn" or step.at is None:
            continue
        if names_a_junction(step.at) or place_named_in(world, step.at) is not None:
            continue
        raise UnknownNameError(
            f"clause {k + 1} turns at a landmark that is no place of the map",
            value=step.at,
            choices=dict.fromkeys(world.places.names()),
            fix="name one of these places, a junction ('at the next junction'), "
            "or leave the place out",
        )


def _check_reachable(graph: Any, world: Any, robot: Any) -> None:
    """Refuse a landmark whose every grounding lies where the robot's roadmap cannot go.

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> scenario = default_scenario()
    >>> world = scenario.load_world()
    >>> graph = scenario_graph(parse_command("Go to the kitchen."), scenario, world)
    >>> _check_reachable(graph, world, scenario.resolve(scenario.robot_at, world))  # reachable
    """
    from factorgraph_nl.errors import FgnlError, GraphError

    for k, sdc in enumerate(graph.sdcs):
        variable = f"landmark[{k}]"
        if variable not in graph.variables:
            continue
        fixed = [e for e in graph.domain_entities(variable) if e.kind in ("place", "object")]
        if not fixed or len(fixed) < len(graph.domain_entities(variable)):
            continue  # a person (they move), or some grounding that is not a fixed place
        problems = []
        for entity in fixed:
            try:
                world.roadmap.route(robot, world.roadmap.free_point_in(entity.region))
            except FgnlError as err:
                problems.append(f"{entity.kind} {entity.name!r}: {err.what}")
                continue
            break
        else:
            raise GraphError(
                f"clause {k + 1}'s landmark cannot be reached on the roadmap from the robot's "
                f"start ({'; '.join(problems)})",
                value=sdc.landmark_text,
                fix="name a place the robot can drive to, or start the robot where it can",
            )


def _unknown_landmark(phrase: str, scenario: Any, world: Any) -> UnknownNameError:
    """ "Nothing in the world matches", with a "did you mean" and the objects among the choices.

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> scenario = default_scenario()
    >>> err = _unknown_landmark("the kitchn", scenario, scenario.load_world())
    >>> err.fix.startswith("did you mean 'kitchen'? ")
    True
    """
    from factorgraph_nl.models.landmarks import _SYNONYMS
    from factorgraph_nl.world.naming import suggestion_text

    people = [person.name for person in scenario.people]
    described = [d for person in scenario.people for d in person.description]
    if phrase.strip().lower() == "me":
        fix = "mark the person who speaks with speaker: true in the scenario (--scenario FILE)"
    else:
        who = f"a person of the scenario ({', '.join(people)})" if people else "a person"
        fix = f"name {who} or a place of the map, or give a --scenario FILE with them"
    places = world.places
    classes = places.object_classes()
    # The choices: places, object classes and people. Aliases, the numbered object names
    # ("couch 2"), the words for a class ("fridge") and descriptions are suggested only.
    choices = list(places.names()) + classes + people
    spoken = [word for word, meaning in _SYNONYMS.items() if meaning in classes]
    names = [*choices, *places.referable_names(), *spoken, *described]
    return UnknownNameError(
        "nothing in the world matches",
        value=phrase,
        choices=dict.fromkeys(choices),
        fix=suggestion_text(phrase, names) + fix,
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
