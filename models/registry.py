"""Registries of factor families, filled by decorators.

A *family* is the Python function behind one kind of factor: the verb model for
"follow", the spatial-relation model for "past", the landmark model for places. The
grounding graph looks families up by name here; the built-in ones (in
:mod:`factorgraph_nl.models.verbs`, :mod:`factorgraph_nl.models.relations`,
:mod:`factorgraph_nl.models.landmarks`, :mod:`factorgraph_nl.models.figure`) are
declared with the same decorators a user's module uses, so a new verb is a few lines::

    from factorgraph_nl.models.registry import verb

    @verb("approach")
    def approach(figure, landmark, *, dt):      # (N, T, 2) arrays in
        gap = np.linalg.norm(figure[:, -1] - landmark[:, -1], axis=-1)
        return -gap                              # (N,) log-scores out

Signatures (all arrays are float, time runs along axis 1, history first then future):

- verb: ``fn(figure (N,T,2), landmark (N,T,2) or None, **context) -> (N,)``
- relation: ``fn(path (N,K,2), landmark: Region, **context) -> (N,)``
- landmark, figure: ``fn(phrase: str, entities: Sequence[Entity], **context) -> (E,)``

User modules are loaded by importing them; for the command line, list them (``.py``
files or importable module names, separated by ``os.pathsep``) in the environment
variable ``FGNL_PLUGINS``, or expose them as entry points in the group
``factorgraph_nl.families`` of an installed package. Both are loaded with the built-ins.

The keyword context a function may ask for (it receives only the names it declares,
or everything when it takes ``**kwargs``): ``dt`` (seconds per state), ``history_steps``
(how many leading states are history; the last of them is the current state),
``world`` and ``visibility``. Results are log-scores: 0 is certain, ``-inf`` impossible.
"""

from __future__ import annotations

import contextlib
import importlib
import importlib.metadata
import importlib.util
import inspect
import os
import sys
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from factorgraph_nl.errors import FgnlError, GraphError, UnknownNameError

__all__ = [
    "CONTEXT_NAMES",
    "KINDS",
    "Family",
    "builtin_families",
    "figure",
    "in_families",
    "landmark",
    "load_plugin",
    "load_plugins",
    "lookup",
    "names",
    "register",
    "relation",
    "unregister",
    "verb",
]

#: The family kinds, one registry each.
KINDS: tuple[str, ...] = ("verb", "relation", "landmark", "figure")
#: Keyword context the graph offers to a family.
CONTEXT_NAMES: tuple[str, ...] = ("dt", "history_steps", "world", "visibility")

_REGISTRIES: dict[str, dict[str, Family]] = {kind: {} for kind in KINDS}
_BUILTIN_MODULES = (
    "factorgraph_nl.models.verbs",
    "factorgraph_nl.models.relations",
    "factorgraph_nl.models.landmarks",
    "factorgraph_nl.models.figure",
    "factorgraph_nl.models.learned",
)
# The hand-written families that builtin_families() restores (not the learned ones).
_GEOMETRIC_MODULES = tuple(m for m in _BUILTIN_MODULES if not m.endswith(".learned"))
_builtins_loaded = False
# The first registration of every name by a built-in module, kept so tests (and users)
# can go back to the geometric built-ins after learned models replaced them.
_BUILTINS: dict[str, dict[str, Family]] = {kind: {} for kind in KINDS}
# Built-in aliases a user's family took over, restored when that family is unregistered.
_SHADOWED: dict[str, dict[str, Family]] = {kind: {} for kind in KINDS}


@dataclass(frozen=True)
class Family:
    """One registered factor family: a name and the function that scores it.

    Examples
    --------
    >>> import numpy as np
    >>> fam = Family("verb", "still", lambda figure, landmark, *, dt: np.zeros(len(figure)),
    ...              frozenset({"dt"}), "example")
    >>> fam(np.zeros((2, 3, 2)), None, dt=1.0, world=None).tolist()
    [0.0, 0.0]
    """

    kind: str
    name: str
    function: Callable[..., Any]
    context: frozenset[str]
    module: str

    def __call__(self, *args: Any, **context: Any) -> Any:
        """Call the function with the context names it accepts (``"*"``: all of them).

        A user's family (not a built-in) that raises, or (verbs and relations) returns
        other than one score per row of its first argument, is a GraphError naming it.
        """
        if "*" not in self.context:
            context = {k: v for k, v in context.items() if k in self.context}
        if self.module.startswith(_BUILTIN_MODULES):
            return self.function(*args, **context)
        try:
            result = self.function(*args, **context)
        except FgnlError:
            raise
        except Exception as err:  # the user's code: say whose
            raise GraphError(
                f"the {self.kind} family {self.name!r} (module {self.module}) raised",
                value=f"{type(err).__name__}: {err}",
                fix="fix the family's function",
            ) from None
        if self.kind in ("verb", "relation") and args and hasattr(args[0], "__len__"):
            rows = len(args[0])
            shape = np.shape(result)
            if np.size(result) != rows or (len(shape) > 1 and max(shape) != np.size(result)):
                raise GraphError(
                    f"the {self.kind} family {self.name!r} must return one log-score per "
                    f"path ({rows})",
                    value=f"shape {shape}",
                    fix="return an array of shape (N,) for the N paths it was given",
                )
        return result

    @property
    def description(self) -> str:
        """The first line of the function's docstring (or its name).

        Examples
        --------
        >>> lookup("landmark", "place").description
        'log p(phrase | place): name/alias/room-type match, else what the objects in it suggest.'
        """
        doc = inspect.getdoc(self.function) or self.name
        return doc.strip().splitlines()[0]


def _accepted_context(function: Callable[..., Any]) -> frozenset[str]:
    params = inspect.signature(function).parameters.values()
    if any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params):
        return frozenset({"*"})
    return frozenset(p.name for p in params if p.name in CONTEXT_NAMES)


def _check_context(kind: str, name: str, function: Callable[..., Any]) -> None:
    # A keyword-only argument the graph never passes would fail only at the first graph.
    for p in inspect.signature(function).parameters.values():
        if (
            p.kind is inspect.Parameter.KEYWORD_ONLY
            and p.name not in CONTEXT_NAMES
            and p.default is inspect.Parameter.empty
        ):
            raise GraphError(
                f"the {kind} family {name!r} asks for an unknown keyword argument",
                value=p.name,
                choices=CONTEXT_NAMES,
                fix="ask only for these, or give the argument a default",
            )


def _same_function(a: Callable[..., Any], b: Callable[..., Any]) -> bool:
    # The same definition imported twice (by module name, or from its file path).
    if getattr(a, "__qualname__", None) != getattr(b, "__qualname__", None):
        return False
    if a.__module__ == b.__module__:
        return True
    code_a, code_b = getattr(a, "__code__", None), getattr(b, "__code__", None)
    return code_a is not None and code_b is not None and code_a.co_filename == code_b.co_filename


def _normal(name: str) -> str:
    return " ".join(str(name).lower().split())


def register(
    kind: str,
    name: str,
    function: Callable[..., Any],
    *,
    aliases: tuple[str, ...] = (),
    replace: bool = False,
) -> Family:
    """Register ``function`` as the ``kind`` family ``name`` (and its aliases).

    Re-registering the same function (same module and qualified name, as when a user's
    module is imported twice) is allowed; replacing a different one needs ``replace=True``.

    Examples
    --------
    >>> import numpy as np
    >>> def hover(figure, landmark):
    ...     return np.zeros(len(figure))
    >>> register("verb", "hover", hover).name
    'hover'
    >>> unregister("verb", "hover")
    """
    if kind not in _REGISTRIES:
        raise UnknownNameError("unknown family kind", value=kind, choices=KINDS)
    if not callable(function):
        raise GraphError(f"a {kind} family must be callable", value=repr(function))
    for key in (name, *aliases):
        if not _normal(key):
            raise GraphError(f"a {kind} family needs a name", value=key, fix="give a word")
    _check_context(kind, name, function)
    if not function.__module__.startswith(_BUILTIN_MODULES):
        # Built-ins first, so a user's family meets the built-in names (and may shadow a
        # built-in alias) whatever the import order.
        _load_builtins()
    family = Family(kind, _normal(name), function, _accepted_context(function), function.__module__)
    registry = _REGISTRIES[kind]
    for key in (_normal(name), *(_normal(a) for a in aliases)):
        old = registry.get(key)
        same = old is not None and _same_function(old.function, function)
        if old is not None and not same and not replace and _is_builtin_alias(old, key):
            # A user's family may take over a name that is only a built-in alias (a
            # plugin's own "beyond" over the built-in reading as "past"); unregistering
            # the user's family gives the alias back.
            _SHADOWED[kind].setdefault(key, old)
        elif old is not None and not same and not replace:
            raise GraphError(
                f"{kind} already registered",
                value=key,
                fix=f"choose another name or pass replace=True to @{kind}(...)",
            )
        registry[key] = family
        if function.__module__.startswith(_GEOMETRIC_MODULES):
            _BUILTINS[kind].setdefault(key, family)
    return family


def _is_builtin_alias(family: Family, key: str) -> bool:
    return family.name != key and family.module.startswith(_BUILTIN_MODULES)


def unregister(kind: str, name: str) -> None:
    """Remove a family (and every alias that points at it); unknown names are ignored.

    A built-in alias the family had taken over points at its built-in family again.

    Examples
    --------
    >>> unregister("verb", "no such verb")
    """
    registry = _REGISTRIES[kind]
    family = registry.get(_normal(name))
    for key in [k for k, v in registry.items() if v is family]:
        del registry[key]
        shadowed = _SHADOWED[kind].pop(key, None)
        if shadowed is not None:
            registry[key] = shadowed


def _decorator(kind: str) -> Callable[..., Callable[[Callable[..., Any]], Callable[..., Any]]]:
    def decorate(
        name: str, *, aliases: tuple[str, ...] = (), replace: bool = False
    ) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
        def wrap(function: Callable[..., Any]) -> Callable[..., Any]:
            register(kind, name, function, aliases=aliases, replace=replace)
            return function

        return wrap

    decorate.__name__ = kind
    decorate.__doc__ = f"""Declare a {kind} family: ``@{kind}("name", aliases=(...))``.

    Examples
    --------
    >>> import numpy as np
    >>> @{kind}("example-{kind}")
    ... def example(*args):
    ...     return np.zeros(1)
    >>> "example-{kind}" in names("{kind}")
    True
    >>> unregister("{kind}", "example-{kind}")
    """
    return decorate


verb = _decorator("verb")
relation = _decorator("relation")
landmark = _decorator("landmark")
figure = _decorator("figure")


#: Environment variable listing user modules (files or module names) to load.
PLUGINS_VARIABLE = "FGNL_PLUGINS"
_ENTRY_POINT_GROUP = "factorgraph_nl.families"


def load_plugin(spec: str) -> None:
    """Import a user module that declares families: a ``.py`` file path or a module name.

    Examples
    --------
    >>> load_plugin("factorgraph_nl.models.verbs")
    >>> load_plugin("no/such/file.py")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.GraphError: plugin file not found 'no/such/file.py'; fix: ...
    """
    if spec.endswith(".py") or os.sep in spec:
        path = Path(spec).expanduser()
        if not path.is_file():
            raise GraphError(
                "plugin file not found",
                value=spec,
                fix=f"list existing .py files or module names in {PLUGINS_VARIABLE}",
            )
        # Executed afresh each time: re-declaring the same functions is allowed, and a
        # family unregistered since the last load comes back.
        name = f"fgnl_plugin_{path.stem}"
        module_spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(module_spec)
        sys.modules[name] = module
        try:
            module_spec.loader.exec_module(module)
        except FgnlError:
            raise
        except Exception as err:  # the user's code: say which plugin and what it raised
            raise _broken(spec, err) from None
        return
    try:
        importlib.import_module(spec)
    except ImportError as err:
        raise GraphError(
            "plugin module cannot be imported", value=spec, fix=f"check {PLUGINS_VARIABLE}: {err}"
        ) from None
    except FgnlError:
        raise
    except Exception as err:
        raise _broken(spec, err) from None


def _broken(spec: str, err: Exception) -> GraphError:
    where = f" (line {err.lineno})" if isinstance(err, SyntaxError) and err.lineno else ""
    detail = str(err).replace("\n", " ")
    return GraphError(
        "plugin failed while loading",
        value=spec,
        fix=f"fix the plugin, or remove it from {PLUGINS_VARIABLE}: "
        f"{type(err).__name__}{where}: {detail}",
    )


def load_plugins() -> None:
    """Load the built-in families, entry-point plugins and ``FGNL_PLUGINS`` (once).

    Everything that looks names up calls this; the backend registry calls it too, so a
    plugin that registers a backend is seen by ``fgnl compare --backends`` and ``run``.

    Examples
    --------
    >>> load_plugins()
    >>> "follow" in names("verb")
    True
    """
    _load_builtins()


def _load_builtins() -> None:
    global _builtins_loaded
    if not _builtins_loaded:
        _builtins_loaded = True
        for module in _BUILTIN_MODULES:
            importlib.import_module(module)
        for entry in importlib.metadata.entry_points(group=_ENTRY_POINT_GROUP):
            entry.load()
        for spec in os.environ.get(PLUGINS_VARIABLE, "").split(os.pathsep):
            if spec.strip():
                load_plugin(spec.strip())


@contextlib.contextmanager
def builtin_families() -> Iterator[None]:
    """Within the block, every built-in name maps to its geometric built-in family again.

    Learned models register over the built-in names (``replace=True``); this restores the
    hand-written families for the block, then puts everything back as it was.

    Examples
    --------
    >>> with builtin_families():
    ...     lookup("verb", "go").module
    'factorgraph_nl.models.verbs.go'
    """
    _load_builtins()
    saved = {kind: dict(registry) for kind, registry in _REGISTRIES.items()}
    try:
        for kind, families in _BUILTINS.items():
            _REGISTRIES[kind].update(families)
        yield
    finally:
        for kind, registry in saved.items():
            _REGISTRIES[kind].clear()
            _REGISTRIES[kind].update(registry)


def names(kind: str) -> list[str]:
    """The registered names (and aliases) of one family kind, sorted.

    Examples
    --------
    >>> {"go", "follow", "meet", "avoid", "bring"} <= set(names("verb"))
    True
    >>> "away from" in names("relation")
    True
    """
    _load_builtins()
    if kind not in _REGISTRIES:
        raise UnknownNameError("unknown family kind", value=kind, choices=KINDS)
    return sorted(_REGISTRIES[kind])


def lookup(kind: str, name: str) -> Family:
    """The family registered as ``name``; UnknownNameError listing the names otherwise.

    Examples
    --------
    >>> lookup("relation", "to").name
    'to'
    >>> lookup("verb", "dance")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.UnknownNameError: unknown verb 'dance'; valid choices: ...
    """
    choices = names(kind)
    family = _REGISTRIES[kind].get(_normal(name))
    if family is None:
        raise UnknownNameError(
            f"unknown {kind}",
            value=name,
            choices=choices,
            fix=f"use a listed {kind}, or declare one with "
            f"@{kind}({_normal(name)!r}) from factorgraph_nl.models.registry",
        )
    return family


def in_families(kind: str, name: str | None, families: Iterable[str]) -> bool:
    """Whether ``name`` is registered as one of ``families`` (itself, or an alias of one).

    An unknown name is in none.

    Examples
    --------
    >>> in_families("verb", "escort", {"bring"}), in_families("verb", "dance", {"bring"})
    (True, False)
    """
    if name is None:
        return False
    try:
        return lookup(kind, name).name in set(families)
    except UnknownNameError:
        return False
