"""One exception hierarchy for everything a user can get wrong.

Every error message is one line that says what went wrong, the bad value, the valid
choices where there is a closed set, and how to fix it. The CLI prints the message and
exits with status 2; it never shows a traceback for these.
"""

from __future__ import annotations

from collections.abc import Iterable

__all__ = [
    "BackendError",
    "FgnlError",
    "GraphError",
    "LanguageError",
    "MapError",
    "ModelFileError",
    "PlacesError",
    "ScenarioError",
    "UnknownNameError",
]


def _quote(value: object) -> str:
    text = repr(value) if isinstance(value, str) else str(value)
    if len(text) <= 80:
        return text
    if isinstance(value, str) and "/" in value:
        return text[:30] + "..." + text[-47:]  # a long path keeps its file name
    return text[:77] + "..."


class FgnlError(Exception):
    """Base class of every error factorgraph_nl raises on bad input.

    Parameters
    ----------
    what : str
        What went wrong, as a short phrase.
    value : object, optional
        The offending value; shown quoted and shortened to 80 characters.
    choices : iterable of str, optional
        The valid choices, when the set is closed; shown sorted.
    fix : str, optional
        How to fix it.
    source : str, optional
        The file (or other source) the bad value came from.

    Examples
    --------
    >>> err = FgnlError("unknown backend", value="bfs", choices=["beam", "enumerate"],
    ...                 fix="pass a valid --backend")
    >>> print(err)
    unknown backend 'bfs'; valid choices: beam, enumerate; fix: pass a valid --backend
    >>> isinstance(MapError("no free space"), FgnlError)
    True
    """

    def __init__(
        self,
        what: str,
        *,
        value: object = None,
        choices: Iterable[str] | None = None,
        fix: str | None = None,
        source: str | None = None,
    ) -> None:
        self.what = what
        self.value = value
        self.choices = sorted(choices) if choices is not None else None
        self.fix = fix
        self.source = source
        super().__init__(self._format())

    def _format(self) -> str:
        parts = [self.what if self.value is None else f"{self.what} {_quote(self.value)}"]
        if self.source:
            parts[0] += f" (in {self.source})"
        if self.choices is not None:
            shown = self.choices[:30]
            more = "" if len(self.choices) <= 30 else f", ... ({len(self.choices)} in all)"
            parts.append("valid choices: " + (", ".join(shown) or "(none)") + more)
        if self.fix:
            parts.append("fix: " + self.fix)
        return "; ".join(parts).replace("\n", " ")


class MapError(FgnlError):
    """A map YAML or image that cannot be read or makes no sense."""


class PlacesError(FgnlError):
    """A places (semantic map) file that breaks the places@1 schema or the map."""


class ScenarioError(FgnlError):
    """A scenario file that breaks the scenario@1 schema or names unknown things."""


class LanguageError(FgnlError):
    """A command the language front end cannot turn into SDCs."""


class ModelFileError(FgnlError):
    """A trained parameter file that is missing, corrupt or of the wrong schema."""


class GraphError(FgnlError):
    """A grounding graph that cannot be built (for example, nothing to ground a phrase)."""


class BackendError(FgnlError):
    """An unknown inference backend, or one that cannot run on the given graph."""


class UnknownNameError(FgnlError):
    """A name (place, person, object, verb, relation, ...) that is not known."""
