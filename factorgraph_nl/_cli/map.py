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
