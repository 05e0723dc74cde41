"""Quantities of instrument steps, and whether a number is stated anywhere in a text.

Shared by the coverage checks: :func:`step_quantities` lists the parameters of a step
that carry a stated value, :func:`same_value` is the one comparison rule (the value
the robot would execute must be the one the text states), and :class:`TextNumbers`
answers "does this number appear in the text in any unit the protocol could have
used?", which catches values a model invented.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache

from pydantic import BaseModel

from plateflow.model.quantities import Range, format_amount, resolve, to_unit
from plateflow.regex_cache import compile as re_compile  # kept on disk

# The parameters compared per op (FORMAT.md's scored parameters plus a few the
# compiler executes). Each maps to the unit used when quoting it to people.
FIELDS: dict[str, dict[str, str]] = {
    "dispense": {"volume_ul": "µL"},
    "transfer": {"volume_ul": "µL"},
    "remove": {"volume_ul": "µL"},
    "wash": {"repeats": "", "volume_ul": "µL"},
    "incubate": {"duration_s": "s", "temperature_c": "°C", "shake_rpm": "rpm"},
    "shake": {"duration_s": "s", "speed_rpm": "rpm"},
    "read": {"wavelength_nm": "nm", "reference_nm": "nm", "excitation_nm": "nm",
             "emission_nm": "nm"},
    "lid": {},
}

Value = float | Range | list[float]


def step_quantities(step: BaseModel) -> dict[str, Value]:
    """The stated parameters of a step, by field name (unset ones left out)."""
    op = getattr(step, "op", "")
    values: dict[str, Value] = {}
    for field in FIELDS.get(op, {}):
        value = getattr(step, field, None)
        if value is None or value == []:
            continue
        if field == "repeats" and value == 1 and "repeats" not in step.model_fields_set:
            continue  # the default, not something the parser stated
        values[field] = value
    return values


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-6 * max(abs(a), abs(b), 1.0)


def same_value(expected: Value, actual: Value) -> bool:
    """Whether ``actual`` gives the robot the value ``expected`` (from the text) allows."""
    if isinstance(expected, list) or isinstance(actual, list):
        want = sorted(expected) if isinstance(expected, list) else [float(expected)]  # type: ignore[arg-type]
        got = sorted(actual) if isinstance(actual, list) else [float(actual)]  # type: ignore[arg-type]
        return len(want) == len(got) and all(_close(a, b) for a, b in zip(want, got, strict=True))
    executed = resolve(actual)
    if executed is None:
        return False
    if isinstance(expected, Range):
        return expected.contains(executed)
    return _close(float(expected), executed)


def describe(value: Value, unit: str) -> str:
    if isinstance(value, list):
        return ", ".join(f"{v:g} {unit}" for v in value)
    if unit == "":
        return f"{resolve(value):g}"
    return format_amount(value, unit)


def as_json(value: Value) -> str:
    """The value as it must appear in the structured protocol's JSON (robot units)."""
    if isinstance(value, Range):
        return json.dumps(value.model_dump(exclude_none=True))
    if isinstance(value, list):
        return json.dumps(value)
    return f"{float(value):g}"


def set_to(name: str, value: Value, unit: str) -> str:
    """A fix a model can apply: the JSON value, with the human reading in brackets."""
    human = describe(value, unit)
    shown = as_json(value)
    return f"set {name} to {shown}" + (f" ({human})" if human != shown else "")


_NUM = r"(\d+(?:[.,]\d+)?)"
_QUANTITY = re_compile(
    _NUM + r"(?:\s*(?:-|–|~|to)\s*" + _NUM + r")?\s*(°\s*[CF]\b|º\s*[CF]\b|[A-Za-zµμ×]+)")
_COUNT_WORDS = {"times", "time", "x", "×", "cycles", "cycle", "washes", "rounds", "round"}
_SPELLED = {"once": 1.0, "twice": 2.0, "thrice": 3.0}
_SPELLED_WORDS = {word: re_compile(rf"\b{word}\b") for word in _SPELLED}
_ROOM_TEMPERATURE = re_compile(r"room[\s-]*temp|\bRT\b|ambient", re.IGNORECASE)


@lru_cache(maxsize=256)
def _unit_kind(token: str) -> tuple[str, float, float] | None:
    """(robot unit, factor, offset) for a written unit token, or None for any other word."""
    word = token.replace(" ", "")
    low = word.lower()
    if low in _COUNT_WORDS:
        return ("", 1.0, 0.0)
    if low in ("nm", "nanometer", "nanometers", "nanometre", "nanometres"):
        return ("nm", 1.0, 0.0)
    if low == "rpm":
        return ("rpm", 1.0, 0.0)
    if low.lstrip("°º") in ("c", "degc", "celsius") or low in ("degrees", "deg"):
        return ("°C", 1.0, 0.0)
    if low.lstrip("°º") in ("f", "fahrenheit"):
        return ("°C", 5.0 / 9.0, -32.0 * 5.0 / 9.0)
    for kind, unit in (("volume", "µL"), ("time", "s")):
        try:
            return (unit, to_unit(1.0, word, kind, table_only=True), 0.0)
        except ValueError:
            continue
    return None


@dataclass
class TextNumbers:
    """The quantities written in a protocol text, in robot units, for "is it stated?".

    A number counts only with a unit after it ("2 hours", "300 µL", "4 times", "37 °C"),
    so list numbering and concentrations do not make an invented value look stated.
    """

    values: dict[str, list[float]]
    room_temperature: bool
    overnight: bool

    @classmethod
    def of(cls, text: str) -> TextNumbers:
        values: dict[str, list[float]] = {}
        for match in _QUANTITY.finditer(text):
            kind = _unit_kind(match.group(3))
            if kind is None:
                continue
            unit, factor, offset = kind
            for number in (match.group(1), match.group(2)):
                if number is not None:
                    value = float(number.replace(",", ".")) * factor + offset
                    values.setdefault(unit, []).append(value)
        lowered = text.lower()
        for word, count in _SPELLED.items():
            if _SPELLED_WORDS[word].search(lowered):
                values.setdefault("", []).append(count)
        return cls(values=values,
                   room_temperature=bool(_ROOM_TEMPERATURE.search(text)),
                   overnight="overnight" in lowered or "over night" in lowered)

    def states(self, value: Value, unit: str) -> bool:
        if isinstance(value, list):
            return all(self.states(v, unit) for v in value)
        if isinstance(value, Range):
            if value.label == "room temperature":
                return self.room_temperature
            if unit == "s" and self.overnight and value.min >= 6 * 3600:
                return True
            points: Iterable[float] = [p for p in (value.min, value.max, value.nominal)
                                       if p is not None]
            return any(self._has(p, unit) for p in points)
        if unit == "°C" and self.room_temperature and 18.0 <= float(value) <= 25.0:
            return True
        return self._has(float(value), unit)

    def _has(self, value: float, unit: str) -> bool:
        return any(_close(value, written) for written in self.values.get(unit, ()))
