"""One call for the controller to plan on a graph, whichever backend is chosen.

Backends come from :mod:`factorgraph_nl.inference.registry` (``enumerate``, ``beam``,
``max_product``, ``pgmpy`` and plug-ins). ``exact`` is always available too: the exact
optimum with each SDC's correspondence variables eliminated first
(:func:`factorgraph_nl.testing.exact_argmin`). The default is ``enumerate`` (the paper's
Alg. 1 over every candidate path pair): on the controller's graphs it finds the same
optimum as ``exact`` and was the fastest measured (40 ms against 66 ms mean per re-plan
on the demo; ``beam`` re-generates its own paths and took 1.6 s).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from factorgraph_nl.errors import BackendError

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph
    from factorgraph_nl.graph.plan import Plan

__all__ = [
    "DEFAULT_BACKEND",
    "FALLBACK_BACKEND",
    "backend_choices",
    "check_backend",
    "solve",
    "solve_or_fallback",
]

#: The backend ``fgnl run`` uses unless told otherwise.
DEFAULT_BACKEND = "enumerate"

#: What plans on a graph the chosen backend's ``can_run`` refuses (it plans on any graph).
FALLBACK_BACKEND = "enumerate"


def _registry() -> Any:
    try:
        from factorgraph_nl.inference import registry
    except ImportError:  # pragma: no cover - the inference package is optional
        return None
    return registry


def backend_choices() -> list[str]:
    """Every backend name the controller accepts (``exact`` first).

    Examples
    --------
    >>> backend_choices()[0]
    'exact'
    """
    registry = _registry()
    names = ["exact"]
    if registry is not None:
        try:
            names += [n for n in registry.backend_names() if n != "exact"]
        except ImportError:  # a built-in backend module is missing: offer what loaded
            names += [n for n in registry.BACKENDS if n != "exact"]
    return names


def check_backend(name: str) -> str:
    """``name`` if it is a known backend; BackendError listing the choices otherwise.

    Examples
    --------
    >>> check_backend("exact")
    'exact'
    >>> check_backend("nope")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.BackendError: unknown backend 'nope'; valid choices: ...exact...
    """
    name = str(name).strip()
    choices = backend_choices()
    if name not in choices:
        raise BackendError(
            "unknown backend", value=name, choices=choices, fix="pass --backend with a listed name"
        )
    return name


def solve(graph: GroundingGraph, backend: str = DEFAULT_BACKEND, budget: Any = None) -> Plan:
    """The best plan of ``graph`` by ``backend`` (a registry name or ``exact``).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> solve(example_graph(), "exact").assignment["landmark[1]"]
    'kitchen'
    """
    if backend == "exact":
        from factorgraph_nl.inference.exact import exact_argmin

        return exact_argmin(graph)
    registry = _registry()
    if registry is None:  # pragma: no cover
        raise BackendError("no inference backends installed", value=backend, choices=["exact"])
    return registry.run_backend(registry.get_backend(backend), graph, budget)


def solve_or_fallback(
    graph: GroundingGraph, backend: str = DEFAULT_BACKEND, budget: Any = None
) -> tuple[Plan, str]:
    """:func:`solve`, or :data:`FALLBACK_BACKEND` when ``backend`` refuses ``graph``; and why.

    The second value is empty when ``backend`` planned, else a note naming the refusal
    (``pgmpy`` refuses graphs of more than 12 variables, for one), so one re-plan falls
    back instead of the whole run failing.

    Examples
    --------
    >>> from factorgraph_nl.testing import corridor_world, sdc
    >>> from factorgraph_nl.control import build_graph
    >>> from factorgraph_nl.candidates.breadth_first import CandidateConfig
    >>> places = ("the kitchen", "the lounge", "the office", "the kitchen")
    >>> config = CandidateConfig(depth=2, max_paths=10, horizon_seconds=8)
    >>> g = build_graph([sdc("go", "to", p) for p in places], corridor_world(),
    ...     history=[2.0, 1.0], candidates=config)
    >>> plan, note = solve_or_fallback(g, "pgmpy")
    >>> plan.backend, note[:34]
    ('enumerate', 'pgmpy refused the graph (pgmpy: 13')
    >>> solve_or_fallback(g, "max_product")[1]
    ''
    """
    registry = _registry()
    if backend != "exact" and registry is not None:
        ok, why = registry.can_run(registry.get_backend(backend), graph)
        if not ok:
            note = f"{backend} refused the graph ({why}); planned with {FALLBACK_BACKEND}"
            return solve(graph, FALLBACK_BACKEND, budget), note
    return solve(graph, backend, budget), ""
