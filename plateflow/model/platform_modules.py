"""A platform's modules (heating plate, shaker, reader) and its walk-away rules: the parts
of :class:`plateflow.model.platform.Platform` that say what the robot can do to a plate
besides pipetting, and how it keeps a run going without the user."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from plateflow.model.commands import SlotRef


class HeatingPlate(BaseModel):
    min_c: float
    max_c: float
    slot: SlotRef = SlotRef(deck="main", slot="heating_plate")


class ShakerModule(BaseModel):
    min_rpm: float
    max_rpm: float
    heated: bool = False
    min_c: float | None = Field(
        default=None, description="Lowest temperature a heated shaker holds (default: the "
        "heating plate's).")
    max_c: float | None = Field(
        default=None, description="Highest temperature a heated shaker holds (default: the "
        "heating plate's).")
    slot: SlotRef = SlotRef(deck="main", slot="shaker")

    def temperature_range(self, heater: HeatingPlate) -> tuple[float, float] | None:
        """(lowest, highest) °C the shaker holds while shaking; None when it is not heated."""
        if not self.heated:
            return None
        low = self.min_c if self.min_c is not None else heater.min_c
        high = self.max_c if self.max_c is not None else heater.max_c
        return low, high


class Wavelengths(BaseModel):
    min: float
    max: float


class ReaderModule(BaseModel):
    modes: list[str]
    absorbance_nm: Wavelengths
    fluorescence_nm: Wavelengths | None = Field(
        default=None, description="The excitation and emission wavelengths (nm, min and max) "
        "the reader's fluorescence optics reach; None: not stated (any wavelength passes).")
    temperature_c: Wavelengths | None = Field(
        default=None, description="The temperatures (°C, min and max) the reader's chamber "
        "holds while it reads; None: no temperature control, reads at room temperature only.")
    slot: SlotRef = SlotRef(deck="analyzer", slot="plate_reader")


class WalkAway(BaseModel):
    """How a robot keeps a run going without the user (all off: the paper's robot)."""

    model_config = ConfigDict(extra="forbid")

    room_temperature_on_deck: bool = Field(
        default=False,
        description="An incubation at room temperature stays where the plate is: a "
        "temperature module holds 20 °C no better than the room, and moving the plate onto "
        "it is a user intervention on a robot without a gripper.")
    cover_after_s: float | None = Field(
        default=None, gt=0,
        description="Incubations at least this long (overnight) are covered against "
        "evaporation when the text says nothing about a lid.")
    heated_from_c: float | None = Field(
        default=None,
        description="An incubation at or above this temperature (°C) loses liquid like an "
        "overnight one when the text says nothing about a lid: ``heated_cover`` says what "
        "the robot does about it; None: nothing.")
    heated_cover: Literal["lid", "note"] = Field(
        default="lid",
        description="For a heated incubation (``heated_from_c``): ``lid`` covers the plate "
        "as for an overnight one; ``note`` leaves it open and says so in an assumption "
        "line (a robot without a gripper, where each lid is two pauses for the user).")
    plate_on_shaker: bool = Field(
        default=False,
        description="A run with a shaken incubation keeps the plate on the shaker module "
        "from start to end and pipettes into it there (a heater-shaker allows pipetting "
        "when latched and not shaking), so shaking needs no plate move by hand. The "
        "shaker's slot must be marked pipettable.")


class Modules(BaseModel):
    heating_plate: HeatingPlate
    shaker: ShakerModule
    reader: ReaderModule


def fluorescence_outside(reader: ReaderModule, excitation: float | None,
                         emissions: list[float | None]) -> str | None:
    """Why a fluorescence read's wavelengths are beyond ``reader``'s optics, or None."""
    limits = reader.fluorescence_nm
    if limits is None:
        return None
    for role, value in [("excitation", excitation), *(("emission", e) for e in emissions)]:
        if value is not None and not limits.min <= value <= limits.max:
            return (f"the {role} wavelength {value:g} nm is outside the reader's fluorescence "
                    f"range {limits.min:g} to {limits.max:g} nm")
    return None

