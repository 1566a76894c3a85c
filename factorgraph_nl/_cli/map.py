"""``fgnl map``: draw the occupancy map, roadmap (Fig. 4), places and objects."""

from __future__ import annotations

import click


@click.command("map")
@click.option(
    "--map",
    "map_name",
    default="willow",
    show_default=True,
    help="A built-in map name or a ROS map_server YAML file.",
)
@click.option(
    "--places",
    "places_path",
    default=None,
    help="A places@1 YAML file (default: the built-in one, or NAME.places.yaml beside NAME.yaml).",
)
@click.option("--out", "out_path", required=True, help="The picture to write (.png, .svg or .pdf).")
def command(map_name: str, places_path: str | None, out_path: str) -> None:
    """Draw a map with its roadmap (junctions, ends, pathlets), places and objects."""
    from factorgraph_nl.fileio.outputs import check_output_path
    from factorgraph_nl.render.map_picture import check_format, draw_world
    from factorgraph_nl.world import load_world

    # Before the slow part, so a bad --out fails at once.
    check_output_path(out_path, option="--out")
    check_format(out_path)
    world = load_world(map_name, places=places_path)
    draw_world(world, out_path)
    click.echo(f"wrote {out_path}: {world.summary()}")
    explain_dropped(world.roadmap)


#: How many dropped roadmap components ``fgnl map`` lists (the longest first).
LISTED_DROPPED = 10


def explain_dropped(roadmap) -> None:  # type: ignore[no-untyped-def]
    """List the longest dropped roadmap components, where they are and why (one line each).

    Examples
    --------
    >>> from types import SimpleNamespace as S
    >>> from factorgraph_nl.world.roadmap import DroppedComponent
    >>> explain_dropped(S(dropped=(DroppedComponent(3, 2, 4.2, (1.0, 2.0), "island"),)))
    dropped roadmap components, longest first (each needs a fix in the map to be used):
      4.2 m of pathlets at x=1.0, y=2.0: an island: walls all round
    """
    if not roadmap.dropped:
        return
    click.echo(
        "dropped roadmap components, longest first (each needs a fix in the map to be used):"
    )
    for part in roadmap.dropped[:LISTED_DROPPED]:
        click.echo(
            f"  {part.length:.1f} m of pathlets at x={part.xy[0]:.1f}, y={part.xy[1]:.1f}: "
            f"{part.explanation()}"
        )
    if len(roadmap.dropped) > LISTED_DROPPED:
        rest = roadmap.dropped[LISTED_DROPPED:]
        click.echo(f"  ... and {len(rest)} more ({sum(p.length for p in rest):.1f} m)")
