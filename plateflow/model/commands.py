"""The device command language of the reference robot, one typed model per command.

Modelled on the paper's platform (SELECT_4_CHANNEL, INSTALL, ASPIRATE, ...) and
on the Opentrons protocol engine: every command is a pydantic model with its
parameters, and a run's state is a fold of the simulator over the list.  Each
command records the structured-protocol step (0-based index into
``StructuredProtocol.instrument``) and the compiler rule (e.g. ``"2.3 wash"``)
that produced it, so the rule-assignment table of the paper's Fig. 5 can be
printed from any sequence.  ``docs/commands.md`` documents preconditions and
effects.

Locations are explicit: a liquid location is the sample plate (a list of wells,
one per active channel), a reservoir position, or the solution waste
(:mod:`plateflow.model.locations`, re-exported here).
"""

from __future__ import annotations

import hashlib
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, SerializeAsAny, TypeAdapter

from plateflow.model.compat import at_default
from plateflow.model.empty import empty_dict, empty_list
from plateflow.model.locations import LiquidLocation, PlateWells, SlotRef
from plateflow.model.locations import ReservoirPosition as ReservoirPosition
from plateflow.model.locations import SolutionWaste as SolutionWaste
from plateflow.model.reader_settings import ExtraEmissions, Flashes, Gain, IntegrationS, ReadFrom

Module = Literal[
    "liquid_handler", "plate_transporter", "plate_loader", "heating_plate", "shaker",
    "reader", "system",
]


class _Command(BaseModel):
    model_config = ConfigDict(extra="forbid")

    step: int | None = Field(default=None, description="0-based instrument step index.")
    rule: str = Field(default="", description='Compiler rule id, e.g. "2.3 wash".')


# --- liquid handler -------------------------------------------------------------------------

class Select4Channel(_Command):
    module: Literal["liquid_handler"] = "liquid_handler"
    op: Literal["SELECT_4_CHANNEL"] = "SELECT_4_CHANNEL"


class Select1Channel(_Command):
    module: Literal["liquid_handler"] = "liquid_handler"
    op: Literal["SELECT_1_CHANNEL"] = "SELECT_1_CHANNEL"


class SelectChannels(_Command):
    """Select a head by its channel count (for platforms whose head is neither 1 nor 4)."""

    module: Literal["liquid_handler"] = "liquid_handler"
    op: Literal["SELECT_HEAD"] = "SELECT_HEAD"
    channels: int = Field(ge=1)


class Install(_Command):
    """Pick up one tip per active channel from the tip rack (positions in rack order).

    A tip is new, or one a ``EJECT(park=True)`` put back in its rack spot; a parked tip
    keeps what it touched (the simulator's tip hygiene follows it back onto the head).
    """

    module: Literal["liquid_handler"] = "liquid_handler"
    op: Literal["INSTALL"] = "INSTALL"
    tips: list[int] = Field(description="0-based tip indices in the rack, one per channel.")


class Aspirate(_Command):
    module: Literal["liquid_handler"] = "liquid_handler"
    op: Literal["ASPIRATE"] = "ASPIRATE"
    source: LiquidLocation
    volume_ul: float = Field(gt=0, description="Volume per channel.")
    liquid: str = Field(default="", description="What the source holds (for the ledger).")


class Dispense(_Command):
    module: Literal["liquid_handler"] = "liquid_handler"
    op: Literal["DISPENSE"] = "DISPENSE"
    dest: LiquidLocation
    volume_ul: float = Field(gt=0, description="Volume per channel.")
    above: bool = Field(
        default=False,
        description="Dispense from the top of the well, above what it holds: the tip does "
        "not touch the well's contents (and may go back to a shared source).")
    # Dumped only when set (see at_default), so plans stored before it, and their digests,
    # stay the same.
    touch_off: bool = Field(
        default=False, exclude_if=at_default(False),
        description="With ``above``: then touch the tip on the well's wall, 1 mm below the "
        "rim and above the liquid, so that a drop too small to fall off the tip goes into "
        "the well (a platform whose head can: liquid_handler.touch_off).")


class Mix(_Command):
    module: Literal["liquid_handler"] = "liquid_handler"
    op: Literal["MIX"] = "MIX"
    location: PlateWells
    volume_ul: float = Field(gt=0)
    cycles: int = Field(ge=1)


class Eject(_Command):
    """Drop the attached tips into the tip waste, or park them back in their rack spots."""

    module: Literal["liquid_handler"] = "liquid_handler"
    op: Literal["EJECT"] = "EJECT"
    park: bool = Field(
        default=False,
        description="Put the (empty) tips back where they were picked up, for a later "
        "INSTALL of the same tips (a wash's fill and empty tips between cycles).")


class Trans(_Command):
    """Move the plate between two slots of one deck with that deck's gripper."""

    module: Literal["liquid_handler", "plate_loader"] = "liquid_handler"
    op: Literal["TRANS"] = "TRANS"
    source: SlotRef
    dest: SlotRef


class CapOpen(_Command):
    """Take the lid off the plate and park it on the deck's lid holder."""

    module: Literal["liquid_handler", "plate_loader"] = "liquid_handler"
    op: Literal["CAP_OPEN"] = "CAP_OPEN"


class CapClose(_Command):
    """Put the parked lid back on the plate."""

    module: Literal["liquid_handler", "plate_loader"] = "liquid_handler"
    op: Literal["CAP_CLOSE"] = "CAP_CLOSE"


# --- plate transporter (between decks) --------------------------------------------------------

class Get(_Command):
    module: Literal["plate_transporter"] = "plate_transporter"
    op: Literal["GET"] = "GET"
    source: SlotRef


class Put(_Command):
    module: Literal["plate_transporter"] = "plate_transporter"
    op: Literal["PUT"] = "PUT"
    dest: SlotRef


# --- environment ------------------------------------------------------------------------------

class TempPlateOn(_Command):
    module: Literal["heating_plate"] = "heating_plate"
    op: Literal["TEMPPLATE_ON"] = "TEMPPLATE_ON"
    temperature_c: float


class TempPlateOff(_Command):
    module: Literal["heating_plate"] = "heating_plate"
    op: Literal["TEMPPLATE_OFF"] = "TEMPPLATE_OFF"


class ShakeOn(_Command):
    module: Literal["shaker"] = "shaker"
    op: Literal["SHAKE_ON"] = "SHAKE_ON"
    speed_rpm: float = Field(gt=0)
    temperature_c: float | None = Field(
        default=None,
        description="Temperature a heated shaker holds while it shakes (None: not heated, the "
        "plate shakes at room temperature).",
    )


class ShakeOff(_Command):
    module: Literal["shaker"] = "shaker"
    op: Literal["SHAKE_OFF"] = "SHAKE_OFF"


class Wait(_Command):
    module: Literal["system"] = "system"
    op: Literal["WAIT"] = "WAIT"
    seconds: float = Field(ge=0)


class ManualAddition(BaseModel):
    """Liquid the user pipettes by hand into one plate well while the robot is paused."""

    # Frozen (hashable), like SlotRef: command rows are compared as tuples (evaluation).
    model_config = ConfigDict(extra="forbid", frozen=True)
    well: str
    liquid: str
    volume_ul: float = Field(gt=0)


class Pause(_Command):
    """Stop until the user confirms (a step the robot cannot do itself).

    ``adds`` lists what the user pipettes into the plate during the pause (standards and
    samples done by hand in the middle of a run), so the digital twin's volumes and
    ledger follow the plate; a plain pause adds nothing.
    """

    module: Literal["system"] = "system"
    op: Literal["PAUSE"] = "PAUSE"
    message: str
    adds: list[ManualAddition] = Field(
        default_factory=empty_list,
        description="Liquid pipetted by hand into wells during the pause.")
    plate_away: bool = Field(
        default=False, exclude_if=at_default(False),
        description="The user takes the plate off the deck for the pause (an incubator, a "
        "centrifuge) and brings it back: a module that holds the plate lets go of it first.")


# --- reader -----------------------------------------------------------------------------------

class AnalyzerOpen(_Command):
    module: Literal["reader"] = "reader"
    op: Literal["ANALYZER_OPEN"] = "ANALYZER_OPEN"


class AnalyzerStart(_Command):
    module: Literal["reader"] = "reader"
    op: Literal["ANALYZER_START"] = "ANALYZER_START"
    mode: Literal["absorbance", "fluorescence", "luminescence"] = "absorbance"
    wavelength_nm: float | None = None
    reference_nm: list[float] = Field(default_factory=empty_list)
    excitation_nm: float | None = None
    emission_nm: float | None = None
    # The fields of kinetic programs are dumped only away from a single read's values (see
    # at_default), so stored plans and their digests stay as they were before them.
    reads: int = Field(default=1, ge=1, exclude_if=at_default(1),
                       description="Reads of a kinetic reader program.")
    interval_s: float | None = Field(
        default=None, ge=0, exclude_if=at_default(None),
        description="Seconds between the reads of a kinetic program.")
    temperature_c: float | None = Field(
        default=None, exclude_if=at_default(None),
        description="The temperature the reader holds during the program.")
    # The reader's other settings as the read states them (model/reader_settings.py).
    read_from: ReadFrom
    extra_emission_nm: ExtraEmissions
    gain: Gain
    flashes: Flashes
    integration_s: IntegrationS

    @property
    def program_s(self) -> float:
        """Seconds a kinetic program runs beyond one read (the plate stays in the reader)."""
        return (self.reads - 1) * (self.interval_s or 0.0)


class AnalyzerClose(_Command):
    module: Literal["reader"] = "reader"
    op: Literal["ANALYZER_CLOSE"] = "ANALYZER_CLOSE"


Command = Annotated[
    Select4Channel | Select1Channel | SelectChannels | Install | Aspirate | Dispense | Mix
    | Eject | Trans | CapOpen | CapClose | Get | Put | TempPlateOn | TempPlateOff | ShakeOn
    | ShakeOff | Wait | Pause | AnalyzerOpen | AnalyzerStart | AnalyzerClose,
    Field(discriminator="op"), SerializeAsAny(),  # see LiquidLocation
]

COMMAND_ADAPTER: TypeAdapter[list[Command]] = TypeAdapter(
    list[Command], config=ConfigDict(defer_build=True))
"""Validates a command list from outside (JSON files, a model's direct mapping); built on its
first use, not at import (a translate never uses it: the compiler's commands are trusted)."""


class Assumption(BaseModel):
    """A choice the compiler made that the protocol text does not pin down, with its reason.

    ``source`` says why: ``platform default`` (handling technique the text leaves out:
    wash volume, shake speed and time, an incubation's temperature and lid),
    ``platform limit`` (a stated range narrowed to what a module can do, or shaking
    dropped where a platform cannot shake and heat at once), ``default layout`` (a step
    aimed at wells the default layout does not mark) or ``samples by hand`` (standards
    and samples the user pipettes).  Assay chemistry is never assumed.  ``message`` is
    the line shown to people, e.g. ``step 4 wash: volume not stated, used the platform
    default 300 µL``.
    """

    model_config = ConfigDict(extra="forbid")

    step: int = Field(ge=0, description="0-based instrument step index.")
    parameter: str = Field(description='The step field filled in, e.g. "volume_ul".')
    value: float | str
    unit: str = ""
    source: str = "platform default"
    message: str


PRELOADED_LIQUID = "previous solution"
"""The liquid name ledgers give to ``CommandSequence.preloaded`` volumes."""


class CommandSequence(BaseModel):
    """A compiled program: the commands plus what it was compiled for."""

    model_config = ConfigDict(extra="forbid")

    platform: str = Field(description="Platform id the sequence targets.")
    plate_size: int = 96
    commands: list[Command] = Field(default_factory=empty_list)
    reservoirs: dict[int, str] = Field(
        default_factory=empty_dict, description="Reservoir position -> liquid loaded there."
    )
    wells: list[str] = Field(default_factory=empty_list, description="Used wells of the layout.")
    preloaded: dict[str, float] = Field(
        default_factory=empty_dict,
        description="µL each well holds before the run, put there by hand (e.g. the previous "
        "solution a first remove step takes out).",
    )
    preloaded_liquids: dict[str, str] = Field(
        default_factory=empty_dict,
        description="Well -> the liquid of its preloaded volume, where the user pipetted a "
        "known liquid by hand (standards and samples with --samples manual); wells not "
        f"listed hold {PRELOADED_LIQUID!r}.",
    )
    assumptions: list[Assumption] = Field(
        default_factory=empty_list,
        description="Values the protocol left out (or that the platform cannot do as written) "
        "and the compiler filled in, one per step and parameter, each with its reason.",
    )

    pipettes: str = Field(
        default="", description="The robot's pipette set the plan was made for (its label, "
        "for a robot export); empty: the platform's own heads and tips.")
    late_loads: dict[int, str] = Field(
        default_factory=empty_dict,
        description="Reservoir position -> why the user loads it at a pause just before the "
        "step that first uses it, not before the run (a reagent kept cold or dark).")

    # Dumped only when not empty (see at_default), so plans stored before these fields
    # existed, and their digests, stay the same.
    over_cells: list[str] = Field(
        default_factory=empty_list, exclude_if=at_default([]),
        description="Wells that hold cells on their bottom from the start (a seeded plate): "
        "the robot empties them gently, above the cells.")

    spare_labware: list[str] = Field(
        default_factory=empty_list, exclude_if=at_default([]),
        description='Spare sources the plan adds to a robot deck, "kind@slot" in position '
        "order (export/deck_spare.py); empty: the platform file's deck.")
    wash_policy: Literal["hygienic", "seed"] = Field(
        default="hygienic",
        description="How the washes were planned: 'hygienic' (every tip hygiene breach is a "
        "rejection) or 'seed' (the paper's Fig. 5 wash, whose tips go back to the wash "
        "liquid after the waste: the simulator lists each such return as a warning).")

    def digest(self) -> str:
        """A short fingerprint of the plan: the same for the same commands, reservoirs and
        starting state, so the review, the bill of materials and every script exported
        from this sequence can be matched (12 hex digits of SHA-256 over its JSON)."""
        # The JSON's UTF-8 bytes as pydantic writes them (model_dump_json's str, encoded
        # again, is the same bytes: a 1536-well plan's 3.6 MB decoded and encoded for
        # nothing), each repeated command object written once (plateflow.model.shared_json).
        from plateflow.model.shared_json import sequence_json

        data = sequence_json(self, exclude={"assumptions"})
        return hashlib.sha256(data).hexdigest()[:12]

    def preloaded_liquid(self, well: str) -> str:
        """The liquid name a preloaded volume in ``well`` has in ledgers."""
        return self.preloaded_liquids.get(well, PRELOADED_LIQUID)
