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
    """A map YAML or image that cannot be read or makes no sense.

    Examples
    --------
    >>> print(MapError("map resolution must be positive", value=-0.05, fix="set resolution > 0",
    ...                source="hall.yaml"))
    map resolution must be positive -0.05 (in hall.yaml); fix: set resolution > 0
    """


class PlacesError(FgnlError):
    """A places (semantic map) file that breaks the places@1 schema or the map.

    Examples
    --------
    >>> print(PlacesError("duplicate place name", value="kitchen", choices=["lounge", "kitchen"],
    ...                   fix="rename one", source="a.yaml"))
    duplicate place name 'kitchen' (in a.yaml); valid choices: kitchen, lounge; fix: rename one
    """


class ScenarioError(FgnlError):
    """A scenario file that breaks the scenario@1 schema or names unknown things.

    Examples
    --------
    >>> print(ScenarioError("unknown scenario key", value="robots", choices=["robot", "people"],
    ...                     fix="remove or rename the key"))
    unknown scenario key 'robots'; valid choices: people, robot; fix: remove or rename the key
    """


class LanguageError(FgnlError):
    """A command the language front end cannot turn into SDCs.

    Examples
    --------
    >>> print(LanguageError("the command has no words", value="", fix="type a command"))
    the command has no words ''; fix: type a command
    """


class ModelFileError(FgnlError):
    """A trained parameter file that is missing, corrupt or of the wrong schema.

    Examples
    --------
    >>> print(ModelFileError("wrong schema", value="params@0", choices=["params@1"],
    ...                      fix="retrain with fgnl train", source="verbs.json"))
    wrong schema 'params@0' (in verbs.json); valid choices: params@1; fix: retrain with fgnl train
    """


class GraphError(FgnlError):
    """A grounding graph that cannot be built (for example, nothing to ground a phrase).

    Examples
    --------
    >>> print(GraphError("nothing grounds", value="the moon", choices=["kitchen", "office"],
    ...                  fix="name a place on the map"))
    nothing grounds 'the moon'; valid choices: kitchen, office; fix: name a place on the map
    """


class BackendError(FgnlError):
    """An unknown inference backend, or one that cannot run on the given graph.

    Examples
    --------
    >>> print(BackendError("unknown backend", value="bfs", choices=["enumerate", "beam"],
    ...                    fix="pass a valid --backend"))
    unknown backend 'bfs'; valid choices: beam, enumerate; fix: pass a valid --backend
    """


class UnknownNameError(FgnlError):
    """A name (place, person, object, verb, relation, ...) that is not known.

    Examples
    --------
    >>> err = UnknownNameError("unknown relation", value="beneath", choices=["to", "past", "near"],
    ...                        fix="use a known relation")
    >>> print(err)
    unknown relation 'beneath'; valid choices: near, past, to; fix: use a known relation
    >>> isinstance(err, FgnlError), err.value
    (True, 'beneath')
    """
