"""What a simulation returns: the verdict, the per-well ledger, the bill of materials.

These are plain pydantic models so that the CLI, the web app, the run store and
the robot backends can serialize and compare them.  The per-well ledger is the
contract the robot-backend cross-checks rely on: every liquid movement into or
out of a plate well, in command order, one entry per liquid component.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from plateflow.model.empty import empty_dict, empty_list


class Rejection(BaseModel):
    """The first command the simulator found impossible, and why."""

    model_config = ConfigDict(extra="forbid")

    index: int = Field(description="0-based index of the command in the sequence.")
    op: str = Field(description='The command name, e.g. "ASPIRATE".')
    reason: str = Field(description="What is wrong and how to fix it.")
    step: int | None = Field(default=None, description="Instrument step the command came from.")
    rule: str = Field(default="", description="Compiler rule id the command carries.")

    def message(self) -> str:
        """One line fit for a terminal: ``command 12 (ASPIRATE, step 2): reason`` (1-based)."""
        where = f"command {self.index + 1} ({self.op}"  # 1-based, as commands.txt numbers them
        if self.step is not None:
            where += f", step {self.step + 1}"
        return f"{where}): {self.reason}"


@dataclass(slots=True)
class LedgerEntry:
    """One liquid movement into (``add``) or out of (``remove``) a well.

    ``index`` is the ASPIRATE/DISPENSE command's index (-1 for a preloaded volume),
    ``step`` its instrument step, ``volume_ul`` the µL of ``liquid`` moved.  A
    movement of a mixture is recorded as one entry per component liquid, in
    proportion to the mixture, so sums per liquid are exact.

    A slots dataclass rather than a pydantic model because a run makes thousands
    of them (a pydantic model costs ten times as much to create); pydantic still
    validates and serializes it like a model inside :class:`WellLedger`.

    A value: nothing changes an entry once made, so the wells of one command that moved
    the same amount of the same liquid share one (:mod:`plateflow.simulate.pipetting`).
    """

    index: int
    step: int | None
    kind: Literal["add", "remove"]
    liquid: str
    volume_ul: float


class WellLedger(BaseModel):
    """The history and final state of one well the run touched."""

    model_config = ConfigDict(extra="forbid")

    well: str
    final_volume_ul: float
    contents: dict[str, float] = Field(
        default_factory=empty_dict, description="Final volume per liquid (µL), mixtures split."
    )
    entries: list[LedgerEntry] = Field(default_factory=empty_list)

    def added(self, liquid: str | None = None) -> float:
        """Total volume added, of one liquid or of all."""
        return sum(e.volume_ul for e in self.entries
                   if e.kind == "add" and (liquid is None or e.liquid == liquid))

    def contents_after(self, step: int) -> dict[str, float]:
        """Volume per liquid when instrument step ``step`` ended (entries replayed).

        An in-plate serial dilution is read from it: the calibrant's share of each well
        right after the transfer, before later additions change every well alike.
        """
        parts: dict[str, float] = {}
        for entry in self.entries:
            if entry.step is not None and entry.step > step:
                break
            sign = 1.0 if entry.kind == "add" else -1.0
            parts[entry.liquid] = parts.get(entry.liquid, 0.0) + sign * entry.volume_ul
        return {liquid: v for liquid, v in parts.items() if v > 1e-9}

    def removed(self, liquid: str | None = None) -> float:
        """Total volume removed, of one liquid or of all."""
        return sum(e.volume_ul for e in self.entries
                   if e.kind == "remove" and (liquid is None or e.liquid == liquid))


class ReservoirLoad(BaseModel):
    """What the user must load into one reservoir position before the run."""

    model_config = ConfigDict(extra="forbid")

    position: int
    liquid: str
    place: str = Field(default="", description="Where the position stands on the deck, as "
                       "a person finds it ('trough 6', 'tube rack A A1').")
    sample_well: bool = Field(default=False, description="A tube or source-plate well (one "
                              "tip reaches it), not a trough.")
    drawn_ul: float = Field(description="Volume the run aspirates from this position.")
    dead_volume_ul: float = Field(description="Left behind, unreachable by the tips.")
    load_ul: float = Field(description="drawn + dead volume: what to pour in.")
    capacity_ul: float
    loaded_at_pause: str = Field(
        default="", description="Why this position is loaded at a pause just before the step "
        "that first uses it, not before the run (kept cold or dark); empty: before the run.")


class PlateLoad(BaseModel):
    """Wells that must hold a liquid before the run starts (``CommandSequence.preloaded``):
    cells seeded in medium, standards and samples pipetted by hand."""

    model_config = ConfigDict(extra="forbid")

    liquid: str
    volume_ul: float = Field(description="µL per well.")
    wells: list[str] = Field(default_factory=empty_list, description="In plate order.")


class BillOfMaterials(BaseModel):
    """Everything the run consumes: liquids per reservoir position and tips, and what the
    plate holds at the start."""

    model_config = ConfigDict(extra="forbid")

    reservoirs: list[ReservoirLoad] = Field(default_factory=empty_list)
    plate_start: list[PlateLoad] = Field(
        default_factory=empty_list, description="What the plate must hold before the run, one "
        "entry per liquid and volume (empty: the run starts from an empty plate).")
    tips: dict[str, int] = Field(default_factory=empty_dict, description="Tips used per tip type.")
    tip_racks: dict[str, str] = Field(
        default_factory=empty_dict, description="By tip type, on a robot: the racks its script "
        "loads (load name, slots, pipette) and those swapped in at pauses.")
    solution_waste_ul: float = 0.0

    def load_for(self, position: int) -> ReservoirLoad | None:
        return next((r for r in self.reservoirs if r.position == position), None)


class SimulationResult(BaseModel):
    """The digital twin's verdict on a command sequence.

    ``ok`` is True when every command was possible; otherwise ``rejection`` names
    the first impossible one, and the other fields describe the state reached
    just before it.
    """

    model_config = ConfigDict(extra="forbid")

    ok: bool
    rejection: Rejection | None = None
    commands_run: int = Field(description="Commands executed (all of them when ok).")
    wells: dict[str, WellLedger] = Field(default_factory=empty_dict)
    bill_of_materials: BillOfMaterials = Field(default_factory=BillOfMaterials)
    estimated_time_s: float = 0.0
    plate_location: str = Field(default="", description='Where the plate ended, "deck/slot".')
    lid_on: bool = False
    longest_empty_s: float = Field(
        default=0.0, description="Longest time (s) a well that held liquid stood empty before "
        "its next addition: during a wash and between the last wash and the next reagent.")
    longest_empty_well: str = Field(default="", description="The well of longest_empty_s.")
    longest_empty_step: int | None = Field(
        default=None, description="Step (0-based) of the addition that ended that interval.")
    warnings: list[str] = Field(
        default_factory=empty_list, description="What runs but is not good practice (tip hygiene "
        "under the seed wash policy), one line each.")
