"""The world the robot acts in: occupancy map, roadmap, places, visibility.

:func:`load_world` bundles them. A built-in map name ("willow") resolves to
``factorgraph_nl/data/maps/<name>/<name>.yaml`` and its ``<name>.places.yaml``; a YAML path
uses ``places=`` or ``NAME.places.yaml`` beside ``NAME.yaml``, else no places at all (the
summary says so). Worlds are cached per process by resolved paths and robot radius.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from factorgraph_nl.errors import FgnlError, MapError, PlacesError

if TYPE_CHECKING:  # importing the package must stay cheap: the roadmap pulls in scikit-image
    from factorgraph_nl.world.maps import OccupancyMap
    from factorgraph_nl.world.places import Places
    from factorgraph_nl.world.roadmap import Roadmap
    from factorgraph_nl.world.visibility import Visibility

__all__ = ["World", "default_places_path", "load_world", "world_from_map"]


@dataclass(eq=False)
class World:
    """A map with its roadmap, places, objects and line-of-sight queries.

    Examples
    --------
    >>> world = load_world("willow")
    >>> world.name, world.places.place("the kitchen").name
    ('willow', 'kitchen')
    >>> world.summary()  # doctest: +ELLIPSIS
    'willow: 540x587 cells @0.1 m, ... pathlets, 25 places, 41 objects...'
    """

    name: str
    map: OccupancyMap
    roadmap: Roadmap
    places: Places
    visibility: Visibility

    def summary(self) -> str:
        """One line: map size and resolution, pathlet, place and object counts, roadmap warnings.

        Examples
        --------
        >>> load_world("willow").summary().startswith("willow: 540x587 cells @0.1 m")
        True
        """
        rows, cols = self.map.shape
        text = (
            f"{self.name}: {cols}x{rows} cells @{self.map.resolution:g} m, "
            f"{len(self.roadmap.pathlets)} pathlets, "
        )
        if not self.places.source:
            text += "no places file (0 places, 0 objects)"
        else:
            text += f"{len(self.places.places)} places, {len(self.places.objects)} objects"
        # What the roadmap dropped (unreachable free-space components) is worth seeing.
        return "; ".join([text, *self.roadmap.warnings])


def _looks_like_path(text: str) -> bool:
    return "/" in text or "\\" in text or text.endswith((".yaml", ".yml")) or Path(text).exists()


def default_places_path(map_name: str | Path) -> Path | None:
    """The places file a map comes with, or None: ``NAME.places.yaml`` beside a map YAML
    path, or the built-in map's own.

    Examples
    --------
    >>> default_places_path("willow").name
    'willow.places.yaml'
    >>> default_places_path("/no/such/map.yaml") is None
    True
    """
    from factorgraph_nl.world.places import builtin_places_path

    if isinstance(map_name, Path) or _looks_like_path(str(map_name)):
        yaml_path = Path(map_name).expanduser().resolve()
        path = yaml_path.with_name(f"{yaml_path.stem}.places.yaml")
    else:
        path = builtin_places_path(str(map_name))
    return path if path.is_file() else None


def _resolve(map_name: str | Path, places: str | Path | None) -> tuple[str, str, str]:
    """(what to pass to load_map, resolved map YAML, places file or "")."""
    from factorgraph_nl.world.maps import builtin_map_path

    if isinstance(map_name, Path) or _looks_like_path(str(map_name)):
        yaml_path = Path(map_name).expanduser().resolve()
        map_arg = str(yaml_path)
    else:
        map_arg = str(map_name)
        yaml_path = builtin_map_path(map_arg).resolve()  # MapError listing the built-in names
    default_places = default_places_path(map_name)
    if places is not None:
        places_path = str(Path(places).expanduser().resolve())
    else:
        places_path = str(default_places.resolve()) if default_places is not None else ""
    return map_arg, str(yaml_path), places_path


def load_world(
    map: str | Path = "willow",
    *,
    places: str | Path | None = None,
    robot_radius: float = 0.3,
) -> World:
    """Load a map (built-in name or YAML path) with its roadmap, places and visibility.

    Raises MapError for a bad map or robot radius, and PlacesError for a bad places file or a
    place with no floor the robot can reach.

    Examples
    --------
    >>> load_world("willow") is load_world("willow")   # cached per process
    True
    >>> load_world("nowhere")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.MapError: unknown built-in map 'nowhere'; valid choices: ...willow...
    """
    if (
        isinstance(robot_radius, bool)
        or not isinstance(robot_radius, int | float)
        or not math.isfinite(robot_radius)
        or robot_radius <= 0
    ):
        raise MapError(
            "robot radius must be a positive number of metres",
            value=robot_radius,
            fix="use e.g. robot_radius=0.3",
        )
    map_arg, yaml_path, places_path = _resolve(map, places)
    return _load_world(map_arg, yaml_path, places_path, float(robot_radius))


@functools.lru_cache(maxsize=8)
def _load_world(map_arg: str, yaml_path: str, places_path: str, robot_radius: float) -> World:
    from factorgraph_nl.world.maps import load_map

    del yaml_path  # part of the cache key only
    occupancy_map = load_map(map_arg)
    return world_from_map(occupancy_map, places_path or None, robot_radius=robot_radius)


def world_from_map(
    occupancy_map: OccupancyMap,
    places: str | Path | None = None,
    *,
    robot_radius: float = 0.3,
) -> World:
    """The world of a map already in memory (a ROS ``/map``, say) and a places file.

    The places are checked against the map, and every place must hold free floor that the
    robot can reach on the roadmap (a PlacesError names the first that does not).

    Examples
    --------
    >>> import numpy as np
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> grid = np.full((12, 40), 100, dtype=np.int8)
    >>> grid[1:11, 1:39] = 0
    >>> world_from_map(OccupancyMap.from_array(grid, resolution=0.1, name="box")).summary()
    'box: 40x12 cells @0.1 m, 1 pathlets, no places file (0 places, 0 objects)'
    """
    from factorgraph_nl.world.places import Places
    from factorgraph_nl.world.places_file import load_places
    from factorgraph_nl.world.roadmap import build_roadmap
    from factorgraph_nl.world.visibility import Visibility

    places_path = str(places) if places else ""
    # the places file is checked before the (slower) roadmap is built
    loaded = load_places(places_path, occupancy_map) if places_path else Places.empty()
    roadmap = build_roadmap(occupancy_map, robot_radius=robot_radius)
    for place in loaded.places:
        try:
            point = roadmap.free_point_in(place)
        except FgnlError:
            point = None
        if point is None:
            raise PlacesError(
                "place has no free floor the robot can reach",
                value=place.name,
                source=places_path,
                fix=(
                    f"move or enlarge it over open floor connected to the corridors "
                    f"(robot radius {robot_radius:g} m)"
                ),
            )
    return World(
        name=occupancy_map.name,
        map=occupancy_map,
        roadmap=roadmap,
        places=loaded,
        visibility=Visibility(occupancy_map),
    )
