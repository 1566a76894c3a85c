"""Resolve the command's pronouns and "here"/"there" against what the robot sees, once.

The parser resolves what the words alone say (him -> the last person mentioned, there ->
the last place). A pronoun with nobody mentioned before it needs the world: the driver
calls :func:`resolve_references` with the first observation (robot and people positions),
before planning, so the referent is fixed for the whole run and an ambiguous one is
refused before any motion. The rule is :func:`factorgraph_nl.language.references.
resolve_reference`; this module only turns an observation into its inputs.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from factorgraph_nl.language.references import Sighting, resolve_reference
from factorgraph_nl.sdc import SDC

__all__ = ["resolve_references"]


def _sightings(
    world: Any, robot_xy: Any, people: Mapping[str, Any], speaker: str | None
) -> dict[str, Sighting]:
    robot = np.asarray(robot_xy, dtype=float).reshape(2)
    visibility = getattr(world, "visibility", None)
    found: dict[str, Sighting] = {}
    for name, xy in people.items():
        if xy is None:
            found[name] = Sighting(False, float("inf"), name == speaker)
            continue
        where = np.asarray(xy, dtype=float).reshape(2)
        seen = True
        if visibility is not None:
            seen = bool(visibility.is_visible(robot.reshape(1, 2), where)[0])
        found[name] = Sighting(seen, float(np.linalg.norm(where - robot)), name == speaker)
    return found


def resolve_references(
    sdcs: Sequence[SDC],
    world: Any,
    robot_xy: Any,
    people: Mapping[str, Any],
    *,
    speaker: str | None = None,
) -> tuple[SDC, ...]:
    """The clauses with every pronoun, "here" and "there" resolved (``landmark_refers_to``).

    ``people`` maps each person's name to their position now (None: not seen). A pronoun
    with no earlier person becomes the only, else the nearest, person the robot sees;
    "here" the speaker ("me"), or with nobody speaking the place the robot is in. Raises
    UnknownNameError (one line, the candidates listed) when that is ambiguous.

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> from factorgraph_nl.testing import corridor_world
    >>> sdcs = parse_command("Follow her.").sdcs
    >>> resolved = resolve_references(sdcs, corridor_world(), (2.0, 1.0), {"ann": (6.0, 1.0)})
    >>> resolved[0].landmark_refers_to
    'ann'
    """
    sightings: dict[str, Sighting] | None = None
    out: list[SDC] = []
    for sdc in sdcs:
        if sdc.landmark is None or sdc.landmark_refers_to not in (None, "here"):
            out.append(sdc)
            continue
        if sightings is None:
            sightings = _sightings(world, robot_xy, people, speaker)
        phrase = resolve_reference(sdc, sightings)
        if phrase == "you":  # "here" with nobody speaking: where the robot is
            places = getattr(getattr(world, "places", None), "containing", None)
            inside = places(np.asarray(robot_xy, dtype=float)) if places else []
            phrase = inside[0].name if inside else None
        elif phrase == "me":
            phrase = "speaker"
        if phrase is not None:
            sdc = replace(sdc, landmark_refers_to=phrase)
        out.append(sdc)
    return tuple(out)
