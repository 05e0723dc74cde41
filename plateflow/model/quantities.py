"""Normalized quantities: plain numbers in fixed units, or hedged ranges.

Every quantity in a structured protocol is stored in one fixed unit (µL, s, °C,
rpm, nm), named in the field (``volume_ul``, ``duration_s`` ...).  A value the
text hedges ("1-2 hours", "overnight", "~20 min", "room temperature") is kept as
a :class:`Range` so that nothing the author wrote is lost; the robot gets one
number through :func:`resolve`, by a single documented rule:

* the range's ``nominal`` value when there is one: the value the text named
  ("~20 min" -> 1200 s), room temperature -> 20 °C as in the paper, and the set point
  the offline parser gives a temperature range (4 °C for "2-8 °C", otherwise the
  midpoint), since a plate held anywhere in the range satisfies the text;
* otherwise its lower bound ("1-2 hours" -> 3600 s, "at least 2 h" -> 7200 s,
  "overnight" -> 28800 s): the shortest time or lowest value the text allows.

Unit conversion goes through pint so that "mL", "ul", "hr" and friends are
handled by a real units library rather than a hand-written table.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import TYPE_CHECKING, Annotated

from pydantic import BaseModel, ConfigDict, Field, model_validator

from plateflow.errors import InputError

if TYPE_CHECKING:
    import pint

ROOM_TEMPERATURE_C = 20.0
"""The value the robot uses for "room temperature" (the paper's choice)."""

ROOM_TEMPERATURE_RANGE = (18.0, 25.0)


class Range(BaseModel):
    """A hedged value: anything from ``min`` to ``max`` inclusive."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    min: float
    max: float
    nominal: float | None = Field(
        default=None, description="The value the text names inside the range, if any."
    )
    label: str | None = Field(
        default=None, description='A name for the range, e.g. "room temperature".'
    )

    @model_validator(mode="after")
    def _ordered(self) -> Range:
        if self.min > self.max:
            raise ValueError(f"range minimum {self.min} is above its maximum {self.max}")
        if self.nominal is not None and not (self.min <= self.nominal <= self.max):
            raise ValueError(f"nominal {self.nominal} lies outside [{self.min}, {self.max}]")
        return self

    def contains(self, value: float, rel_tol: float = 1e-6) -> bool:
        slack = rel_tol * max(abs(self.min), abs(self.max), 1.0)
        return self.min - slack <= value <= self.max + slack


Amount = Annotated[float | Range, Field(union_mode="left_to_right")]
"""A stated quantity: one number, or a :class:`Range`."""


def room_temperature() -> Range:
    """Room temperature as a range with the paper's 20 °C as its nominal value."""
    low, high = ROOM_TEMPERATURE_RANGE
    return Range(min=low, max=high, nominal=ROOM_TEMPERATURE_C, label="room temperature")


def resolve(value: float | Range | None) -> float | None:
    """The single number the robot executes for a stated quantity (see module doc)."""
    if value is None:
        return None
    if isinstance(value, Range):
        number = value.nominal if value.nominal is not None else value.min
    else:
        number = float(value)
    if not math.isfinite(number):
        # A robot cannot execute "inf"; refusing here keeps it out of every command and file
        # (a number beyond 1.8e308 in the text becomes inf when read).
        raise InputError(f"a stated quantity is not a finite number ({number}): the text gives "
                         "a value too large to use; state the real value")
    return number


def is_room_temperature(value: float | Range | None) -> bool:
    if isinstance(value, Range):
        return value.label == "room temperature"
    return False


@lru_cache(maxsize=1)
def units() -> pint.UnitRegistry:
    """The shared pint registry (importing pint and building one costs ~0.3-0.5 s, so it is
    made once, and only for a unit outside :data:`_FACTORS`)."""
    import pint

    registry = pint.UnitRegistry()
    registry.define("rpm = revolution / minute")
    from plateflow.model.concentration import EXTRA_UNITS  # here: that module imports this one

    for definition in EXTRA_UNITS:
        registry.define(definition)
    return registry


_UNIT_ALIASES = {
    "µl": "microliter", "μl": "microliter", "ul": "microliter", "uL": "microliter",
    "µL": "microliter", "μL": "microliter", "microlitre": "microliter",
    "microlitres": "microliter", "microliters": "microliter",
    "ml": "milliliter", "mL": "milliliter", "millilitre": "milliliter",
    "millilitres": "milliliter", "milliliters": "milliliter",
    "l": "liter", "L": "liter", "litre": "liter", "litres": "liter",
    "nl": "nanoliter", "nL": "nanoliter",
    "s": "second", "sec": "second", "secs": "second", "second": "second", "seconds": "second",
    "min": "minute", "mins": "minute", "minute": "minute", "minutes": "minute",
    "h": "hour", "hr": "hour", "hrs": "hour", "hour": "hour", "hours": "hour",
    "d": "day", "day": "day", "days": "day",
    "wk": "week", "wks": "week", "week": "week", "weeks": "week",
    "ms": "millisecond", "msec": "millisecond", "millisecond": "millisecond",
    "milliseconds": "millisecond",
    "cl": "centiliter", "cL": "centiliter", "dl": "deciliter", "dL": "deciliter",
    "nm": "nanometer", "rpm": "rpm",
}

_TARGET = {"volume": "microliter", "time": "second", "length": "nanometer", "speed": "rpm"}

_FACTORS: dict[str, tuple[str, float]] = {
    "microliter": ("volume", 1.0), "milliliter": ("volume", 1e3), "liter": ("volume", 1e6),
    "nanoliter": ("volume", 1e-3),
    "second": ("time", 1.0), "minute": ("time", 60.0), "hour": ("time", 3600.0),
    "day": ("time", 86400.0), "week": ("time", 604800.0), "millisecond": ("time", 1e-3),
    "centiliter": ("volume", 1e4), "deciliter": ("volume", 1e5),
    "nanometer": ("length", 1.0), "rpm": ("speed", 1.0),
}
"""The units protocols use, as (kind, factor to the fixed unit of that kind).

These exact SI factors spare a translation pint's start-up; any other unit goes to pint, and
a test checks every entry against pint."""


def to_unit(value: float, unit: str, kind: str, *, table_only: bool = False) -> float:
    """Convert ``value`` in ``unit`` (as written in a protocol) to the fixed unit of ``kind``.

    ``kind`` is one of ``volume`` (µL), ``time`` (s), ``length`` (nm) or ``speed`` (rpm).
    Raises :class:`ValueError` for an unknown unit or one of the wrong dimension.
    ``table_only`` answers from the table of protocol units alone, never starting pint: for
    callers that ask about arbitrary words ("is 'Standard' a unit?").
    """
    name = _UNIT_ALIASES.get(unit, _UNIT_ALIASES.get(unit.lower(), unit.lower()))
    known = _FACTORS.get(name)
    if known is not None:
        if known[0] != kind:
            raise ValueError(f"cannot read {value} {unit!r} as a {kind}")
        return float(value) * known[1]
    if table_only:
        raise ValueError(f"{unit!r} is not a {kind} unit plateflow knows")
    registry = units()
    try:
        quantity = registry.Quantity(value, name)
        return float(quantity.to(_TARGET[kind]).magnitude)
    except Exception as exc:  # pint's parser raises many types (TypeError too) on odd text
        raise ValueError(f"cannot read {value} {unit!r} as a {kind}") from exc


def celsius(value: float, unit: str = "degC") -> float:
    """Convert a temperature to °C (accepts degC/°C/'C, degF/°F and K)."""
    text = unit.strip().lower().replace("°", "").replace("º", "").replace("'", "")
    if text in {"c", "degc", "degrees", "degree", "deg", "celsius", "degrees c", ""}:
        return float(value)
    if text in {"f", "degf", "fahrenheit"}:
        return (float(value) - 32.0) * 5.0 / 9.0
    if text in {"k", "kelvin"}:
        return float(value) - 273.15
    raise ValueError(f"unknown temperature unit {unit!r}")


def format_amount(value: float | Range | None, unit: str) -> str:
    """Human text for an amount, e.g. ``100 µL`` or ``1–2 h``; used by renderers."""
    if value is None:
        return "?"
    if isinstance(value, Range):
        if value.label == "room temperature":
            return "RT"
        if value.nominal is not None:
            return f"~{_fmt(value.nominal, unit)}"
        return f"{_fmt(value.min, unit)}–{_fmt(value.max, unit)}"
    return _fmt(value, unit)


def _fmt(number: float, unit: str) -> str:
    if unit == "s":
        if number >= 3600 and number % 3600 == 0:
            return f"{number / 3600:g} h"
        if number >= 60 and number % 60 == 0:
            return f"{number / 60:g} min"
        return f"{number:g} s"
    return f"{number:g} {unit}"
