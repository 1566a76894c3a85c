"""One registry of inference backends, one Protocol, one budget type.

A backend turns a :class:`~factorgraph_nl.graph.grounding_graph.GroundingGraph` into a
:class:`~factorgraph_nl.graph.plan.Plan`. The built-in ones (``enumerate``, ``beam``,
``max_product``, ``pgmpy``) register with the same decorator a third party uses::

    from factorgraph_nl.inference.registry import Budget, backend

    @backend("mine")
    class Mine:
        name = "mine"

        def plan(self, graph, *, budget=Budget()):
            return graph.best_plan_exhaustive()

Backend names are the command line's names (``fgnl compare --backends``, ``fgnl run
--backend``); :func:`get_backend` raises :class:`~factorgraph_nl.errors.BackendError`
listing the valid names for an unknown one, which the CLI turns into exit status 2.

Every backend honours a :class:`Budget` (seconds, or candidate path pairs scored) and
returns its best plan so far when it runs out. What a search did (candidates scored,
notes) is reported through :func:`report`, which :func:`collect_stats` gathers.
"""

from __future__ import annotations

import contextlib
import contextvars
import importlib
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from factorgraph_nl.errors import BackendError

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.graph.plan import Plan

__all__ = [
    "BACKENDS",
    "UNLIMITED",
    "Backend",
    "Budget",
    "BudgetClock",
    "SearchStats",
    "backend",
    "backend_names",
    "can_run",
    "collect_stats",
    "get_backend",
    "report",
    "run_backend",
    "unregister",
]

#: name -> backend instance. Filled by :func:`backend`; the built-ins load on first use.
BACKENDS: dict[str, Backend] = {}
_BUILTIN_MODULES = (
    "factorgraph_nl.inference.enumerate",
    "factorgraph_nl.inference.beam",
    "factorgraph_nl.inference.max_product",
    "factorgraph_nl.inference.pgmpy",
)
_loaded = False


@dataclass(frozen=True)
class Budget:
    """How much a backend may spend: wall-clock seconds and/or candidate path pairs.

    None means unlimited. A backend stops at whichever limit it reaches first and returns
    the best plan it has.

    Examples
    --------
    >>> Budget(max_seconds=0.5).max_candidates is None
    True
    >>> Budget(max_candidates=0)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.BackendError: max_candidates must be positive 0; fix: ...
    """

    max_seconds: float | None = None
    max_candidates: int | None = None

    def __post_init__(self) -> None:
        for name in ("max_seconds", "max_candidates"):
            value = getattr(self, name)
            if value is not None and not value > 0:
                raise BackendError(
                    f"{name} must be positive", value=value, fix="pass a value > 0, or None"
                )

    def start(self) -> BudgetClock:
        """A clock that counts time and candidates against this budget.

        Examples
        --------
        >>> clock = Budget(max_candidates=10).start()
        >>> clock.charge(4); clock.remaining_candidates(), clock.exhausted()
        (6, False)
        """
        return BudgetClock(self, time.perf_counter())


#: No limit at all: the default budget.
UNLIMITED = Budget()


@dataclass
class BudgetClock:
    """Time and candidates spent against a :class:`Budget` (see :meth:`Budget.start`).

    Examples
    --------
    >>> clock = Budget(max_candidates=3).start()
    >>> clock.charge(3); clock.exhausted()
    True
    """

    budget: Budget
    started: float
    candidates: int = 0

    def charge(self, candidates: int) -> None:
        """Count ``candidates`` path pairs (or joint assignments) as scored.

        Examples
        --------
        >>> clock = Budget().start(); clock.charge(5); clock.candidates
        5
        """
        self.candidates += int(candidates)

    def elapsed(self) -> float:
        """Seconds since the clock started.

        Examples
        --------
        >>> Budget().start().elapsed() >= 0
        True
        """
        return time.perf_counter() - self.started

    def remaining_candidates(self) -> int | None:
        """Candidates still allowed (None: unlimited).

        Examples
        --------
        >>> Budget().start().remaining_candidates() is None
        True
        """
        if self.budget.max_candidates is None:
            return None
        return max(0, self.budget.max_candidates - self.candidates)

    def exhausted(self) -> bool:
        """Whether either limit has been reached.

        Examples
        --------
        >>> Budget(max_seconds=1e-9).start().exhausted()
        True
        """
        left = self.remaining_candidates()
        if left is not None and left <= 0:
            return True
        return self.budget.max_seconds is not None and self.elapsed() >= self.budget.max_seconds


@runtime_checkable
class Backend(Protocol):
    """What an inference backend provides.

    ``name`` is its registry (and CLI) name; ``plan`` returns the best plan within the
    budget. A backend may also define ``can_run(graph) -> bool | str``: True when it can
    plan on ``graph``, else False or a string saying why not (see :func:`can_run`).

    Examples
    --------
    >>> isinstance(get_backend("enumerate"), Backend)
    True
    """

    name: str

    def plan(self, graph: GroundingGraph, *, budget: Budget = UNLIMITED) -> Plan:
        """The best plan for ``graph`` found within ``budget``.

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> plan = get_backend("enumerate").plan(example_graph())
        >>> plan.backend, plan.assignment["landmark[1]"]
        ('enumerate', 'kitchen')
        """
        ...


@dataclass
class SearchStats:
    """What a search reported: candidate path pairs scored and free-form notes.

    Examples
    --------
    >>> with collect_stats() as stats:
    ...     report(candidates=12, note="exact")
    >>> stats.candidates, stats.notes
    (12, ['exact'])
    """

    candidates: int | None = None
    notes: list[str] = field(default_factory=list)
    extra: dict[str, Any] = field(default_factory=dict)


_STATS: contextvars.ContextVar[SearchStats | None] = contextvars.ContextVar(
    "fgnl_search_stats", default=None
)


@contextlib.contextmanager
def collect_stats() -> Iterator[SearchStats]:
    """Gather what backends :func:`report` inside the ``with`` block.

    Examples
    --------
    >>> with collect_stats() as stats:
    ...     pass
    >>> stats.candidates is None
    True
    """
    stats = SearchStats()
    token = _STATS.set(stats)
    try:
        yield stats
    finally:
        _STATS.reset(token)


def report(*, candidates: int | None = None, note: str | None = None, **extra: Any) -> None:
    """Tell the current :func:`collect_stats` block what the search did (no-op outside one).

    Examples
    --------
    >>> report(candidates=3)  # nobody is collecting: nothing happens
    """
    stats = _STATS.get()
    if stats is None:
        return
    if candidates is not None:
        stats.candidates = int(candidates)
    if note:
        stats.notes.append(note)
    stats.extra.update(extra)


def backend(name: str, *, replace: bool = False) -> Callable[[Any], Any]:
    """Register a backend under ``name``: decorate a class (registered as ``cls()``) or an object.

    Re-registering the same class is allowed; another one under a taken name needs
    ``replace=True``.

    Examples
    --------
    >>> @backend("doc-example")
    ... class Exhaustive:
    ...     name = "doc-example"
    ...     def plan(self, graph, *, budget=Budget()):
    ...         return graph.best_plan_exhaustive()
    >>> "doc-example" in backend_names()
    True
    >>> unregister("doc-example")
    """

    def wrap(target: Any) -> Any:
        instance = target() if isinstance(target, type) else target
        if not callable(getattr(instance, "plan", None)):
            raise BackendError(
                "a backend needs a plan(graph, *, budget) method", value=name, fix="define plan"
            )
        old = BACKENDS.get(name)
        changed = old is not None and type(old).__qualname__ != type(instance).__qualname__
        if changed and not replace:
            raise BackendError(
                "backend already registered",
                value=name,
                fix="choose another name or pass replace=True to @backend(...)",
            )
        if getattr(instance, "name", None) != name:
            try:
                instance.name = name
            except AttributeError:  # frozen dataclass: its name field must already agree
                raise BackendError(
                    "backend's name disagrees with its registry name", value=name
                ) from None
        BACKENDS[name] = instance
        return target

    return wrap


def unregister(name: str) -> None:
    """Remove a backend (unknown names are ignored).

    Examples
    --------
    >>> unregister("no-such-backend")
    """
    BACKENDS.pop(name, None)


def _load_builtins() -> None:
    global _loaded
    if not _loaded:
        _loaded = True
        for module in _BUILTIN_MODULES:
            importlib.import_module(module)
        # User plugins (FGNL_PLUGINS, entry points) may register backends as well as families.
        from factorgraph_nl.models.registry import load_plugins

        load_plugins()


def backend_names() -> list[str]:
    """The registered backend names, built-ins first in their documented order.

    Examples
    --------
    >>> backend_names()[:4]
    ['enumerate', 'beam', 'max_product', 'pgmpy']
    """
    _load_builtins()
    builtin = [n.rsplit(".", 1)[1] for n in _BUILTIN_MODULES]
    return sorted(BACKENDS, key=lambda n: builtin.index(n) if n in builtin else len(builtin))


def get_backend(name: str) -> Backend:
    """The backend registered as ``name``; BackendError listing the valid names otherwise.

    Examples
    --------
    >>> get_backend("beam").name
    'beam'
    >>> get_backend("bfs")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.BackendError: unknown backend 'bfs'; valid choices: ...
    """
    names = backend_names()
    found = BACKENDS.get(str(name).strip())
    if found is None:
        raise BackendError(
            "unknown backend",
            value=name,
            choices=names,
            fix="use one of the listed names (fgnl compare --backends a,b)",
        )
    return found


def run_backend(backend_: Any, graph: GroundingGraph, budget: Budget | None = None) -> Plan:
    """``backend_.plan(graph, budget=...)``, with a user backend's failures named.

    A backend outside this package that raises, or returns something that is not a
    :class:`~factorgraph_nl.graph.plan.Plan`, is a one-line BackendError naming it (a bug in the
    user's backend, not in fgnl); built-in backends' errors pass through unchanged.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> run_backend(get_backend("enumerate"), example_graph()).backend
    'enumerate'
    >>> class Broken:
    ...     name = "broken"
    ...     def plan(self, graph, *, budget=UNLIMITED):
    ...         return None
    >>> run_backend(Broken(), example_graph())  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.BackendError: backend 'broken' returned None, not a Plan; fix: ...
    """
    from factorgraph_nl.errors import FgnlError
    from factorgraph_nl.graph.plan import Plan

    if getattr(backend_, "plans_events", False):
        from factorgraph_nl.graph.events import gated_waiting

        if gated_waiting(graph):  # a clause held back by its condition: it must not start
            graph = graph.with_candidates(robot=graph.evidence.robot.select([0]))

    def call() -> Plan:
        return backend_.plan(graph) if budget is None else backend_.plan(graph, budget=budget)

    name = getattr(backend_, "name", type(backend_).__name__)
    if type(backend_).__module__ in _BUILTIN_MODULES:
        return call()
    try:
        found = call()
    except FgnlError:
        raise
    except Exception as err:  # the user's backend: say whose
        raise BackendError(
            f"backend {name!r} raised",
            value=f"{type(err).__name__}: {err}",
            fix="fix the backend's plan(), or choose another with --backend",
        ) from None
    if not isinstance(found, Plan):
        raise BackendError(
            f"backend {name!r} returned {type(found).__name__ if found is not None else None},"
            " not a Plan",
            fix="return graph.plan(assignment) (a factorgraph_nl.graph.plan.Plan) from plan()",
        )
    return found


def can_run(backend_: Any, graph: GroundingGraph) -> tuple[bool, str]:
    """Ask a backend whether it can plan on ``graph``: (ok, reason); ok without ``can_run``.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> can_run(get_backend("enumerate"), example_graph())
    (True, '')
    """
    if not getattr(backend_, "plans_events", False):
        from factorgraph_nl.graph.events import event_refusal

        refusal = event_refusal(graph, getattr(backend_, "name", type(backend_).__name__))
        if refusal:
            return False, refusal
    check = getattr(backend_, "can_run", None)
    if check is None:
        return True, ""
    answer = check(graph)
    if isinstance(answer, str):
        return False, answer or "refused"
    return bool(answer), "" if answer else "refused"
