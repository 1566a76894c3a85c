"""``fgnl places suggest MAP --out FILE.places.yaml``: rooms and corridors for a places file.

Splits the map's free space at door-wide narrowings (:mod:`factorgraph_nl.world.rooms`) and
writes one polygon per room (``room_1`` ...) and corridor (``corridor_1`` ...) for the user
to rename; ``fgnl map --map MAP --places FILE`` draws them for checking.
"""

from __future__ import annotations

import click

from factorgraph_nl.world.rooms import CORRIDOR_RATIO, DOOR_WIDTHS, MIN_AREA


@click.group("places")
def command() -> None:
    """Make places files: suggest the rooms and corridors of a map."""


@command.command("suggest")
@click.argument("map_name", metavar="MAP")
@click.option("--out", "out_path", required=True, help="The places file to write (.yaml).")
@click.option(
    "--door-width",
    type=float,
    default=None,
    help="Openings narrower than this (m) separate rooms (default: the width between "
    f"{DOOR_WIDTHS[0]:g} and {DOOR_WIDTHS[1]:g} m that separates the most).",
)
@click.option(
    "--min-area",
    type=float,
    default=MIN_AREA,
    show_default=True,
    help="Smaller regions (m^2) join a neighbour.",
)
def suggest(map_name: str, out_path: str, door_width: float | None, min_area: float) -> None:
    """Suggest rooms and corridors of MAP (a built-in name or a map_server YAML)."""
    from factorgraph_nl.fileio.outputs import atomic_output, check_output_path
    from factorgraph_nl.world.maps import load_map
    from factorgraph_nl.world.places_file import load_places
    from factorgraph_nl.world.roadmap import build_roadmap
    from factorgraph_nl.world.rooms import places_yaml, suggest_rooms

    check_output_path(out_path, option="--out", suffixes=[".yaml", ".yml"])
    if door_width is not None and not door_width > 0:
        raise click.UsageError(f"--door-width must be positive (got {door_width}); fix: e.g. 1.0")
    if not min_area > 0:
        raise click.UsageError(f"--min-area must be positive (got {min_area}); fix: e.g. 2.0")
    occupancy = load_map(map_name)
    roadmap = build_roadmap(occupancy)
    found = suggest_rooms(
        occupancy, door_width=door_width, min_area=min_area, reachable=roadmap.reachable
    )
    with atomic_output(out_path, option="--out") as tmp:
        tmp.write_text(places_yaml(list(found.rooms), occupancy.name), encoding="utf-8")
        load_places(tmp, occupancy)  # what is written must read back as a places file
    kinds = [r.kind for r in found.rooms]
    click.echo(
        f"wrote {out_path}: {kinds.count('room')} rooms, {kinds.count('corridor')} corridors "
        f"(split at openings under {found.door_width:g} m; a corridor is over "
        f"{CORRIDOR_RATIO:g} times as long as wide)"
    )
    if found.left_out:
        click.echo(
            f"left out {found.left_out} region(s) the robot cannot reach on the roadmap "
            "(see why: fgnl map)"
        )
    click.echo(f"check them: fgnl map --map {map_name} --places {out_path} --out rooms.png")
