"""Robot actions: a compiled command sequence lowered onto one real robot's deck.

The lowering (:mod:`plateflow.export.lowering`) turns plateflow's device commands into
these actions once, for every backend: which pipette, which tip rack spot, which
labware well, which module, and where the user has to step in.  Each backend then
only spells them in its own language (:mod:`plateflow.export.opentrons` writes
Protocol API calls, :mod:`plateflow.export.pylabrobot` PyLabRobot calls).

Liquid locations are ``(labware key, wells)``: the key is ``"plate"`` for the sample
plate or a key of the platform's ``backend.labware``; ``wells`` has one entry per
channel, in channel order (a trough repeats its one well).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from plateflow.model.reader_settings import emission_text, settings_text

PLATE = "plate"
"""Labware key of the sample plate in actions and ledgers."""


@dataclass(frozen=True)
class Action:
    """Base: the instrument step (0-based) and compiler rule the action came from."""

    step: int | None
    rule: str


@dataclass(frozen=True)
class PickUpTips(Action):
    pipette: str
    rack: int
    """Index into the platform's ``backend.tip_locations``."""
    wells: tuple[str, ...]
    """Tip spots, one per channel (a full column for an 8-channel pipette)."""


@dataclass(frozen=True)
class DropTips(Action):
    pipette: str
    park: bool = False
    """Put the tips back in the spots they came from (picked up again later)."""


@dataclass(frozen=True)
class Aspirate(Action):
    pipette: str
    labware: str
    wells: tuple[str, ...]
    volume_ul: float
    """Per channel."""
    kind: str = "aqueous"
    """Liquid-handling kind (:mod:`plateflow.export.handling`): rates, height."""
    air_ul: float = 0.0
    """Per channel, drawn beyond ``volume_ul`` by the aspiration that empties its wells
    (the kind's over-aspiration margin): air once the well is empty, no liquid."""


@dataclass(frozen=True)
class Dispense(Action):
    pipette: str
    labware: str
    wells: tuple[str, ...]
    volume_ul: float
    above: bool = False
    """From the top of the well, above the liquid (the tip stays clean)."""
    kind: str = "aqueous"
    """Liquid-handling kind of the dispense: what the tips hold (rates, blow-out), or
    ``onto_cells`` into wells that hold cells (slow, at the wall)."""
    air_ul: float = 0.0
    """Per channel, the over-aspirated air let out with ``volume_ul`` (into the waste)."""
    touch_off: bool = False
    """With ``above``: then touch the tip on the well's wall, above the liquid (a drop too
    small to fall off the tip: the compiled ``DISPENSE touch_off``)."""
    contact: bool = False
    """Not ``above``, and a volume that would hang on the tip from higher up: the tip goes
    to the handling table's ``contact_bottom_mm``, so the drop meets the well."""


@dataclass(frozen=True)
class Mix(Action):
    pipette: str
    labware: str
    wells: tuple[str, ...]
    volume_ul: float
    cycles: int


@dataclass(frozen=True)
class ReadSpec:
    """What a read measures (from the compiled ANALYZER_START)."""

    mode: str
    wavelength_nm: float | None
    reference_nm: tuple[float, ...] = ()
    excitation_nm: float | None = None
    emission_nm: float | None = None
    reads: int = 1
    """Reads of a kinetic program (the plate stays in the reader)."""
    interval_s: float | None = None
    temperature_c: float | None = None
    read_from: str | None = None
    extra_emission_nm: tuple[float, ...] = ()
    gain: float | str | None = None
    flashes: int | None = None
    integration_s: float | None = None
    """The reader's other settings (model/reader_settings.py): a person sets them."""

    @classmethod
    def of(cls, start: Any) -> ReadSpec:
        """The read of a compiled ANALYZER_START."""
        return cls(mode=start.mode, wavelength_nm=start.wavelength_nm,
                   reference_nm=tuple(start.reference_nm), excitation_nm=start.excitation_nm,
                   emission_nm=start.emission_nm, reads=start.reads,
                   interval_s=start.interval_s, temperature_c=start.temperature_c,
                   read_from=start.read_from, extra_emission_nm=tuple(start.extra_emission_nm),
                   gain=start.gain, flashes=start.flashes, integration_s=start.integration_s)

    def describe(self) -> str:
        return self._measure() + self._program()

    def _measure(self) -> str:
        if self.mode == "absorbance":
            text = f"absorbance at {self.wavelength_nm:g} nm" if self.wavelength_nm else (
                "absorbance")
            if self.reference_nm:
                text += " (reference " + ", ".join(f"{r:g}" for r in self.reference_nm) + " nm)"
            return ", ".join([text, *settings_text(self)])
        parts = [self.mode]
        if self.excitation_nm:
            parts.append(f"excitation {self.excitation_nm:g} nm")
        emission = emission_text(self.emission_nm, list(self.extra_emission_nm))
        if emission:
            parts.append(emission)
        return ", ".join(parts + settings_text(self))

    def _program(self) -> str:
        """The reader settings a person sets: its temperature and kinetic program."""
        text = f", the reader at {self.temperature_c:g} °C" if self.temperature_c is not None \
            else ""
        if self.reads > 1:
            text += (f"; a kinetic program of {self.reads} reads every "
                     f"{self.interval_s or 0:g} s, the first at once, the plate staying in the "
                     "reader")
        return text


@dataclass(frozen=True)
class MovePlate(Action):
    """Put the plate somewhere: a deck slot, onto a module, or off the deck (by hand)."""

    target: str
    """A deck slot, ``"module:<name>"`` or ``"offdeck"``."""
    gripper: bool
    message: str = ""
    prepare_read: ReadSpec | None = None
    """Set when the target is an on-deck reader: what it must be set up to read."""


@dataclass(frozen=True)
class SetTemperature(Action):
    module: str
    celsius: float
    preheat: bool = False
    """Only start heating (or cooling) and go on: the module is ready when the plate comes."""


@dataclass(frozen=True)
class StopTemperature(Action):
    module: str


@dataclass(frozen=True)
class Shake(Action):
    module: str
    rpm: float


@dataclass(frozen=True)
class StopShaking(Action):
    module: str


@dataclass(frozen=True)
class Delay(Action):
    seconds: float
    message: str = ""


LID_ON = "Put the lid on the plate."
LID_OFF = "Take the lid off the plate."
THEN = " Then: "
"""How the requests of one stop are joined in its message."""


def join_requests(first: str, second: str) -> str:
    """One message for two requests the user does in one stop ("..., then continue" is the
    last request's closing, not the first's: it moves to the end)."""
    first = first.removesuffix(", then continue").removesuffix(" then continue")
    if not first.endswith((".", "!", "?", ":")):
        first += "."  # "... where it was" ends its sentence before "Then:"
    return f"{first}{THEN}{second}"


def requests_of(message: str) -> list[str]:
    """The requests one pause message joins, in order."""
    return message.split(THEN)


@dataclass(frozen=True)
class Pause(Action):
    """The robot waits for the user, who does what ``message`` says."""

    message: str
    unlatch: str = ""
    """A module the plate stands on whose latch opens for the pause (the user lifts the
    plate off a heater-shaker and puts it back: ``"module:<name>"``), else empty."""


@dataclass(frozen=True)
class Read(Action):
    module: str
    spec: ReadSpec
    number: int = 0
    """Which read of a kinetic program this is (0: a single read)."""


@dataclass(frozen=True)
class ResetTips(Action):
    """The user replaced the tip racks of ``pipette`` with full ones (after a Pause)."""

    pipette: str


@dataclass(frozen=True)
class RefillSource(Action):
    """The user refilled (or emptied, for the waste) one labware well (after a Pause)."""

    labware: str
    well: str
    volume_ul: float
    """What the well holds afterwards."""


@dataclass
class StepHeader:
    """A comment line the scripts print where a new instrument step begins."""

    step: int
    text: str


@dataclass(frozen=True)
class MoveLid(Action):
    """The gripper puts the plate's lid on (``on``) or takes it off to its waiting spot."""

    on: bool


@dataclass
class Lowered:
    """The whole run on one robot: actions in order, plus what the user must know."""

    actions: list[Action | StepHeader] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    pauses: list[str] = field(default_factory=list)
    hand_moves: list[str] = field(default_factory=list)
    """Plate moves the user makes (no gripper, or off the deck): the script stops for
    each (Opentrons' ``move_labware(use_gripper=False)``, PyLabRobot's pause)."""
    modules_used: set[str] = field(default_factory=set)
    labware_used: set[str] = field(default_factory=set)
    lid_moves: int = 0
    """MoveLid actions: the lid is on the deck (backend ``lids``) and in the deck map."""
    racks: dict[str, list[int]] = field(default_factory=dict)
    """Pipette name -> indices into ``backend.tip_locations`` it draws tips from."""
