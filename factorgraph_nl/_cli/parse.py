"""``fgnl parse COMMAND [--json]``: print the SDCs of a command (docs/formats.md)."""

from __future__ import annotations

import json

import click


def _cell(value: str | None) -> str:
    return "-" if value is None else value


def _has_family(sdc) -> bool:  # type: ignore[no-untyped-def]
    """Whether a planner verb family is registered for the lemma (wait, stop, return, ...)."""
    from factorgraph_nl.models.registry import names

    return (sdc.verb_lemma or "") in names("verb")


def format_table(result) -> str:  # type: ignore[no-untyped-def]
    """A readable table of a ParseResult: one row per SDC.

    Examples
    --------
    >>> from factorgraph_nl.language import parse_command
    >>> print(format_table(parse_command("Walk to the lounge")))
    #  figure  verb        relation  landmark
    1  you     walk (go)   to        the lounge
    >>> print(format_table(parse_command("Dance, then stop")).splitlines()[1:3])
    ['1  you     dance (unmodelled)  -         -', '2  you     stop                -         -']
    """
    rows = [("#", "figure", "verb", "relation", "landmark")]
    notes: list[str] = []
    for number, sdc in enumerate(result.sdcs, start=1):
        data = sdc.to_json()
        verb = _cell(data["verb"])
        if sdc.verb_name is not None and sdc.verb_name != sdc.verb_lemma:
            verb += f" ({sdc.verb_name})"
        elif sdc.verb is not None and not sdc.verb_modelled and not _has_family(sdc):
            verb += " (unmodelled)"
        if sdc.negated:
            verb = "NOT " + verb
        landmark = _cell(data["landmark"])
        if sdc.landmark_refers_to is not None:
            landmark += f" -> {sdc.landmark_refers_to}"
        rows.append((str(number), data["figure"], verb, _cell(data["relation"]), landmark))
        notes += [f"SDC {number}: {note}" for note in sdc.notes]
    widths = [max(len(row[i]) for row in rows) for i in range(5)]
    lines = [
        "  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip()
        for row in rows
    ]
    if result.unknown_words:
        notes.append("did not understand: " + ", ".join(result.unknown_words))
    return "\n".join(lines + notes)


@click.command("parse")
@click.argument("command_words", nargs=-1, required=True, metavar="COMMAND")
@click.option("--json", "as_json", is_flag=True, help="Print the JSON form (docs/formats.md).")
def command(command_words: tuple[str, ...], as_json: bool) -> None:
    """Print the SDCs (figure, verb, relation, landmark) of COMMAND."""
    from factorgraph_nl.language import parse_command

    result = parse_command(" ".join(command_words))
    if as_json:
        click.echo(json.dumps(result.to_json(), ensure_ascii=False))
        if result.unknown_words:
            click.echo(
                "fgnl: note: did not understand: " + ", ".join(result.unknown_words), err=True
            )
    else:
        click.echo(format_table(result))
