"""Model classes cheap to build at start-up (issue 15): no pydantic field's default factory
is a builtin (pydantic reads each factory's signature, and a builtin's is tokenized from its
text signature), and the empty factories give a new container each time."""

from __future__ import annotations

import importlib
import pkgutil

from pydantic import BaseModel

import plateflow
from plateflow.model.empty import empty_dict, empty_list, empty_set

PACKAGES = ("agents", "assays", "compile", "loop", "model", "simulate", "store", "validate")


def _models() -> list[type[BaseModel]]:
    for package in PACKAGES:
        module = importlib.import_module(f"plateflow.{package}")
        for info in pkgutil.walk_packages(module.__path__, f"plateflow.{package}."):
            importlib.import_module(info.name)
    found, todo = [], [BaseModel]
    while todo:
        for sub in todo.pop().__subclasses__():
            todo.append(sub)
            if sub.__module__.startswith("plateflow."):
                found.append(sub)
    return found


def test_no_model_field_has_a_builtin_default_factory():
    models = _models()
    assert len(models) > 80  # the walk found the package's models
    builtin = [f"{m.__module__}.{m.__qualname__}.{name}" for m in models
               for name, field in m.model_fields.items()
               if field.default_factory in (list, dict, set, tuple)]
    assert builtin == []


def test_each_empty_factory_gives_a_new_container():
    for factory, kind in ((empty_list, list), (empty_dict, dict), (empty_set, set)):
        first, second = factory(), factory()
        assert type(first) is kind and not first and first is not second
    assert plateflow.model.empty.__all__ == ["empty_dict", "empty_list", "empty_set"]
