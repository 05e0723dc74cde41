"""One layout CSV row's cells read into a well's fields, each refusal naming its line.

The cells say what people mean: a role by any of its names (``standard``, ``NSB``), a
concentration with its unit or a dilution (:mod:`plateflow.model.concentration`), and in
the level column of a control a name instead of a number (``NC``, ``LPC``).
"""

from __future__ import annotations

import math
import re
from typing import Any

from plateflow.errors import LayoutError
from plateflow.model.concentration import ConcentrationError, read_concentration, read_dilution
from plateflow.model.layout import WellRole

_ROLE_ALIASES = {
    "blank": WellRole.BLANK, "blk": WellRole.BLANK, "zero": WellRole.BLANK,
    "calibrant": WellRole.CALIBRANT, "standard": WellRole.CALIBRANT, "std": WellRole.CALIBRANT,
    "calibrator": WellRole.CALIBRANT,
    "sample": WellRole.SAMPLE, "unknown": WellRole.SAMPLE,
    "control": WellRole.CONTROL, "ctrl": WellRole.CONTROL, "qc": WellRole.CONTROL,
    "empty": WellRole.EMPTY, "": WellRole.EMPTY,
}
_ROLE_GROUPS = {"nsb": (WellRole.BLANK, "NSB"), "b0": (WellRole.CONTROL, "B0"),
                "bo": (WellRole.CONTROL, "B0"), "tb": (WellRole.CONTROL, "TA"),
                "ta": (WellRole.CONTROL, "TA")}
"""A competitive kit's well kinds written as a role: non-specific binding wells are blanks,
the zero-standard (B0, maximum binding) and total-activity wells controls; each also names
its group (when the group column is empty), so "to the NSB wells" finds them."""


def _role(text: str, line: int) -> WellRole:
    key = text.strip().lower()
    if key in _ROLE_GROUPS:
        return _ROLE_GROUPS[key][0]
    if key not in _ROLE_ALIASES:
        raise LayoutError(
            f"line {line}: unknown role '{text}' (use blank, calibrant, sample, control or empty;"
            " NSB, B0 and TA wells may say so)")
    return _ROLE_ALIASES[key]


MAX_WHOLE = 1_000_000
"""Largest level or replicate number accepted (a 1536-well plate has 1536 wells)."""

def _number(text: str, line: int, column: str, kind: type) -> float | int | None:
    text = text.strip()
    if not text:
        return None
    try:
        value = float(text)
    except ValueError:
        raise LayoutError(f"line {line}: {column} '{text[:40]}' is not a number") from None
    if not math.isfinite(value):
        raise LayoutError(f"line {line}: {column} '{text[:40]}' is not a finite number")
    if kind is int:
        if value != int(value):
            raise LayoutError(f"line {line}: {column} '{text[:40]}' must be a whole number")
        if abs(value) > MAX_WHOLE:
            raise LayoutError(f"line {line}: {column} '{text[:40]}' is too large (at most "
                              f"{MAX_WHOLE})")
        return int(value)
    return value




_NUMBERED_LEVEL = re.compile(
    r"(?:s|std|stds|standard|st|c|cal|calibrant|calibrator|l|lvl|level|pt|point|p)\s*[-_#.]?\s*"
    r"(?P<n>\d{1,4})", re.I)
"""A calibrant level written with its letters: "S1", "Std 2", "CAL-3", "level 4"."""


def _level(text: str, role: WellRole, sample: str | None, line: int
           ) -> tuple[int | None, str | None, str | None]:
    """(level, label, sample) from the level cell: a number is a level; a name on a well
    that is no calibrant is the well's name (its sample id when the sample cell is empty,
    else a label beside it); a calibrant's level must be a number (the curve orders by it)."""
    text = text.strip()
    if _is_number(text):
        return _number(text, line, "level", int), None, sample  # type: ignore[return-value]
    numbered = _NUMBERED_LEVEL.fullmatch(text)
    if role is WellRole.CALIBRANT and numbered:
        # "S1", "Std 2", "STD-3", "C4", "Cal5", "L6", "level 7": the standard's number
        return _number(numbered.group("n"), line, "level", int), None, sample  # type: ignore[return-value]
    if role is WellRole.CALIBRANT:
        raise LayoutError(
            f"line {line}: level '{text[:40]}' of a calibrant must be a number (1 = the "
            "highest standard); a named control (NC, LPC) takes role 'control'")
    if len(text) > 40:
        raise LayoutError(f"line {line}: level '{text[:40]}...' is longer than 40 "
                          "characters: a level is a number or a short name such as NC")
    if sample is None or sample == text:  # 'HPC' beside sample 'HPC' says it once
        return None, None, text
    return None, text, sample


def _is_number(text: str) -> bool:
    try:
        float(text or "0")
    except ValueError:
        return False
    return True


def _concentration(cells: dict[str, str], line: int) -> dict[str, Any]:
    """concentration, unit, analyte and dilution from the concentration cell (and the
    dilution column where the layout has one)."""
    try:
        value = read_concentration(cells.get("concentration", ""))
    except ConcentrationError as exc:
        raise LayoutError(f"line {line}: concentration {exc}") from None
    fields: dict[str, Any] = {"concentration": value.concentration, "unit": value.unit,
                              "analyte": value.analyte, "dilution": value.dilution}
    written = cells.get("dilution", "")
    if written:
        if value.dilution is not None:
            raise LayoutError(f"line {line}: a dilution in both the concentration and the "
                              "dilution column: keep one")
        try:
            factor = read_dilution(written)
        except ConcentrationError as exc:
            raise LayoutError(f"line {line}: {exc}") from None
        fields["dilution"] = (factor if factor is not None
                              else _number(written, line, "dilution", float))
    return fields


def well_fields(cells: dict[str, str], line: int) -> dict[str, Any]:
    """The :class:`~plateflow.model.layout.WellAssignment` fields of one row's cells
    (``well`` aside); LayoutError names the line and how to write the cell."""
    role = _role(cells["role"], line)
    written = cells.get("level", "")
    concentration = _concentration(cells, line)
    if role is not WellRole.CALIBRANT and written.strip() and concentration["dilution"] is None:
        # "A3,sample,1:1000,,SN01": a sample's dilution in the level column is its dilution
        # (each dilution of a sample its own liquid), not a label beside one liquid
        try:
            factor = read_dilution(written)
        except ConcentrationError as exc:
            raise LayoutError(f"line {line}: level {exc}") from None
        if factor is not None:
            concentration["dilution"], written = factor, ""
    level, label, sample = _level(written, role, cells.get("sample") or None, line)
    return {
        "role": role, "level": level, "label": label, "sample": sample,
        **concentration,
        "replicate": _number(cells.get("replicate", ""), line, "replicate", int),
        "group": cells.get("group") or _ROLE_GROUPS.get(
            cells["role"].strip().lower(), (None, None))[1],
        "start": cells.get("start") or None,
        "start_volume_ul": _number(cells.get("start_volume_ul", ""), line, "start_volume_ul",
                                   float),
    }
