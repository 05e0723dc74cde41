"""How a real robot realizes a platform: the data a robot backend (``plateflow.export``) reads.

The compiler and simulator see a platform through :class:`~plateflow.model.platform.Platform`
(heads, tips, reservoir positions, module limits).  A platform that is also a real
robot driven by its own software (Opentrons, PyLabRobot) adds a ``backend`` section
saying what stands where on that robot's deck, in that software's own names: labware
load names, deck slots, pipettes, modules.  Everything robot-specific stays in the
platform YAML file; the backend code only interprets it.

Locations of liquids are written ``"labware/WELL"`` (e.g. ``"reagents/A3"``), where
``labware`` is a key of :attr:`BackendSpec.labware`.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from plateflow.model.empty import empty_dict, empty_list


class LabwarePlacement(BaseModel):
    """One labware item on the robot's deck."""

    # defer_build: an offline translate never validates this model; it is built on first
    # use, not at import (issue 15)
    model_config = ConfigDict(extra="forbid", defer_build=True)

    load_name: str = Field(description="The robot software's own labware id.")
    location: str = Field(description='Deck slot ("2", "D2") or carrier spot ("plates:0").')
    adapter: str | None = Field(default=None, description="Adapter labware it stands on.")
    label: str = Field(default="", description="Name shown to the user in deck maps.")
    well_capacity_ul: float | None = Field(
        default=None, gt=0, description="What one well holds; checked against the vendor file."
    )
    fill_limit_ul: float | None = Field(
        default=None, gt=0, description="For the liquid waste: emptied at a pause once it "
        "holds this much, below the brim (a full trough spills when carried off).")
    dead_volume_ul: float = Field(
        default=0.0, ge=0, description="Left in a well that a tip cannot reach."
    )
    multichannel: bool = Field(
        default=False, description="A multi-channel head fits into one well (a trough)."
    )


class SpareSource(BaseModel):
    """Labware for standards and samples past the deck's own tubes, put in a free slot."""

    model_config = ConfigDict(extra="forbid", defer_build=True)

    load_name: str
    label: str = Field(description='What a person calls it; a letter is added ("tube rack C").')
    rows: int = Field(ge=1, le=16)
    columns: int = Field(ge=1)
    by: Literal["row", "column"] = Field(
        default="row", description="Loading order: row by row (tube racks) or column by column "
        "(a plate, as an 8-channel hand pipette fills it).")
    well_capacity_ul: float = Field(gt=0)
    dead_volume_ul: float = Field(ge=0)

    def wells(self) -> list[str]:
        """Its wells in loading order."""
        rows = "ABCDEFGHIJKLMNOP"[: self.rows]
        if self.by == "row":
            return [f"{r}{c}" for r in rows for c in range(1, self.columns + 1)]
        return [f"{r}{c}" for c in range(1, self.columns + 1) for r in rows]


class ModulePlacement(BaseModel):
    """A module (temperature, heater-shaker, reader) and the plate adapter on it."""

    model_config = ConfigDict(extra="forbid", defer_build=True)

    load_name: str
    location: str
    adapter: str | None = None
    wavelengths_nm: list[float] = Field(
        default_factory=empty_list, description="For a reader: the filters it has (empty: any)."
    )
    plate_sizes: list[int] = Field(
        default_factory=empty_list,
        description="For a reader: the plate formats it takes, in wells (empty: any).")
    heats: bool = Field(default=False, description="The module can also hold a temperature.")
    min_c: float | None = None
    max_c: float | None = None


class PipetteSpec(BaseModel):
    """One pipette of a pipette set, mounted for a head of the platform."""

    model_config = ConfigDict(extra="forbid", defer_build=True)

    name: str = Field(description="The robot software's instrument name.")
    mount: str = ""
    channels: int = Field(ge=1)
    min_ul: float = Field(gt=0)
    max_ul: float = Field(gt=0)
    tip_rack: str = Field(description="Load name of its tip racks.")
    accurate_from_ul: float | None = Field(
        default=None, gt=0,
        description="Below this (and above min_ul) the pipette works at its floor: a smaller "
        "pipette of the set takes such volumes, and a set with one is mounted where the run "
        "has them.  None: accurate from min_ul.")
    head: str = Field(
        default="",
        description="For a second pipette of one channel count in a set (a p20 single beside "
        "a p300 single): the name of the extra head the compiler sees for it, selected with "
        "SELECT_HEAD; empty: the platform's head with this channel count.")
    partial_refused: str = Field(
        default="",
        description="For a multi-channel pipette the deck keeps whole although its head may "
        "pick up fewer tips elsewhere (short tips put the idle nozzles below labware the "
        "longer tips clear): why, said where short columns go to the 1-channel pipette.")


class PipetteSet(BaseModel):
    """Pipettes that are mounted together; the export picks the first set that fits the volumes."""

    model_config = ConfigDict(extra="forbid", defer_build=True)

    label: str
    tip_capacity_ul: float = Field(gt=0)
    pipettes: list[PipetteSpec] = Field(min_length=1)

    def for_channels(self, channels: int) -> PipetteSpec | None:
        """The pipette with ``channels`` channels; for fewer (a partial tip pickup) the
        multi-channel pipette whose nozzles pick them up."""
        exact = next((p for p in self.pipettes if p.channels == channels), None)
        if exact is not None or channels <= 1:
            return exact
        return next((p for p in sorted(self.pipettes, key=lambda p: p.channels)
                     if p.channels > channels), None)

    def for_head(self, channels: int, by_name: bool = False) -> PipetteSpec | None:
        """The pipette a head selection means: with ``by_name`` (a SELECT_HEAD of that
        channel count) a set's named extra pipette (``head``) first, else the usual one."""
        if by_name:
            named = next((p for p in self.pipettes if p.head and p.channels == channels), None)
            if named is not None:
                return named
        usual = next((p for p in self.pipettes if not p.head and p.channels == channels), None)
        return usual or self.for_channels(channels)

    @property
    def min_ul(self) -> float:
        return max(p.min_ul for p in self.pipettes)

    def floor_ul(self, spec: PipetteSpec) -> float:
        """The smallest volume a head gives ``spec``: its minimum, or, where a smaller
        pipette of this set takes over, the volume from which ``spec`` is accurate
        (``accurate_from_ul``), so that a transfer goes to the smallest mounted pipette
        that holds it well."""
        smaller = [p.max_ul for p in self.pipettes if p.max_ul < spec.max_ul]
        if spec.accurate_from_ul is None or not smaller:
            return spec.min_ul
        return max(spec.min_ul, min(spec.accurate_from_ul, max(smaller)))


class BackendSpec(BaseModel):
    """Deck map and instruments of a real robot, in its own software's names."""

    model_config = ConfigDict(extra="forbid", defer_build=True)

    kind: Literal["opentrons", "pylabrobot"]
    robot: str = Field(description='e.g. "OT-2", "Flex", "STARLet".')
    api_level: str = ""
    gripper: bool = Field(default=False, description="The robot moves plates by itself.")
    trash: str = Field(default="", description="Where tips are dropped (a slot, if not fixed).")
    plates: dict[int, LabwarePlacement] = Field(
        description="The sample plate's labware, by plate size (96, 384)."
    )
    plate_colours: dict[str, dict[int, LabwarePlacement]] = Field(
        default_factory=empty_dict,
        description="By plate colour (black, white; see plateflow.export.plate_colour) and "
        "size: the sample plate's labware for that colour (its load name where the vendor "
        "defines the colour apart, its label for the deck map); default: ``plates``.")
    labware: dict[str, LabwarePlacement] = Field(default_factory=empty_dict)
    lids: dict[int, LabwarePlacement] = Field(
        default_factory=empty_dict,
        description="By plate size: a lid the gripper puts on and takes off the sample plate "
        "(Opentrons API 2.23 move_lid); its location is where it waits while off.")
    positions: list[str] = Field(
        description='Reservoir position 1, 2, ... as "labware/WELL" in this list\'s order.'
    )
    waste: str = Field(description='Where removed liquid goes, "labware/WELL".')
    tip_locations: list[str] = Field(min_length=1, description="Deck spots for tip racks.")
    partial_tip_locations: list[str] | None = Field(
        default=None,
        description="The tip rack spots a partial tip pickup may take tips from (the idle "
        "nozzles hang over the slot behind the rack, which must be on the deck); default: "
        "every tip location.")
    multichannel_tip_locations: list[str] | None = Field(
        default=None,
        description="The tip rack spots a multi-channel pipette may take tips from (on the "
        "OT-2 none beside a Heater-Shaker); default: every tip location.")
    modules: dict[str, ModulePlacement] = Field(
        default_factory=empty_dict,
        description="By plateflow module: heating_plate, shaker, reader."
    )
    slots: dict[str, str] = Field(
        default_factory=empty_dict,
        description="plateflow slot name -> where the plate goes there: a deck slot, "
        '"module:<name>", or "offdeck" (the user carries it).',
    )
    pipette_sets: list[PipetteSet] = Field(min_length=1)
    spare_slots: list[str] = Field(
        default_factory=empty_list,
        description="Deck slots a run may leave free (no plate, no module it uses), in the "
        "order they take spare sources when the layout's liquids outnumber the tubes.")
    spare_slots_partial: list[str] = Field(
        default_factory=empty_list,
        description="Spare slots the idle nozzles of a partial tip pickup pass over: free "
        "only in a run without partial pickups.")
    spare_sources: dict[str, SpareSource] = Field(
        default_factory=empty_dict,
        description="What a spare slot takes, in order of preference: the first kind while "
        "the overflow fits the free slots in it, else the one with the most wells.")

    @model_validator(mode="after")
    def _references(self) -> BackendSpec:
        for ref in [*self.positions, self.waste]:
            name = ref.split("/", 1)[0]
            if "/" not in ref or name not in self.labware:
                raise ValueError(f"{ref!r} must be 'labware/WELL' with a labware key listed")
        for target in self.slots.values():
            if target.startswith("module:") and target[7:] not in self.modules:
                raise ValueError(f"slot target {target!r} names a module that is not listed")
        return self

    def position(self, number: int) -> tuple[str, str]:
        """(labware key, well) of reservoir position ``number`` (1-based)."""
        labware, well = self.positions[number - 1].split("/", 1)
        return labware, well

    def waste_location(self) -> tuple[str, str]:
        labware, well = self.waste.split("/", 1)
        return labware, well
