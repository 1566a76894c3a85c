"""``fgnl doctor [--map FILE.yaml] [--places FILE]``: check an install, say what to add.

Prints the versions of Python, factorgraph_nl and its dependencies; which optional extras
(``pip install -e '.[NAME]'``) are installed in full; whether graphviz's ``dot`` is on
``PATH`` (it lays out the SVG/PNG factor graphs of ``fgnl graph``; without it matplotlib
draws them); and, for a map, whether its places file fits it (every place on the map and
on floor the robot can reach). For everything missing it prints what to install. Exit
status 0 when the install works (missing extras are optional), 1 when a dependency is
missing or the places do not fit the map.
"""

from __future__ import annotations

import re
import shutil
import sys
from dataclasses import dataclass
from importlib import metadata
from typing import Any

import click

__all__ = ["Requirement", "check_places", "command", "requirements"]

_NAME = re.compile(r"^\s*([A-Za-z0-9][A-Za-z0-9._-]*)")
_EXTRA = re.compile(r"""extra\s*==\s*["']([^"']+)["']""")


@dataclass(frozen=True)
class Requirement:
    """One dependency of factorgraph_nl: its name, the extra it belongs to (None: core).

    Examples
    --------
    >>> Requirement("numpy", None).installed() is not None
    True
    >>> Requirement("no-such-package-here", "docs").installed() is None
    True
    """

    name: str
    extra: str | None

    def installed(self) -> str | None:
        """The installed version, or None when it is not installed.

        Examples
        --------
        >>> Requirement("click", None).installed() is not None
        True
        """
        try:
            return metadata.version(self.name)
        except metadata.PackageNotFoundError:
            return None


def requirements(lines: list[str] | None = None) -> list[Requirement]:
    """factorgraph_nl's declared dependencies (from its installed metadata), core first.

    Parameters
    ----------
    lines : list of str, optional
        Requirement strings as ``importlib.metadata.requires`` gives them; default the
        installed package's own.

    Examples
    --------
    >>> reqs = requirements(['numpy>=1.26', 'sphinx>=7.2; extra == "docs"'])
    >>> [(r.name, r.extra) for r in reqs]
    [('numpy', None), ('sphinx', 'docs')]
    """
    if lines is None:
        try:
            lines = metadata.requires("factorgraph_nl") or []
        except metadata.PackageNotFoundError:
            lines = []
    found = []
    for line in lines:
        name = _NAME.match(line)
        if name is None:
            continue
        extra = _EXTRA.search(line)
        found.append(Requirement(name.group(1), extra.group(1) if extra else None))
    return sorted(found, key=lambda r: (r.extra is not None, r.extra or "", r.name.lower()))


def check_places(map_name: str, places_path: str | None) -> list[str]:
    """Problems with a map's places file: an empty list when every place fits the map.

    A place fits when it lies on the map and holds floor the robot can reach on the
    roadmap; loading the world checks the file's syntax and the reachability, and each
    place's centre is checked against the map's extent.

    Examples
    --------
    >>> check_places("willow", None)
    []
    >>> check_places("atlantis", None)[0].startswith("unknown built-in map 'atlantis'")
    True
    """
    from factorgraph_nl.errors import FgnlError
    from factorgraph_nl.world import load_world

    try:
        world = load_world(map_name, places=places_path)
    except FgnlError as err:
        return [str(err)]
    xmin, xmax, ymin, ymax = world.map.extent()
    problems = []
    for place in world.places.places:
        x, y = (float(v) for v in place.centroid)
        if not (xmin <= x <= xmax and ymin <= y <= ymax):
            problems.append(
                f"place {place.name!r} lies off the map (centre {x:.1f}, {y:.1f}; the map spans "
                f"x {xmin:.1f}..{xmax:.1f}, y {ymin:.1f}..{ymax:.1f}); fix its coordinates"
            )
    return problems


def _graphviz() -> tuple[bool, str]:
    from factorgraph_nl.render.factor_graph import graphviz_available

    if graphviz_available():
        return True, f"found {shutil.which('dot')}: fgnl graph lays out SVG/PNG with graphviz"
    return False, (
        "not found: fgnl graph draws SVG/PNG factor graphs with matplotlib instead; for "
        "graphviz layouts install it (Debian/Ubuntu: apt-get install graphviz; macOS: brew "
        "install graphviz; conda: conda install graphviz)"
    )


def report(map_name: str | None, places_path: str | None) -> tuple[list[str], bool]:
    """The doctor's lines and whether the install works.

    Examples
    --------
    >>> lines, ok = report(None, None)
    >>> ok, lines[0].startswith("python ")
    (True, True)
    """
    import factorgraph_nl

    lines = [f"python {sys.version.split()[0]} ({sys.executable})"]
    version = getattr(factorgraph_nl, "__version__", None) or _version("factorgraph_nl")
    lines.append(f"factorgraph_nl {version} ({factorgraph_nl.__file__})")
    ok = True
    reqs = requirements()
    core = [r for r in reqs if r.extra is None]
    missing_core = [r.name for r in core if r.installed() is None]
    lines.append("dependencies:")
    for r in core:
        lines.append(f"  {r.name} {r.installed() or 'MISSING'}")
    if missing_core:
        ok = False
        lines.append(f"  install the missing ones: pip install {' '.join(missing_core)}")
    extras = sorted({r.extra for r in reqs if r.extra})
    lines.append("optional extras:")
    for extra in extras:
        members = [r for r in reqs if r.extra == extra]
        absent = [r.name for r in members if r.installed() is None]
        if absent:
            lines.append(
                f"  {extra}: not installed (missing {', '.join(absent)}); "
                f"install: pip install -e '.[{extra}]' from a clone"
            )
        else:
            lines.append(f"  {extra}: installed")
    _, words = _graphviz()
    lines.append(f"graphviz: {words}")
    if map_name is not None or places_path is not None:
        name = map_name or "willow"
        problems = check_places(name, places_path)
        where = f" ({places_path})" if places_path else ""
        if problems:
            ok = False
            lines.append(f"places of map {name!r}{where}: do NOT fit")
            lines += [f"  {p}" for p in problems]
        else:
            lines.append(f"places of map {name!r}{where}: fit the map")
    lines.append("all good" if ok else "problems found: see above for what to install or fix")
    return lines, ok


def _version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "(not installed as a package)"


@click.command("doctor")
@click.option("--map", "map_name", default=None, help="A built-in map name or a map YAML file.")
@click.option("--places", "places_path", default=None, help="A places@1 file to check against.")
def command(map_name: str | None, places_path: str | None) -> Any:
    """Check the install: versions, extras, graphviz, and whether places fit a map."""
    from factorgraph_nl.cli import set_exit_status

    lines, ok = report(map_name, places_path)
    click.echo("\n".join(lines))
    set_exit_status(0 if ok else 1)
