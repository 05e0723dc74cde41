"""Trusted construction: build a model from values that are already valid, without validating.

The compiler emits about twelve commands per well of a plate (1130 for a 96-well ELISA),
almost all of them ASPIRATE, DISPENSE, INSTALL, EJECT and head selections whose values
it computed itself: trip volumes are float divisions, tip indices come from ``range``,
locations are model instances built (and validated) once per group.  Validating each
such command again costs about as much as the rest of the compilation, so these go
through :func:`trusted_factory`, which fills in ``__dict__`` the way pydantic's own
validation would (every field in declaration order, defaults for fields not given, the
given names as ``model_fields_set``), and so gives the same object: equal, with the
same JSON.

Only code that computes the values itself may use it.  Anything that comes from outside
(JSON files, a model's direct mapping, the CLI) goes through ordinary validation
(``COMMAND_ADAPTER``, ``CommandSequence.model_validate``); tests/core compare the
compiler's trusted commands with a full validation round trip.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from typing import Any, TypeVar

from pydantic import BaseModel

M = TypeVar("M", bound=BaseModel)

_new = object.__new__
_set = object.__setattr__  # BaseModel.__setattr__ would run assignment logic per field


def _slot_setter(name: str) -> Callable[[Any, Any], None]:
    """The setter of one of BaseModel's slots: its member descriptor's ``__set__``, a
    third cheaper than ``object.__setattr__`` by name (looked up per call), else that."""
    slot = BaseModel.__dict__.get(name)
    if slot is not None and type(slot).__name__ == "member_descriptor":
        return slot.__set__
    return lambda instance, value: _set(instance, name, value)


_set_fields_set = _slot_setter("__pydantic_fields_set__")
_set_extra = _slot_setter("__pydantic_extra__")
_set_private = _slot_setter("__pydantic_private__")

_REQUIRED: Any = object()
"""Placeholder of a required field in the template (a caller always overwrites it)."""

_IMMUTABLE = (type(None), bool, int, float, str, bytes, tuple, frozenset)
"""Defaults that instances may share; any other default is copied per instance."""


def trusted_factory(model: type[M]) -> Callable[[dict[str, Any]], M]:
    """A function ``build(values) -> model instance`` that skips validation.

    ``values`` maps field names to already-valid values of the right type (``float``
    where the field is a float, model instances for nested models); it must name every
    required field and no unknown one.  The dict is not kept: the instance gets a copy
    laid out in field order, so serialization and ``repr`` match a validated instance.
    Fields with a default factory get a fresh default each time.
    """
    if model.__private_attributes__ or model.model_config.get("extra") == "allow":
        # Validation would fill __pydantic_private__ / __pydantic_extra__: not done here.
        raise TypeError(f"{model.__name__} has private attributes or extra fields: validate it")
    template: dict[str, Any] = {}
    factories: list[tuple[str, Callable[[], Any]]] = []
    for name, info in model.model_fields.items():
        if info.default_factory is not None:
            template[name] = None
            factories.append((name, info.default_factory))  # type: ignore[arg-type]
        elif info.is_required():
            template[name] = _REQUIRED
        elif isinstance(info.default, _IMMUTABLE):
            template[name] = info.default
        else:  # pydantic copies a mutable default for each instance, so must we
            template[name] = None
            factories.append((name, lambda value=info.default: copy.deepcopy(value)))

    def build(values: dict[str, Any]) -> M:
        data = template.copy()
        data.update(values)
        for name, factory in factories:
            if name not in values:
                data[name] = factory()
        instance = _new(model)
        _set(instance, "__dict__", data)
        _set_fields_set(instance, set(values))
        _set_extra(instance, None)
        _set_private(instance, None)
        return instance

    build.__doc__ = f"Build a {model.__name__} from already-valid values (no validation)."
    return build
