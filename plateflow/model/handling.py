"""Liquid-handling settings per kind of liquid: flow rates, blow-out, aspiration height.

The knowledge is data (``plateflow/export/liquid_handling.yaml``): which words make a
liquid viscous, foaming or a wash buffer, what each kind needs, and each pipette's own
default flow rates.  The lowering tags every aspirate and dispense with its kind; each
backend spells the settings in its own language (Opentrons ``flow_rate`` and
``blow_out``, PyLabRobot ``flow_rates`` and ``liquid_height``); the plan's clock
(:mod:`plateflow.simulate.clock`) times each aspirate and dispense at the same rates.  It
lives here, not in ``export``, because the simulator reads it too.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field

from plateflow.model.empty import empty_dict
from plateflow.yamlio import safe_load

TABLE = Path(__file__).resolve().parent.parent / "export" / "liquid_handling.yaml"
"""The bundled table (beside the robot backends that spell it out)."""

REMOVE_RULES = ("2.2 remove", "2.3 wash")
"""Rules whose aspirations from the plate empty wells into the waste (``compile.rules``)."""

EMPTYING = "emptying"
"""The kind of liquid taken out of plate wells into the waste."""

EMPTYING_CELLS = "emptying_cells"
"""The kind of liquid taken out of wells that hold cells on their bottom (gentler)."""

ONTO_CELLS = "onto_cells"
"""The kind of a dispense into wells that hold cells on their bottom (slow, at the wall)."""

EPSILON_UL = 1e-6

DEFAULT_KIND = "aqueous"


class Handling(BaseModel):
    """How one kind of liquid is pipetted."""

    # defer_build: an offline translate never validates this model; it is built on first
    # use, not at import (issue 15)
    model_config = ConfigDict(extra="forbid", defer_build=True, frozen=True)

    aspirate_rate: float = Field(gt=0, le=2, description="Fraction of the default rate.")
    dispense_rate: float = Field(gt=0, le=2, description="Fraction of the default rate.")
    blow_out: bool = Field(description="Blow out after a dispense from the top of the well.")
    aspirate_height_mm: float = Field(ge=0, description="Above the bottom of a plate well.")
    wall_offset: float | None = Field(
        default=None, gt=0, lt=1,
        description="Dispense off the well's centre toward its wall, at this fraction of "
        "the well's radius (None: at the centre).")
    aspirate_wall_offset: float | None = Field(
        default=None, gt=0, lt=1,
        description="Aspirate from a plate well off its centre toward its wall, at this "
        "fraction of the radius (None: at the centre).")
    dispense_top_mm: float = Field(
        default=0.0, le=0, description="With ``wall_offset``: how far below the rim (mm, "
        "negative) the tip dispenses, above what the well holds.")
    over_aspirate: float = Field(
        default=0.0, ge=0, le=1,
        description="Emptying a well: draw this fraction more than it holds (air once the "
        "well is empty), so that no residue stays at the bottom.")
    over_aspirate_min_ul: float = Field(
        default=0.0, ge=0, description="At least this much more (µL), with ``over_aspirate``.")
    max_aspirate_ul_s: float | None = Field(
        default=None, gt=0, description="The fastest this kind aspirates (µL/s) whatever the "
        "pipette: a fraction of a 1000 µL channel's rate is still a pull over cells.")
    max_dispense_ul_s: float | None = Field(
        default=None, gt=0, description="The fastest this kind dispenses (µL/s) whatever the "
        "pipette: a fraction of a 1000 µL channel's rate is still a jet onto cells.")

    def ul_s(self, aspirate_ul_s: float, dispense_ul_s: float) -> tuple[float, float]:
        """The (aspirate, dispense) µL/s of this kind on a pipette whose own default rates
        are these: its fractions of them, never above the kind's ceilings."""
        aspirate = aspirate_ul_s * self.aspirate_rate
        dispense = dispense_ul_s * self.dispense_rate
        if self.max_aspirate_ul_s is not None:
            aspirate = min(aspirate, self.max_aspirate_ul_s)
        if self.max_dispense_ul_s is not None:
            dispense = min(dispense, self.max_dispense_ul_s)
        return aspirate, dispense


class KindWords(BaseModel):
    model_config = ConfigDict(extra="forbid", defer_build=True)

    kind: str
    words: list[str]


class HandlingTable(BaseModel):
    """The whole table: kinds by words, settings per kind."""

    model_config = ConfigDict(extra="forbid", defer_build=True)

    kinds: list[KindWords]
    settings: dict[str, Handling]
    pylabrobot_flow_ul_s: float = Field(gt=0)
    hanging_drop_ul: dict[float, float] = Field(
        default_factory=empty_dict, description="Largest tip capacity (µL) a row covers -> "
        "the most µL a dispense from the top of a well leaves hanging on such a tip (the "
        "well gets nothing: the dispense touches the tip off on the wall, or goes in contact "
        "with the well's contents); empty: no drop ever hangs.")
    well_opening_mm: dict[int, float] = Field(
        default_factory=empty_dict, description="Plate size (wells) -> the widest opening "
        "of its wells (mm): a drop wider than that meets the well's walls and goes in.")
    touch_off_below_rim_mm: float = Field(
        default=1.0, ge=0, description="How far below the rim the tip touches the well's "
        "wall after a dispense from the top whose drop would hang (DISPENSE touch_off).")
    contact_bottom_mm: float = Field(
        default=0.5, ge=0, description="Height above the well bottom of a dispense in "
        "contact whose volume would hang on the tip from higher up (the drop meets the "
        "bottom or what the well holds).")
    mix_fraction: float = Field(
        default=0.6, gt=0, le=1, description="The part of what the wells hold that a "
        "pipette mix of no stated volume draws (all of it pulls air and foams).")
    pipette_flow_ul_s: dict[str, tuple[float, float]] = Field(
        default_factory=empty_dict, description="Opentrons pipette name -> its default aspirate "
        "and dispense flow rates (µL/s), which the fractions above scale.")

    def hanging_drop(self, tip_capacity_ul: float) -> float:
        """The most µL a dispense from the top of a well leaves hanging on a tip of this
        capacity: the row of the smallest capacity that covers it, else the last row."""
        rows = sorted(self.hanging_drop_ul.items())
        for capacity, drop in rows:
            if tip_capacity_ul <= capacity + EPSILON_UL:
                return drop
        return rows[-1][1] if rows else 0.0

    def kind_of(self, liquid: str) -> str:
        """The kind of a liquid named ``liquid``: the first kind one of whose words it has."""
        words = set(re.findall(r"[a-z0-9]+", liquid.lower()))
        for entry in self.kinds:
            if words & set(entry.words):
                return entry.kind
        return DEFAULT_KIND

    def of(self, kind: str) -> Handling:
        return self.settings.get(kind) or self.settings[DEFAULT_KIND]

    def flow_of(self, backend: str, pipette: str) -> tuple[float, float] | None:
        """A pipette's default (aspirate, dispense) µL/s on a backend; None if unknown.

        PyLabRobot scripts state absolute rates (``pylabrobot_flow_ul_s`` times the
        kind's fraction), Opentrons ones scale each pipette's own default rate.
        """
        if backend == "pylabrobot":
            return (self.pylabrobot_flow_ul_s, self.pylabrobot_flow_ul_s)
        return self.pipette_flow_ul_s.get(pipette)

    def aspirate_kind(self, from_plate: bool, rule: str, liquid: str,
                      over_cells: bool) -> str:
        """The kind of what an aspiration takes up: a source liquid by its name, the wells'
        contents emptied into the waste (gently over cells), else a plain aqueous liquid."""
        if not from_plate:
            return self.kind_of(liquid)
        if rule in REMOVE_RULES:
            return EMPTYING_CELLS if over_cells else EMPTYING
        return DEFAULT_KIND

    def dispense_kind(self, held: str, onto_cells: bool) -> str:
        """The kind a dispense runs at: onto cells the gentle dispense (slow, at the wall),
        whatever the tips hold; else the kind of what they hold."""
        return ONTO_CELLS if onto_cells else held

    def air_ul(self, kind: str, volume: float, capacity: float) -> float:
        """µL drawn beyond ``volume`` by an aspiration of ``kind`` that empties its wells:
        the kind's margin (a fraction, at least a floor), within what the tip has room for
        (``capacity`` less the volume).  It is air, never liquid: the ledgers leave it out."""
        handling = self.of(kind)
        if not handling.over_aspirate and not handling.over_aspirate_min_ul:
            return 0.0
        wanted = max(volume * handling.over_aspirate, handling.over_aspirate_min_ul)
        return round(max(0.0, min(wanted, capacity - volume)), 3)


class PlateLevels:
    """What each plate well holds along a command walk (the lowering's, the clock's): an
    aspiration that takes the last of it empties the well (over-aspiration may follow)."""

    __slots__ = ("levels",)

    def __init__(self, preloaded: dict[str, float]) -> None:
        self.levels = dict(preloaded)

    def add(self, wells: list[str] | tuple[str, ...], volume: float) -> None:
        levels = self.levels
        for well in wells:
            levels[well] = levels.get(well, 0.0) + volume

    def take(self, wells: list[str] | tuple[str, ...], volume: float) -> bool:
        """Take ``volume`` from each well; whether that leaves every one of them empty."""
        levels, empty = self.levels, True
        for well in wells:
            left = levels[well] = max(0.0, levels.get(well, 0.0) - volume)
            empty = empty and left <= EPSILON_UL
        return empty


@lru_cache(maxsize=1)
def _table_data() -> dict:
    """The bundled table's YAML, read once (the handling table and the drops share it)."""
    return safe_load(TABLE.read_text(encoding="utf-8"))


@lru_cache(maxsize=1)
def _hanging_drops() -> tuple[tuple[float, float], ...]:
    """``hanging_drop_ul`` of the bundled table as (tip capacity, µL) rows, smallest tip
    first, read without building :class:`HandlingTable` (an offline translate never
    validates it: issue 15); the table's validation checks the same rows."""
    rows = _table_data().get("hanging_drop_ul") or {}
    return tuple(sorted((float(tip), float(drop)) for tip, drop in rows.items()))


@lru_cache(maxsize=1)
def _openings() -> dict[int, float]:
    """``well_opening_mm`` of the bundled table (read as :func:`_hanging_drops` is)."""
    rows = _table_data().get("well_opening_mm") or {}
    return {int(size): float(mm) for size, mm in rows.items()}


@lru_cache(maxsize=1)
def mix_fraction() -> float:
    """``mix_fraction`` of the bundled table (read as :func:`_hanging_drops` is)."""
    return float(_table_data().get("mix_fraction", 0.6))


def drop_hangs(volume_ul: float, tip_capacity_ul: float, plate_size: int | None = None
               ) -> bool:
    """Whether a dispense of ``volume_ul`` from the top of a well stays on a tip of this
    capacity (``hanging_drop_ul``: the row of the smallest capacity that covers it, else
    the last row; no rows: never), unless the drop is wider than the opening of a
    ``plate_size``-well plate's wells (``well_opening_mm``): then the well takes it."""
    rows = _hanging_drops()
    drop = next((d for tip, d in rows if tip_capacity_ul <= tip + EPSILON_UL),
                rows[-1][1] if rows else 0.0)
    if volume_ul > drop + EPSILON_UL:
        return False
    opening = _openings().get(plate_size) if plate_size is not None else None
    # a sphere of the volume: its diameter against the well's opening
    return opening is None or (6 * volume_ul / math.pi) ** (1 / 3) <= opening


@lru_cache(maxsize=1)
def handling_table() -> HandlingTable:
    """The bundled table (``export/liquid_handling.yaml``), validated once."""
    path = TABLE
    table = HandlingTable.model_validate(_table_data())
    missing = {e.kind for e in table.kinds} - set(table.settings) | (
        {DEFAULT_KIND, EMPTYING, EMPTYING_CELLS, ONTO_CELLS} - set(table.settings))
    if missing:
        raise ValueError(f"{path.name}: no settings for kind(s) {', '.join(sorted(missing))}")
    return table
