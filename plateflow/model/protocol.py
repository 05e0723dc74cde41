"""The structured protocol: the contract between parsers, the compiler and validators.

A structured protocol separates the user's work (MANUAL steps: dilutions,
reconstitution, loading reservoirs) from the robot's work (INSTRUMENT steps,
typed operations with normalized quantities), and maps each reagent to a
reservoir position.  Every parser (the offline rules, an LLM) produces one; the
compiler consumes one.  Its JSON schema (:func:`protocol_json_schema`) is what an
LLM is asked to fill in.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from plateflow.model.compat import at_default
from plateflow.model.empty import empty_list
from plateflow.model.names import OneLine
from plateflow.model.plate_start import PlateStart
from plateflow.model.quantities import Amount, Range
from plateflow.model.reader_settings import ExtraEmissions, Flashes, Gain, IntegrationS, ReadFrom
from plateflow.model.selection import WellSelection

SCHEMA_VERSION = "1.0"

OPS = ("dispense", "transfer", "remove", "wash", "incubate", "shake", "read", "lid", "hand")
"""Instrument operation names, in the vocabulary of the benchmark format (``hand``: a step
a person does to the plate while the robot waits)."""

Op = Literal["dispense", "transfer", "remove", "wash", "incubate", "shake", "read", "lid",
             "hand"]

TargetName = Literal["all", "standards", "samples", "blanks", "controls", "sample_like"]
"""Named groups of layout wells a step can apply to.

``all`` is every used (non-empty) well; ``standards`` the calibrant wells;
``samples``, ``blanks``, ``controls`` their roles; ``sample_like`` is every well
whose liquid comes from the layout (blanks, calibrants, samples, controls).
"""

Target = TargetName | list[str] | WellSelection
"""A named group, an explicit list of well names such as ``["A1", "A2"]``, or a
:class:`WellSelection` of layout groups and roles ("the NSB wells", "every well except the
B0 wells")."""


class Span(BaseModel):
    """Where a step came from in the source text (1-based line, 0-based char offsets)."""

    model_config = ConfigDict(extra="forbid")

    line: int = Field(ge=1)
    start: int = Field(ge=0)
    end: int = Field(ge=0)
    text: str = ""


class _Step(BaseModel):
    model_config = ConfigDict(extra="forbid")

    span: Span | None = None
    warnings: list[str] = Field(default_factory=empty_list)


class DispenseStep(_Step):
    """Add a liquid to wells.

    With ``from_layout`` the liquid of each well comes from the plate layout
    (standards, samples, blanks, controls each take their own liquid); otherwise
    ``reagent`` is one liquid drawn from ``reservoir``.
    """

    op: Literal["dispense"] = "dispense"
    reagent: OneLine
    volume_ul: Amount | None = None
    reservoir: int | None = Field(default=None, ge=1)
    target: Target = "all"
    from_layout: bool = False
    per_well_from: str | None = Field(
        default=None, exclude_if=at_default(None),
        description="The plate whose wells each give their own liquid to the same well of "
        "this plate (\"the supernatant of the cell plate to the same wells\"): a transfer "
        "between plates, well to well, which the run does not hold on its deck.")
    mix_cycles: int = Field(
        default=0, ge=0,
        description="Pipette-mix cycles in each well right after dispensing, with the same tip.")
    mix_volume_ul: Amount | None = Field(
        default=None, description="Volume of each mixing cycle (\"mix 5 times with 40 µL\"); "
        "by default what the well holds, at most the tip's capacity.")
    within_s: Amount | None = Field(
        default=None, exclude_if=at_default(None),
        description="The addition must be done within this many seconds of an earlier step "
        "(\"the conjugate must go in within 10 minutes of the samples\"): from that step's "
        "first dispense to this one's last.")
    within_of: str | None = Field(
        default=None, exclude_if=at_default(None),
        description="What that time counts from, as the text names it (\"the samples\"); "
        "None: the addition before this one.")
    spread_s: Amount | None = Field(
        default=None, exclude_if=at_default(None),
        description="The addition must go from its first well to its last within this many "
        "seconds (\"within 60 s across the plate\"): a reaction every well starts at once, "
        "timed on the plan's clock (check plan.reaction_start).")
    promptly: bool = Field(
        default=False, exclude_if=at_default(False),
        description="The text asks for the addition as fast as it can be done (\"as fast as "
        "possible\"): a reaction start whose spread over the wells the validator weighs.")


class TransferStep(_Step):
    """Move liquid between wells of the plate: ``sources[i]`` -> ``targets[i]``.

    An in-plate serial dilution is one transfer whose pairs form a chain (A1->B1, B1->C1,
    ... F1->G1: each new source is an earlier target), run in order; ``dilution_factor``
    is the fold the text states ("2-fold", "1:3"), checked against the volumes.
    """

    op: Literal["transfer"] = "transfer"
    reagent: OneLine = ""
    volume_ul: Amount | None = None
    sources: list[str] = Field(default_factory=empty_list)
    targets: list[str] = Field(default_factory=empty_list)
    mix_cycles: int = Field(default=0, ge=0)
    mix_volume_ul: Amount | None = Field(
        default=None, description="Volume of each mixing cycle; by default the transfer volume.")
    dilution_factor: float | None = Field(
        default=None, gt=1, description="The fold of a serial dilution as the text states it.")


class RemoveStep(_Step):
    """Empty wells to solution waste (aspirate, decant, flick) outside a wash."""

    op: Literal["remove"] = "remove"
    target: Target = "all"
    volume_ul: Amount | None = Field(
        default=None, description="Volume to take out; by default whatever the well holds."
    )


class WashStep(_Step):
    """Fill with wash liquid and empty again, ``repeats`` times (emptying first)."""

    op: Literal["wash"] = "wash"
    repeats: int = Field(default=1, ge=1)
    volume_ul: Amount | None = None
    reagent: OneLine = "wash buffer"
    reservoir: int | None = Field(default=None, ge=1)
    target: Target = "all"
    soak_s: Amount | None = Field(
        default=None,
        description="Seconds the wash liquid stands in the wells in each cycle before they are "
                    "emptied (\"soak 30 s\", \"let stand 1 min between washes\").")


class IncubateStep(_Step):
    """Leave the plate for a time, optionally heated/cooled or shaken."""

    op: Literal["incubate"] = "incubate"
    duration_s: Amount | None = None
    temperature_c: Amount | None = None
    shake_rpm: Amount | None = None
    covered: bool | None = Field(
        default=None, description="True when the text says to cover or seal the plate."
    )
    dark: bool = False
    atmosphere: str | None = Field(
        default=None,
        description="The cell-culture incubator or atmosphere the text names (\"5% CO2\", "
                    "\"humidified incubator\"): the plate leaves the deck for it at a pause.")


class ShakeStep(_Step):
    """Mix the plate on the shaker."""

    op: Literal["shake"] = "shake"
    duration_s: Amount | None = None
    speed_rpm: Amount | None = None


ReadMode = Literal["absorbance", "fluorescence", "luminescence"]


class ReadStep(_Step):
    """Measure the plate in the reader."""

    op: Literal["read"] = "read"
    mode: ReadMode = "absorbance"
    wavelength_nm: Amount | None = None
    reference_nm: list[float] = Field(default_factory=empty_list)
    excitation_nm: float | None = None
    emission_nm: float | None = None
    within_s: Amount | None = Field(
        default=None, description="The read must end within this many seconds of an earlier "
        "step (\"read within 10 minutes of adding the stop solution\").")
    within_of: str | None = Field(
        default=None, description="What that time counts from, as the text names it (\"the "
        "stop solution\"); None: the last addition before the read.")
    # count, interval_s and temperature_c are dumped only away from a single read's values
    # (see at_default): stored protocols and everything derived from their JSON stay as
    # they were before kinetic reads existed.
    count: int = Field(
        default=1, ge=1, exclude_if=at_default(1),
        description="Reads of a kinetic read: the reader reads the plate this many times, "
                    "``interval_s`` apart, with the plate staying in the reader (\"read every "
                    "2 min for 30 min\").")
    interval_s: Amount | None = Field(
        default=None, exclude_if=at_default(None),
        description="Seconds from one read of a kinetic read to the next.")
    temperature_c: Amount | None = Field(
        default=None, exclude_if=at_default(None),
        description="The temperature the reader holds while it reads (\"read "
                                  "at 37 °C\", \"in a reader pre-warmed to 30 °C\").")
    # The reader's other settings (model/reader_settings.py), dumped only when set.
    read_from: ReadFrom
    extra_emission_nm: ExtraEmissions
    gain: Gain
    flashes: Flashes
    integration_s: IntegrationS

    @property
    def kinetic(self) -> bool:
        """Whether the reader reads the plate more than once in this step."""
        return self.count > 1


class LidStep(_Step):
    """Put the lid/seal on or take it off."""

    op: Literal["lid"] = "lid"
    action: Literal["on", "off"]


class HandStep(_Step):
    """Something a person does to the plate in the middle of the run, which no robot
    module does: blot it on paper towels, tap it dry, spin it, peel its seal.  The robot
    pauses at this point and asks for it (``instruction``, as the text says it)."""

    op: Literal["hand"] = "hand"
    instruction: OneLine = Field(min_length=1)


InstrumentStep = Annotated[
    DispenseStep | TransferStep | RemoveStep | WashStep | IncubateStep | ShakeStep | ReadStep
    | LidStep | HandStep,
    Field(discriminator="op"),
]

ManualSection = Literal[
    "reagent preparation", "plate setup", "standard and sample preparation", "reservoir loading",
    "other",
]


class StatedQuantity(BaseModel):
    """A quantity found in a manual step, kept as written plus its normalized value."""

    model_config = ConfigDict(extra="forbid")

    kind: Literal["volume", "duration", "temperature", "concentration", "dilution", "speed",
                  "wavelength", "count", "other"]
    text: str
    value: Amount | None = None
    unit: str = ""


class ManualStep(BaseModel):
    """Work the user does off the robot: preparing reagents, standards, loading reservoirs."""

    model_config = ConfigDict(extra="forbid")

    text: str
    section: ManualSection = "other"
    quantities: list[StatedQuantity] = Field(default_factory=empty_list)
    span: Span | None = None


class ReservoirAssignment(BaseModel):
    """One reservoir position and what the user loads into it."""

    model_config = ConfigDict(extra="forbid")

    reservoir: int = Field(ge=1)
    reagent: OneLine
    role: Literal["wash", "reagent"] = "reagent"
    strength: OneLine = Field(default="", description="What the text makes the liquid to, "
                              "as it says it ('2 µg/mL in PBS', '1:200'); empty: not stated.")


class StructuredProtocol(BaseModel):
    """A protocol as plateflow understands it. Round-trips to JSON losslessly."""

    model_config = ConfigDict(extra="forbid")

    schema_version: str = SCHEMA_VERSION
    kit_title: OneLine = ""
    manual: list[ManualStep] = Field(default_factory=empty_list)
    instrument: list[InstrumentStep] = Field(default_factory=empty_list)
    reservoirs: list[ReservoirAssignment] = Field(default_factory=empty_list)
    warnings: list[str] = Field(default_factory=empty_list)
    plate_start: list[PlateStart] = Field(
        default_factory=empty_list, description="What wells hold before the run (cells seeded "
        "the day before, a pre-coated plate, samples pipetted by hand): the compiler and "
        "simulator start from it, so that removing the medium from seeded cells is valid.")

    @field_validator("reservoirs")
    @classmethod
    def _unique_positions(cls, value: list[ReservoirAssignment]) -> list[ReservoirAssignment]:
        seen: set[int] = set()
        for item in value:
            if item.reservoir in seen:
                raise ValueError(f"reservoir {item.reservoir} is assigned twice")
            seen.add(item.reservoir)
        return value

    def all_warnings(self) -> list[str]:
        """The protocol's warnings, then each step's, named by its 1-based step and line
        ("step 3 (wash) (line 12): volume not stated: ..."): everything the parser warned."""
        found = list(self.warnings)
        for index, step in enumerate(self.instrument, start=1):
            line = f" (line {step.span.line})" if step.span else ""
            found += [f"step {index} ({step.op}){line}: {w}" for w in step.warnings]
        return found

    def reservoir_of(self, reagent: str) -> int | None:
        """The reservoir position holding ``reagent`` (case-insensitive), if mapped."""
        wanted = reagent.strip().lower()
        for item in self.reservoirs:
            if item.reagent.strip().lower() == wanted:
                return item.reservoir
        return None


def protocol_json_schema() -> dict:
    """The published JSON schema of :class:`StructuredProtocol`."""
    schema = StructuredProtocol.model_json_schema()
    schema["$id"] = f"https://plateflow.dev/schema/structured-protocol-{SCHEMA_VERSION}.json"
    return schema


__all__ = [
    "OPS", "SCHEMA_VERSION", "Amount", "DispenseStep", "HandStep", "IncubateStep",
    "InstrumentStep",
    "LidStep", "ManualStep", "Op", "PlateStart", "Range", "ReadStep", "RemoveStep",
    "ReservoirAssignment", "ShakeStep", "Span", "StatedQuantity", "StructuredProtocol", "Target",
    "TransferStep",
    "WashStep", "WellSelection", "protocol_json_schema",
]
