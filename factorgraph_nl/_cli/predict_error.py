"""``fgnl predict-error``: how well people are predicted in crowds (ADE/FDE over 3 s).

See :mod:`factorgraph_nl.evaluation.prediction_error`.
"""

from __future__ import annotations

import json

import click


@click.command("predict-error")
@click.option(
    "--maps",
    "maps",
    default=None,
    help="Comma-separated shipped maps (default: willow, aws-small-house, tuw-freihaus-eg).",
)
@click.option(
    "--seconds", type=float, default=60.0, show_default=True, help="Simulated seconds per crowd."
)
@click.option("--json", "json_path", default=None, help="Write every number to FILE.json.")
@click.option("--plot", "plot_path", default=None, help="Write error against time to FILE.png.")
@click.option("--quick", is_flag=True, help="One crowd per map, 15 s (a smoke check).")
@click.option(
    "--from-json",
    "saved_path",
    default=None,
    help="Report or plot a saved --json result instead of measuring.",
)
def command(
    maps: str | None,
    seconds: float,
    json_path: str | None,
    plot_path: str | None,
    quick: bool,
    saved_path: str | None,
) -> None:
    """Prediction error of people in seeded crowds: the predictors side by side."""
    from factorgraph_nl.errors import FgnlError
    from factorgraph_nl.evaluation.prediction_error import (
        CROWDS,
        MAPS,
        format_prediction_errors,
        measure_prediction,
        plot_prediction_errors,
    )
    from factorgraph_nl.fileio.outputs import check_output_path

    chosen = list(MAPS) if maps is None else [m.strip() for m in maps.split(",") if m.strip()]
    unknown = [m for m in chosen if m not in MAPS]
    if unknown or not chosen:
        raise FgnlError(
            "--maps names a map the measurement has no crowd for",
            value=maps,
            choices=sorted(MAPS),
            fix="give a comma-separated list of those maps, or leave --maps out",
        )
    if not seconds > 4.0 or seconds != seconds or seconds == float("inf"):
        raise FgnlError(
            "--seconds must be a finite number of simulated seconds above 4",
            value=seconds,
            fix="give e.g. --seconds 60",
        )
    if json_path is not None:
        check_output_path(json_path, option="--json", suffixes=[".json"])
    if plot_path is not None:
        check_output_path(plot_path, option="--plot", suffixes=[".png"])
    if saved_path is not None:
        result = _load(saved_path)
    else:
        crowds = CROWDS[:1] if quick else CROWDS
        result = measure_prediction(chosen, crowds, seconds=15.0 if quick else seconds)
    for line in format_prediction_errors(result):
        click.echo(line)
    if json_path is not None:
        with open(json_path, "w", encoding="utf-8") as out:
            json.dump(result, out, indent=2)
            out.write("\n")
        click.echo(f"wrote {json_path}")
    if plot_path is not None:
        plot_prediction_errors(result, plot_path)
        click.echo(f"wrote {plot_path}")


def _load(path: str) -> dict:
    """A saved result, or a one-line error naming what is wrong with the file."""
    from factorgraph_nl.errors import FgnlError

    try:
        with open(path, encoding="utf-8") as saved:
            result = json.load(saved)
        missing = [key for key in ("maps", "overall", "horizon_s") if key not in result]
        if missing:
            raise KeyError(missing[0])
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise FgnlError(
            f"cannot read a saved prediction result ({type(err).__name__})",
            value=path,
            fix="pass a file that fgnl predict-error --json wrote, unedited",
        ) from None
    return result
