"""Every public class, function, method and property has an Examples block (house style).

The modules are those tests/test_doctests.py runs (private ``_name`` modules too: their
public classes reach users through re-exports and subclasses such as ``Roadmap``). Only
objects defined in a module count there, not ones it imports.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import importlib
import inspect

from tests.test_doctests import MODULES

# Public objects allowed to lack an Examples block: none now (the gaps listed here when this
# checker was written all have their examples). An entry added here must name an object that
# really lacks one: the second test below fails on an entry that is no longer missing.
ALLOWED_MISSING: set[str] = set()


def _doc_of(obj: object) -> str:
    if inspect.isclass(obj):
        return obj.__doc__ or ""  # a class's own docstring: a subclass must show itself
    # inspect.getdoc inherits for methods: an override without a docstring of its own (a
    # Factor's compute) is documented, with its examples, on the method it overrides.
    if isinstance(obj, property):
        obj = obj.fget if obj.fget is not None else obj
    return inspect.getdoc(obj) or ""


def _members(cls: type) -> list[tuple[str, object]]:
    dataclass_generated = set()
    if dataclasses.is_dataclass(cls):
        # Dunders the dataclass decorator writes (__init__, __repr__, __eq__, ...) are skipped
        # with every other dunder below; fields are attributes, not functions.
        dataclass_generated = {field.name for field in dataclasses.fields(cls)}
    found = []
    for name, raw in vars(cls).items():
        if name.startswith("_") or name in dataclass_generated:
            continue
        if isinstance(cls, enum.EnumMeta) and isinstance(raw, cls):
            continue  # an enum member
        if isinstance(raw, (staticmethod, classmethod)):
            raw = raw.__func__
        if isinstance(raw, functools.cached_property):
            raw = raw.func
        if isinstance(raw, property) or inspect.isfunction(raw) or inspect.isclass(raw):
            found.append((name, raw))
    return found


def _defined_here(obj: object, module_name: str) -> bool:
    return getattr(obj, "__module__", None) == module_name


def _missing_examples() -> list[str]:
    missing = []
    for module_name in MODULES:
        module = importlib.import_module(module_name)
        for name, raw in vars(module).items():
            obj = inspect.unwrap(raw) if callable(raw) else raw  # an lru_cache'd function
            if name.startswith("_") or not (inspect.isclass(obj) or inspect.isfunction(obj)):
                continue
            if not _defined_here(obj, module_name):
                continue  # imported (or re-exported) from elsewhere
            qualified = f"{module_name}.{name}"
            if "Examples" not in _doc_of(obj):
                missing.append(qualified)
            if inspect.isclass(obj):
                for member_name, member in _members(obj):
                    if "Examples" not in _doc_of(member):
                        missing.append(f"{qualified}.{member_name}")
    return sorted(missing)


def test_every_public_object_has_examples() -> None:
    missing = [name for name in _missing_examples() if name not in ALLOWED_MISSING]
    assert not missing, f"{len(missing)} public object(s) lack an Examples block:\n" + "\n".join(
        missing
    )


def test_allowed_missing_is_not_stale() -> None:
    # Once an allowed object gains its examples, it must leave the set so it stays covered.
    stale = ALLOWED_MISSING - set(_missing_examples())
    assert not stale, f"remove from ALLOWED_MISSING (now documented): {sorted(stale)}"
