"""Technique defaults: what the robot does where a protocol is silent about handling.

Real protocols rarely state how much wash buffer goes into a well, how fast "mix
gently" shakes, or whether the plate is covered while it sits at 37 °C; a
lab-automation engineer fills in the robot's usual technique.  These values live in the
platform file (``defaults:``) so each robot keeps its own, and the compiler records every
one it uses as an :class:`~plateflow.model.commands.Assumption` on the sequence.

They are handling technique only.  Assay chemistry (how much reagent to dispense, how
long to incubate, which wavelength to read) is never defaulted: a step missing it stays
a compile error that asks for the value.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

from pydantic import BaseModel, ConfigDict, Field

if TYPE_CHECKING:
    from plateflow.model.platform import Platform

RoomTemperature = Literal["room temperature"]
LidPolicy = Literal["as-stated", "cover-heated", "cover-all"]


def _wash_volumes() -> dict[int, float]:
    # About 80-85 % of each plate's well: enough to rinse the walls above the assay volume
    # without overflowing (96: 300 of ~360 µL, 384: 80 of ~110 µL, 1536: 10 of ~12 µL).
    return {96: 300.0, 384: 80.0, 1536: 10.0}


class TechniqueDefaults(BaseModel):
    """The ``defaults:`` section of a platform file; every field has a model default."""

    # defer_build: an offline translate never validates this model; it is built on first
    # use, not at import (issue 15)
    model_config = ConfigDict(extra="forbid", defer_build=True)

    wash_volume_ul: dict[int, float] = Field(
        default_factory=_wash_volumes,
        description="µL of wash liquid per well and cycle, by plate size, when a wash "
        "states no volume.",
    )
    shake_rpm: float = Field(
        default=500.0, gt=0, description="Speed of a shake (mix, tap) that states none.")
    shake_duration_s: float = Field(
        default=30.0, gt=0, description="Duration of a shake (mix, tap) that states none.")
    incubation_temperature: RoomTemperature | float = Field(
        default="room temperature",
        description='An incubation that states no temperature: "room temperature" waits '
        "where the plate stands (no heating plate); a number in °C incubates as if the step "
        "had stated it.",
    )
    incubation_lid: LidPolicy = Field(
        default="as-stated",
        description='The lid during an incubation whose text says nothing about it: '
        '"as-stated" leaves it as it is, "cover-heated" puts it on above room temperature '
        '(against evaporation), "cover-all" always puts it on.',
    )

    def wash_volume(self, plate_size: int) -> float | None:
        """The default wash volume for ``plate_size`` wells (None when the file has none)."""
        return self.wash_volume_ul.get(plate_size)

    def check(self, platform: Platform) -> None:
        """Raise ValueError when a default could never run on ``platform``."""
        for size, volume in self.wash_volume_ul.items():
            if volume <= 0:
                raise ValueError(f"defaults.wash_volume_ul.{size} must be more than 0 µL")
            plate = platform.plates.get(size)
            if plate is not None and volume > plate.well_capacity_ul:
                raise ValueError(
                    f"defaults.wash_volume_ul.{size} is {volume:g} µL, more than the "
                    f"{plate.well_capacity_ul:g} µL a {size}-well plate's well holds: lower it")
        shaker = platform.modules.shaker
        if not shaker.min_rpm <= self.shake_rpm <= shaker.max_rpm:
            raise ValueError(
                f"defaults.shake_rpm is {self.shake_rpm:g} rpm, outside the shaker's "
                f"{shaker.min_rpm:g} to {shaker.max_rpm:g} rpm: set defaults.shake_rpm in the "
                "platform file")
        if isinstance(self.incubation_temperature, float):
            heater = platform.modules.heating_plate
            if not heater.min_c <= self.incubation_temperature <= heater.max_c:
                raise ValueError(
                    f"defaults.incubation_temperature is {self.incubation_temperature:g} °C, "
                    f"outside the heating plate's {heater.min_c:g} to {heater.max_c:g} °C")
