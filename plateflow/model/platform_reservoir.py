"""Where a platform's liquids stand: the reservoir grid and, beside it, a sample rack.

Positions are numbered from 1: first the grid's troughs row by row (the wash position is
one of them), then the wells of the sample rack (tubes, or a deep-well source plate) row
by row.  A trough loses millilitres of dead volume, a tube or source well tens of µL, so
the compiler puts the layout's standards and samples in the rack and the reagents in
troughs (:mod:`plateflow.compile.reservoirs`).  One tip reaches a rack well at a time.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from plateflow.model.commands import SlotRef

__all__ = ["Reservoir", "SampleRack"]

_ROWS = "ABCDEFGHIJKLMNOP"


class SampleRack(BaseModel):
    """Tubes or a deep-well source plate for the layout's liquids (standards, samples)."""

    model_config = ConfigDict(extra="forbid")

    slot: SlotRef = Field(description="Where the rack stands (its A1 at the slot's x, y).")
    label: str = Field(default="sample rack", description="What a person calls it.")
    rows: int = Field(ge=1, le=len(_ROWS))
    columns: int = Field(ge=1)
    pitch_mm: float = Field(gt=0)
    capacity_ul: float = Field(gt=0, description="What one tube or well holds.")
    dead_volume_ul: float = Field(ge=0, description="Left behind in every used one.")

    @property
    def positions(self) -> int:
        return self.rows * self.columns


class Reservoir(BaseModel):
    """The reagent reservoir grid (troughs) and the optional sample rack after it."""

    model_config = ConfigDict(extra="forbid")

    slot: SlotRef = Field(
        default=SlotRef(deck="main", slot="reagent_reservoir"),
        description="Where the reservoir grid stands (its position 1 is at the slot's x, y).",
    )
    rows: int = Field(ge=1)
    columns: int = Field(ge=1)
    pitch_mm: float = 18.0
    capacity_ul: float = Field(gt=0)
    wash_position: int = Field(ge=1)
    wash_capacity_ul: float = Field(gt=0)
    dead_volume_ul: float = Field(ge=0)
    samples: SampleRack | None = Field(
        default=None, description="Rack wells numbered after the troughs (none: troughs only).")

    @property
    def troughs(self) -> int:
        """How many positions the grid has (the wash position among them)."""
        return self.rows * self.columns

    @property
    def positions(self) -> int:
        """All positions: the troughs, then the sample rack's wells."""
        return self.troughs + (self.samples.positions if self.samples else 0)

    def is_sample_well(self, position: int) -> bool:
        return self.samples is not None and self.troughs < position <= self.positions

    def sample_well(self, position: int) -> tuple[int, int]:
        """0-based (row, column) of a sample-rack position in its rack."""
        assert self.samples is not None
        return divmod(position - self.troughs - 1, self.samples.columns)

    def capacity(self, position: int) -> float:
        if self.samples is not None and self.is_sample_well(position):
            return self.samples.capacity_ul
        return self.wash_capacity_ul if position == self.wash_position else self.capacity_ul

    def dead_volume(self, position: int) -> float:
        if self.samples is not None and self.is_sample_well(position):
            return self.samples.dead_volume_ul
        return self.dead_volume_ul

    def place(self, position: int) -> str:
        """Where a person finds a position: ``trough 6`` or ``source plate B3``."""
        if self.samples is not None and self.is_sample_well(position):
            row, column = self.sample_well(position)
            return f"{self.samples.label} {_ROWS[row]}{column + 1}"
        return f"trough {position}"
