"""Editing operations of the plate-layout editor: assign a selection, number replicates, presets.

The browser only draws and selects; every change to a layout is computed here so
that the rules (which wells share a calibrant level or a sample id, how
replicates are numbered) live in one tested place and the page cannot drift
from what the compiler reads.

Rules:

* A selection is split into *groups* of ``replicates`` neighbouring wells, either
  side by side in a row (``across``) or stacked in a column (``down``).  Groups
  are taken row by row for ``across`` and column by column for ``down``, so
  "standards in columns 1-2 in duplicate" gives A1+A2 level 1, B1+B2 level 2 ...
* Every group is one liquid: calibrants get consecutive levels (and, when a top
  concentration is given, a serial dilution), samples and controls consecutive
  ids, blanks all share the one blank liquid.
* Replicate numbers are 1..n per liquid in plate order, recomputed for every
  liquid the edit touched (imported numbering of other liquids is kept).
* A named well group (NSB, B0, QC1 ...) is a label beside the role: giving a well a
  new role keeps its group, emptying it drops the group, and naming wells that hold
  nothing is refused (an empty well receives nothing a step could aim at).
"""

from __future__ import annotations

from collections import defaultdict
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from plateflow.errors import LayoutError
from plateflow.model.layout import (
    PlateFormat,
    PlateLayout,
    PlateSize,
    WellAssignment,
    WellRole,
    check_group_name,
)

Direction = Literal["across", "down"]


class Assignment(BaseModel):
    """What to put into a selection of wells (the editor's toolbar state)."""

    model_config = ConfigDict(extra="forbid")

    role: WellRole
    replicates: int = Field(default=1, ge=1, le=12)
    direction: Direction = "across"
    level_start: int | None = Field(default=None, ge=1, description="First calibrant level.")
    concentration: float | None = Field(
        default=None, ge=0, description="Concentration of the first calibrant level."
    )
    dilution: float = Field(
        default=2.0, gt=0, description="Each next level is the previous one divided by this."
    )
    prefix: str = Field(default="", max_length=40, description="Sample/control id prefix.")
    number_start: int | None = Field(default=None, ge=0, description="First sample number.")


def _order(plate: PlateFormat, wells: list[str], direction: Direction) -> list[tuple[int, int]]:
    positions = sorted({plate.position(w) for w in wells})
    if direction == "down":
        positions.sort(key=lambda rc: (rc[1], rc[0]))
    return positions


def split_groups(plate: PlateFormat, wells: list[str], replicates: int,
                 direction: Direction = "across") -> list[list[str]]:
    """Split a selection into replicate groups of neighbouring wells (see module doc).

    Within one row (``across``) or column (``down``) the selected wells are cut
    into runs of ``replicates``; a run never wraps onto the next row/column, so
    a short remainder forms a smaller group.
    """
    lines: dict[int, list[tuple[int, int]]] = defaultdict(list)
    for row, column in _order(plate, wells, direction):
        lines[row if direction == "across" else column].append((row, column))
    groups: list[list[str]] = []
    for key in sorted(lines):
        line = lines[key]
        for start in range(0, len(line), replicates):
            chunk = line[start:start + replicates]
            groups.append([f"{plate.row_names()[r]}{c + 1}" for r, c in chunk])
    return groups


def _next_level(wells: list[WellAssignment]) -> int:
    levels = [w.level for w in wells if w.role is WellRole.CALIBRANT and w.level]
    return max(levels, default=0) + 1


def _next_number(wells: list[WellAssignment], role: WellRole, prefix: str) -> int:
    best = 0
    for item in wells:
        if item.role is role and item.sample and item.sample.startswith(prefix):
            tail = item.sample[len(prefix):]
            if tail.isdigit():
                best = max(best, int(tail))
    return best + 1


DEFAULT_PREFIX = {WellRole.SAMPLE: "S", WellRole.CONTROL: "QC"}


def renumber(wells: list[WellAssignment], plate: PlateFormat, liquids: set[str]) -> None:
    """Set replicate numbers 1..n in plate order for every well whose liquid is in ``liquids``."""
    order = {name: i for i, name in enumerate(plate.wells())}
    counters: dict[str, int] = defaultdict(int)
    for item in sorted(wells, key=lambda w: order[w.well]):
        liquid = item.liquid()
        if item.role is WellRole.EMPTY:
            item.replicate = None
        elif liquid in liquids:
            counters[liquid] += 1
            item.replicate = counters[liquid]


def assign(layout: PlateLayout, wells: list[str], spec: Assignment) -> PlateLayout:
    """A new layout with ``wells`` set as ``spec`` says; ``layout`` itself is not changed.

    Raises :class:`LayoutError` naming a well that is not on the plate.
    """
    plate = layout.plate
    if not wells:
        raise LayoutError("no wells selected: drag over the grid or click a row/column header")
    selected = {plate.normalize(w) for w in wells}
    kept = [item.model_copy() for item in layout.wells if item.well not in selected]
    touched = {item.liquid() for item in layout.wells if item.well in selected}
    groups = {item.well: item.group for item in layout.wells if item.well in selected}
    new: list[WellAssignment] = []
    if spec.role is not WellRole.EMPTY:
        level = spec.level_start or _next_level(kept)
        prefix = spec.prefix or DEFAULT_PREFIX.get(spec.role, "")
        number = spec.number_start
        if number is None:
            number = _next_number(kept, spec.role, prefix)
        concentration = None if spec.concentration is None else float(f"{spec.concentration:.6g}")
        # New standards take the unit the layout's standards are written in (one curve).
        unit = next((i.unit for i in layout.wells if i.role is WellRole.CALIBRANT and i.unit),
                    None) if concentration is not None else None
        for group in split_groups(plate, sorted(selected), spec.replicates, spec.direction):
            for well in group:
                item = WellAssignment(well=well, role=spec.role, group=groups.get(well))
                if spec.role is WellRole.CALIBRANT:
                    item.level = level
                    item.concentration, item.unit = concentration, unit
                elif spec.role in (WellRole.SAMPLE, WellRole.CONTROL):
                    item.sample = f"{prefix}{number}"
                new.append(item)
            level += 1
            number += 1
            if concentration is not None:
                # 6 significant digits: what a kit prints, and what the CSV format keeps.
                concentration = float(f"{concentration / spec.dilution:.6g}")
    wells_out = kept + new
    touched |= {item.liquid() for item in new}
    renumber(wells_out, plate, touched)
    return PlateLayout(plate=plate, wells=wells_out, name=layout.name)


def name_group(layout: PlateLayout, wells: list[str], name: str) -> PlateLayout:
    """A new layout with ``wells`` in the named group ``name`` (moved from any other group);
    an empty ``name`` takes the wells out of their groups.

    Raises :class:`LayoutError` for a name that cannot be a group or for selected wells
    that hold nothing yet.
    """
    plate = layout.plate
    if not wells:
        raise LayoutError("no wells selected: select the wells of the group on the plate first")
    selected = {plate.normalize(w) for w in wells}
    group: str | None = None
    if name.strip():
        try:
            group = check_group_name(name)
        except ValueError as exc:
            raise LayoutError(str(exc)) from None
    held = {item.well for item in layout.wells if item.role is not WellRole.EMPTY}
    bare = sorted(selected - held, key=plate.order().__getitem__)
    if group is not None and bare:
        shown = ", ".join(bare[:6]) + (f" and {len(bare) - 6} more" if len(bare) > 6 else "")
        raise LayoutError(f"{shown} hold nothing yet: assign them a role (blank, calibrant, "
                          f"sample or control) before naming them '{group}'")
    wells_out = [item.model_copy(update={"group": group}) if item.well in selected
                 else item.model_copy() for item in layout.wells]
    return PlateLayout(plate=plate, wells=wells_out, name=layout.name)


class Preset(BaseModel):
    """Standards in columns 1-2 (down the rows), a blank after them, samples in the rest."""

    model_config = ConfigDict(extra="forbid")

    size: PlateSize = 96
    levels: int = Field(default=7, ge=1, le=32)
    blank: bool = True
    top_concentration: float | None = Field(default=None, ge=0)
    dilution: float = Field(default=2.0, gt=0)
    replicates: int = Field(default=2, ge=1, le=3)
    samples: int | None = Field(default=None, ge=0, description="How many; None fills the plate.")


def preset_layout(preset: Preset) -> PlateLayout:
    """Build the standard ELISA-style layout: the calibrant ladder first, then samples."""
    plate = PlateFormat(size=preset.size)
    rows = plate.row_names()
    needed = preset.levels + (1 if preset.blank else 0)
    if needed > plate.rows:
        raise LayoutError(
            f"{preset.levels} levels{' and a blank' if preset.blank else ''} need {needed} rows; "
            f"a {preset.size}-well plate has {plate.rows}: use fewer levels"
        )
    width = preset.replicates
    ladder_cols = range(1, width + 1)
    layout = PlateLayout(plate=plate, name=f"preset {preset.size}: standards then samples")
    standards = [f"{rows[r]}{c}" for r in range(preset.levels) for c in ladder_cols]
    layout = assign(layout, standards, Assignment(
        role=WellRole.CALIBRANT, replicates=width, level_start=1,
        concentration=preset.top_concentration, dilution=preset.dilution))
    if preset.blank:
        blanks = [f"{rows[preset.levels]}{c}" for c in ladder_cols]
        layout = assign(layout, blanks, Assignment(role=WellRole.BLANK, replicates=width))
    free = [f"{r}{c}" for r in rows for c in range(width + 1, plate.columns + 1)]
    groups = split_groups(plate, free, width, "across")
    groups = [g for g in groups if len(g) == width]
    if preset.samples is not None:
        if preset.samples > len(groups):
            raise LayoutError(
                f"{preset.samples} samples in {width}-fold replicates do not fit: "
                f"{len(groups)} fit beside the standards on a {preset.size}-well plate"
            )
        groups = groups[: preset.samples]
    if groups:
        layout = assign(layout, [w for g in groups for w in g], Assignment(
            role=WellRole.SAMPLE, replicates=width, number_start=1))
    return layout
