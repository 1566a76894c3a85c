"""``fgnl demonstrate SCENARIO --verb V --out DIR``: record a demonstration by driving the robot.

A window shows the map, the places and the people moving as the scenario says; the arrow
keys or WASD drive the robot, space pauses, Enter ends and saves ``DIR/V-<n>.json``
(:mod:`factorgraph_nl.sim.recorder`). ``fgnl train --demonstrations DIR`` adds the files to
the training set. ``--keys`` plays a key script instead of opening a window (for scripts and
documentation builds): space-separated ``KEY:STEPS`` items hold a key (``w``, ``a``, ``s``,
``d``, or ``wd`` for two at once, ``-`` for none) for that many simulation steps.
"""

from __future__ import annotations

import click

from factorgraph_nl.errors import FgnlError


def parse_keys(script: str) -> list[tuple[str, int]]:
    """``"d:30 wd:5 -:10"`` -> ``[("d", 30), ("wd", 5), ("", 10)]``.

    Examples
    --------
    >>> parse_keys("d:30 -:5")
    [('d', 30), ('', 5)]
    >>> parse_keys("x:3")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: --keys item names a key that does not drive 'x:3'; ...
    """
    out: list[tuple[str, int]] = []
    for item in script.split():
        keys, _, count = item.partition(":")
        keys = "" if keys == "-" else keys.lower()
        if not count.isdigit():
            raise FgnlError(
                "--keys item is not KEY:STEPS", value=item, fix='write e.g. --keys "d:30 w:10"'
            )
        if any(k not in "wasd" for k in keys):
            raise FgnlError(
                "--keys item names a key that does not drive",
                value=item,
                choices=["w", "a", "s", "d", "-"],
                fix="use w, a, s, d (combined, like wd) or - for no key",
            )
        out.append((keys, int(count)))
    return out


def play_keys(recorder, script: list[tuple[str, int]]) -> None:  # type: ignore[no-untyped-def]
    """Drive ``recorder`` by sending key events to its figure, then press Enter.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from factorgraph_nl.sim.recorder import DemonstrationRecorder
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> recorder = DemonstrationRecorder(default_scenario(), "go")
    >>> play_keys(recorder, [("d", 5)])
    >>> recorder.ended, len(recorder.simulation.robot_history())
    (True, 6)
    """
    from matplotlib.backend_bases import KeyEvent

    figure = recorder.figure()

    def send(kind: str, key: str) -> None:
        name = f"key_{kind}_event"
        figure.canvas.callbacks.process(name, KeyEvent(name, figure.canvas, key))

    for keys, steps in script:
        for key in keys:
            send("press", key)
        for _ in range(steps):
            if recorder.ended:
                break
            recorder.tick()
        for key in keys:
            send("release", key)
    send("press", "enter")


def _interactive(backend: str) -> bool:
    """Whether a matplotlib backend opens windows.

    Examples
    --------
    >>> _interactive("agg"), _interactive("TkAgg")
    (False, True)
    """
    return backend.lower() not in {"agg", "pdf", "ps", "svg", "cairo", "template", "pgf"}


@click.command("demonstrate")
@click.argument("scenario")
@click.option("--verb", "verb", required=True, help="The verb you demonstrate (one word).")
@click.option("--out", "out_dir", required=True, help="Folder to save the demonstration in.")
@click.option("--person", "person", default=None, help="The person the verb is about.")
@click.option(
    "--keys", "keys", default=None, help='Play a key script instead of a window: "d:30 w:10".'
)
def command(scenario: str, verb: str, out_dir: str, person: str | None, keys: str | None) -> None:
    """Drive the robot through SCENARIO (a file or built-in name) to demonstrate VERB."""
    from pathlib import Path

    import matplotlib

    from factorgraph_nl.fileio.outputs import check_output_folder
    from factorgraph_nl.sim.recorder import DemonstrationRecorder
    from factorgraph_nl.sim.scenario import builtin_scenario_path, load_scenario

    script = parse_keys(keys) if keys is not None else None
    if script is None and not _interactive(matplotlib.get_backend()):
        raise FgnlError(
            "no window can open: matplotlib's backend is not interactive",
            value=matplotlib.get_backend(),
            fix="run where a display is available (or set MPLBACKEND=TkAgg), or pass --keys",
        )
    target = Path(out_dir).absolute()
    existing = target
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    check_output_folder(existing, option="--out")
    path = scenario if Path(scenario).is_file() else builtin_scenario_path(scenario)
    recorder = DemonstrationRecorder(load_scenario(path), verb, person=person)
    if script is not None:
        matplotlib.use("Agg")
        play_keys(recorder, script)
    else:
        recorder.show()
    saved = recorder.save(target)
    steps = len(recorder.simulation.robot_history())
    click.echo(f"wrote {saved} ({steps} steps, {recorder.simulation.time:.1f} s)")
