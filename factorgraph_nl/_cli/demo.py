"""``fgnl demo``: the built-in demo.

Until the closed loop exists (issue 7) the demo draws the built-in Willow Garage map
with its roadmap, places and objects into ``demo.png`` in the current folder.
"""

from __future__ import annotations

from pathlib import Path

import click


@click.command("demo")
@click.option(
    "--out", "out_path", default="demo.png", show_default=True, help="Where to write the picture."
)
def command(out_path: str) -> None:
    """Draw the built-in map, roadmap, places and objects (the closed loop comes later)."""
    from factorgraph_nl.world import load_world
    from factorgraph_nl.world.draw import check_format, draw_world

    check_format(out_path)  # before the slow part, so a bad --out fails at once
    world = load_world("willow")
    draw_world(world, out_path)
    click.echo(f"built-in map: {world.summary()}")
    click.echo(f"wrote {Path(out_path).resolve()}")
