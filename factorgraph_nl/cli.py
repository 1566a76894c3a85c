"""The ``fgnl`` command line.

Each sub-command lives in its own module under ``factorgraph_nl._cli`` and is imported
only when it runs, so ``fgnl parse`` does not pay for pgmpy or matplotlib. Exit status:
0 success, 1 the run ended without obeying, 2 bad input or usage (one line on stderr),
3 an internal error (docs/formats.md lists them).
"""

from __future__ import annotations

import importlib
import os
import sys

import click

from factorgraph_nl.errors import FgnlError

# name -> (module under factorgraph_nl._cli, one-line help). Adding a command is one line.
COMMANDS: dict[str, tuple[str, str]] = {
    "bench": ("bench", "Benchmark the inference backends (latency, ratios, scaling)."),
    "compare": ("compare", "Plan a command with several backends and compare them."),
    "demo": ("demo", "Run the built-in demo on the built-in office map."),
    "demonstrate": ("demonstrate", "Record a demonstration of a verb by driving the robot."),
    "doctor": ("doctor", "Check the install: versions, extras, graphviz, places that fit a map."),
    "evaluate": ("evaluate", "Run the evaluation corpus: Table 3 and Fig. 7 of the paper."),
    "graph": ("graph", "Render the factor graph of a command's first planning step."),
    "map": ("map", "Draw a map with its roadmap, places and objects."),
    "places": ("places", "Make places files: suggest a map's rooms and corridors."),
    "parse": ("parse", "Print the SDCs (figure, verb, relation, landmark) of a command."),
    "predict-error": ("predict_error", "How well people are predicted in crowds (ADE/FDE, 3 s)."),
    "run": ("run", "Follow a command in simulation; write a trace and a picture."),
    "ros": ("ros", "Follow commands on a ROS 2 robot (needs the ros extra)."),
    "roc": ("roc", "ROC curves of the verb and relation models, across demonstrators and maps."),
    "train": ("train", "Regenerate the trained parameter files, deterministically."),
}


class _LazyGroup(click.Group):
    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted(COMMANDS)

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name not in COMMANDS:
            return None
        module = importlib.import_module(f"factorgraph_nl._cli.{COMMANDS[cmd_name][0]}")
        return module.command

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        # Listing help must not import every command module.
        rows = [(name, COMMANDS[name][1]) for name in self.list_commands(ctx)]
        with formatter.section("Commands"):
            formatter.write_dl(rows)

    def resolve_command(self, ctx, args):  # type: ignore[no-untyped-def]
        name = args[0] if args else None
        if name is not None and name not in COMMANDS and not name.startswith("-"):
            raise click.UsageError(
                f"unknown command {name!r}; valid choices: {', '.join(sorted(COMMANDS))}; "
                "fix: run 'fgnl --help'"
            )
        return super().resolve_command(ctx, args)


@click.group(cls=_LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="factorgraph_nl")
def cli() -> None:
    """Follow natural-language commands about motion, grounded in a factor graph."""
    preload_plugins()


def preload_plugins() -> None:
    """Import the modules named in ``FGNL_PLUGINS`` now, before any work.

    The model registry would import them lazily, in the middle of a run, and a plugin
    with a syntax error or one that raises at import would surface as an internal error.
    Loaded here, the failure is bad input (exit 2) naming the plugin.

    Examples
    --------
    >>> import os
    >>> os.environ["FGNL_PLUGINS"] = "factorgraph_nl.no_such_plugin"
    >>> try:
    ...     preload_plugins()
    ... except FgnlError as err:
    ...     print(str(err)[:32])
    ... finally:
    ...     del os.environ["FGNL_PLUGINS"]
    plugin module cannot be imported
    """
    from factorgraph_nl.models.registry import PLUGINS_VARIABLE, load_plugin

    specs = [s.strip() for s in os.environ.get(PLUGINS_VARIABLE, "").split(os.pathsep)]
    for spec in filter(None, specs):
        load_plugin(spec)  # (whatever the plugin raises comes back as a one-line GraphError)


def main(argv: list[str] | None = None) -> int:
    """Run ``fgnl``; return the exit status instead of raising.

    Examples
    --------
    >>> main(["no-such-command"])
    2
    """
    set_exit_status(0)
    try:
        cli.main(args=argv, prog_name="fgnl", standalone_mode=False)
    except FgnlError as err:
        click.echo(f"fgnl: error: {err}", err=True)
        return 2
    except click.exceptions.Exit as done:
        return int(done.exit_code)
    except _NoArgsIsHelp as bare:  # plain `fgnl`: the help, as click's groups do
        click.echo(bare.ctx.get_help() if bare.ctx is not None else bare.format_message())
        return 0
    except click.UsageError as err:
        click.echo(f"fgnl: error: {_usage_message(err)}", err=True)
        return 2
    except click.ClickException as err:
        click.echo(f"fgnl: error: {err.format_message()}", err=True)
        return 2
    except click.exceptions.Abort:
        click.echo("fgnl: aborted", err=True)
        return 130
    except KeyboardInterrupt:
        click.echo("fgnl: interrupted", err=True)
        return 130
    except Exception as err:  # a bug, not bad input: one line unless debugging
        if os.environ.get("FGNL_DEBUG"):
            raise
        click.echo(
            f"fgnl: internal error: {type(err).__name__}: {err}; "
            "fix: rerun with FGNL_DEBUG=1 and report the traceback",
            err=True,
        )
        return 3
    return _exit_status


_exit_status = 0
# click >= 8.2 raises this for a group run without a sub-command; older click exits itself.
_NoArgsIsHelp = getattr(click.exceptions, "NoArgsIsHelpError", ())


def _usage_message(err: click.UsageError) -> str:
    """Click's usage error as one line that says how to get help.

    Examples
    --------
    >>> _usage_message(click.UsageError("Missing argument 'COMMAND'."))
    "Missing argument 'COMMAND'; fix: run 'fgnl --help'"
    """
    message = " ".join(err.format_message().split()).rstrip(".")
    if "fix:" in message:
        return message
    where = err.ctx.command_path if err.ctx is not None else "fgnl"
    return f"{message}; fix: run '{where} --help'"


def set_exit_status(status: int) -> None:
    """Let a sub-command ask for a non-zero exit (1: ran, but did not obey).

    :func:`main` resets the status to 0 before each run and returns it at the end.

    Examples
    --------
    >>> import factorgraph_nl.cli as fgnl_cli
    >>> set_exit_status(1)  # a run that ended without obeying its command
    >>> fgnl_cli._exit_status
    1
    >>> set_exit_status(0)
    """
    global _exit_status
    _exit_status = status


def entry_point() -> None:
    """Console-script entry point: ``fgnl``.

    Runs :func:`main` on ``sys.argv`` and exits with its status.

    Examples
    --------
    >>> import sys
    >>> saved = sys.argv
    >>> sys.argv = ["fgnl", "no-such-command"]
    >>> try:
    ...     entry_point()
    ... except SystemExit as done:
    ...     print(done.code)  # bad input: exit status 2 (the message went to stderr)
    ... finally:
    ...     sys.argv = saved
    2
    """
    sys.exit(main())


if __name__ == "__main__":  # pragma: no cover
    entry_point()
