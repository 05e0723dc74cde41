"""What a layout's concentration cell says: a number, a number with its unit, or a dilution.

People write what they mean in the ``concentration`` column of a layout: ``1000 pg/mL``,
``10 uM``, ``2.5 ug`` (an amount a well), ``100 ng/mL EGF`` (a unit, then what it is of),
or a dilution of a sample: ``1:100``, ``1/100``, ``100x``.  :func:`read_concentration`
turns the cell into a :class:`CellValue`; units are read by pint (the project's registry,
:func:`plateflow.model.quantities.units`) after the spellings of :data:`UNIT_SPELLINGS`,
and only the kinds of :data:`ACCEPTED_KINDS` are taken (a time or a volume in this column
is a mistake, said so).  Unit conversion between a plate's calibrants is
:func:`convert` (``500 pg/mL`` and ``0.5 ng/mL`` are one standard).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Annotated

from pydantic import AfterValidator

from plateflow.regex_cache import compile as re_compile  # kept on disk

UNIT_SPELLINGS: dict[str, str] = {
    "units": "U", "unit": "U", "u": "U", "iu": "IU", "cells": "cell", "mcg": "ug",
    "mcM": "uM", "mcg/mL": "ug/mL", "mcg/ml": "ug/mL",
}
_PER_WELL = re_compile(r"\s*(?:/\s*|per\s+)(?:well|w)\s*$", re.I)
"""An amount written per well ("2 ug/well", "5 pmol per well"): the amount a well holds."""
"""Words people write for a unit that pint reads otherwise or not at all ("units/mL" is
micro-nits a mL to pint; "U" is its enzyme unit), looked up on each part of a unit."""

EXTRA_UNITS: tuple[str, ...] = ("IU = [international_unit]", "cell = [cells]")
"""Units of assays pint lacks: international units (not convertible to anything else) and
cells (cells/mL)."""

ACCEPTED_KINDS: dict[str, str] = {
    "[mass] / [length] ** 3": "mass concentration",
    "[substance] / [length] ** 3": "molar concentration",
    "[substance] / [time] / [length] ** 3": "activity concentration",
    "[international_unit] / [length] ** 3": "activity concentration",
    "[cells] / [length] ** 3": "cell density",
    "[mass]": "amount a well",
    "[substance]": "amount a well",
    "[substance] / [time]": "amount a well",
    "[international_unit]": "amount a well",
    "[cells]": "amount a well",
    "": "fraction",
}
"""pint dimensionality (as text) of each unit kind a concentration cell may give -> what it
is, for messages; anything else (a time, a volume, a length) is refused."""

_DILUTION = (
    re_compile(r"^1\s*[:/]\s*(\d+(?:\.\d+)?)$"),       # 1:100, 1/100
    re_compile(r"^(\d+(?:\.\d+)?)\s*[x×]$", re.IGNORECASE),  # 100x, 100 ×
    re_compile(r"^[x×]\s*(\d+(?:\.\d+)?)$", re.IGNORECASE),  # x100
)
"""The ways a dilution is written: each captures the dilution factor."""

_NUMBER_AND_REST = re_compile(r"^([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*)$")
_UNIT_START = re_compile(r"^[^\W\d_]|^%")
"""A unit starts with a letter (µ and μ are letters) or is a percent: "1:2" is no unit."""


class ConcentrationError(ValueError):
    """A concentration cell that cannot be read; the message says how to write it."""


@dataclass(frozen=True)
class CellValue:
    """A concentration cell read: a number (with its unit and analyte when written), or a
    dilution factor (``1:100`` -> 100), or nothing."""

    concentration: float | None = None
    unit: str | None = None
    analyte: str | None = None
    dilution: float | None = None


def read_dilution(text: str) -> float | None:
    """The dilution factor ``text`` writes (``1:100``, ``1/100``, ``100x`` -> 100), or None
    when it is not a dilution; ConcentrationError for a factor below 1."""
    text = text.strip()
    for pattern in _DILUTION:
        match = pattern.match(text)
        if match:
            factor = float(match.group(1))
            if not math.isfinite(factor) or factor < 1:
                raise ConcentrationError(
                    f"dilution '{text[:40]}' is not a dilution: a factor is 1 or more "
                    "(write 1:100 for one part in a hundred)")
            return factor
    return None


def unit_name(written: str) -> str:
    """The unit pint reads for ``written`` (spaces around '/' dropped, the spellings of
    :data:`UNIT_SPELLINGS` replaced part by part)."""
    text = re.sub(r"\s*/\s*", "/", _PER_WELL.sub("", written.strip()) or written.strip())
    if text in UNIT_SPELLINGS:
        return UNIT_SPELLINGS[text]
    return "/".join(UNIT_SPELLINGS.get(part, UNIT_SPELLINGS.get(part.lower(), part))
                    for part in text.split("/"))


@lru_cache(maxsize=256)
def unit_kind(written: str) -> str:
    """What a unit measures (a value of :data:`ACCEPTED_KINDS`); ConcentrationError saying
    why for a unit pint does not know or one of another kind."""
    from plateflow.model.quantities import units

    registry = units()
    try:
        unit = registry.Unit(unit_name(written))
    except Exception:  # pint raises several types (UndefinedUnitError, TypeError...)
        raise ConcentrationError(
            f"'{written[:40]}' is not a unit plateflow knows (write e.g. 1000 pg/mL, 10 uM, "
            "2.5 ug, 50 U/mL, or a dilution such as 1:100)") from None
    dimension = dict(unit.dimensionality)
    kind = _kinds().get(frozenset(dimension.items()))
    if kind is None:
        raise ConcentrationError(
            f"'{written[:40]}' measures {unit.dimensionality}, not a concentration or an "
            "amount (write e.g. 1000 pg/mL, 10 uM or 2.5 ug)")
    return kind


def check_unit(unit: str) -> str:
    """``unit`` when a concentration cell may give it, else ConcentrationError saying why."""
    unit_kind(unit)
    return unit


ConcentrationUnit = Annotated[str, AfterValidator(check_unit)]
"""A well's concentration unit, checked as the CSV reader checks it (a JSON layout too)."""


@lru_cache(maxsize=1)
def _kinds() -> dict[frozenset[tuple[str, float]], str]:
    """:data:`ACCEPTED_KINDS` keyed by pint's dimensionality (its items), so the order pint
    writes a dimension in does not matter."""
    from plateflow.model.quantities import units

    registry = units()
    return {frozenset(dict(registry.get_dimensionality(text)).items()) if text else frozenset():
            kind for text, kind in ACCEPTED_KINDS.items()}


def convert(value: float, unit: str, target: str) -> float:
    """``value`` in ``unit`` expressed in ``target`` (both as a layout writes them);
    ConcentrationError when the two are not of one kind."""
    if unit_name(unit) == unit_name(target):
        return value
    from plateflow.model.quantities import units

    registry = units()
    try:
        converted = registry.Quantity(value, unit_name(unit)).to(unit_name(target)).magnitude
        return float(f"{float(converted):.12g}")  # 500 pg/mL is 0.5 ng/mL, not 0.49999...
    except Exception:
        raise ConcentrationError(f"{value:g} {unit} cannot be expressed in {target}: they "
                                 "measure different things") from None


def in_base_units(value: float, unit: str | None) -> float:
    """``value`` in pint's base units of ``unit`` (a bare number as it is): one scale on
    which calibrants written in pg/mL and ng/mL sort together."""
    if unit is None:
        return value
    from plateflow.model.quantities import units

    return float(units().Quantity(value, unit_name(unit)).to_base_units().magnitude)


def read_concentration(text: str) -> CellValue:
    """Read a concentration cell (see the module doc); ConcentrationError says what is wrong
    and how to write it."""
    text = text.strip()
    if not text:
        return CellValue()
    dilution = read_dilution(text)
    if dilution is not None:
        return CellValue(dilution=dilution)
    try:
        value = float(text)
    except ValueError:
        pass
    else:
        if not math.isfinite(value):
            raise ConcentrationError(f"'{text[:40]}' is not a finite number")
        return CellValue(concentration=value)
    match = _NUMBER_AND_REST.match(text)
    if not match or not _UNIT_START.match(match.group(2)):
        raise ConcentrationError(
            f"'{text[:40]}' is not a number (write e.g. 1000, 1000 pg/mL, 10 uM, or a "
            "dilution such as 1:100)")
    value = float(match.group(1))
    if not math.isfinite(value):
        raise ConcentrationError(f"'{text[:40]}' is not a finite number")
    rest = re.sub(r"\s*/\s*", "/", match.group(2).strip())
    if not rest:
        return CellValue(concentration=value)
    unit, _, analyte = rest.partition(" ")
    unit_kind(unit)
    return CellValue(concentration=value, unit=unit, analyte=analyte.strip() or None)
