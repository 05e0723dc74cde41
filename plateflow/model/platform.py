"""Platform descriptions: decks, slots, heads, tips, plates, reservoir and timings.

A platform is data (``plateflow/platforms/*.yaml``), validated into these models,
so that the compiler and simulator contain no robot constants of their own.  Its
optional ``defaults:`` section (:mod:`plateflow.model.technique`) is the robot's
handling technique where a protocol is silent.
:func:`load_platform` takes a bundled id (``bioforge``) or a path to a YAML file.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from plateflow import yamlio
from plateflow.errors import PlatformError, problem_message
from plateflow.model.backend import BackendSpec
from plateflow.model.commands import SlotRef
from plateflow.model.empty import empty_dict
from plateflow.model.platform_modules import (
    HeatingPlate,
    Modules,
    ReaderModule,
    ShakerModule,
    WalkAway,
    Wavelengths,
)
from plateflow.model.platform_reservoir import Reservoir, SampleRack
from plateflow.model.technique import TechniqueDefaults
from plateflow.yamlio import safe_load

__all__ = ["PLATFORM_DIR", "Deck", "Head", "HeatingPlate", "Modules", "Platform", "ReaderModule",
           "Reservoir", "ShakerModule", "Slot", "Tips", "SampleRack", "WalkAway", "Wavelengths",
           "bundled_platforms", "load_platform"]

PLATFORM_DIR = Path(__file__).resolve().parent.parent / "platforms"


class Slot(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    number: int
    fixture: str
    x: float = 0.0
    y: float = 0.0
    pipettable: bool = False
    holds_plate: bool = Field(
        default=False, description="A plate may be put here (pipettable slots always can)."
    )


class Deck(BaseModel):
    model_config = ConfigDict(extra="forbid")
    label: str
    slots: list[Slot]

    def slot(self, name: str) -> Slot | None:
        return next((s for s in self.slots if s.name == name), None)


class Stacker(BaseModel):
    label: str
    capacity: int = Field(ge=0)


class Head(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    channels: int = Field(ge=1)
    select: str = Field(description="The command that activates this head.")
    spacing_mm: float = 9.0
    axis: Literal["row", "column"] | None = Field(
        default=None,
        description="How the channels line up on the plate; by default a column for 8 or "
        "more channels, a row otherwise.",
    )
    tip_capacity_ul: float | None = Field(
        default=None, gt=0,
        description="µL one tip of this head holds (its pipette's maximum); default: the "
        "platform's tips.capacity_ul.")
    min_ul: float | None = Field(
        default=None, gt=0,
        description="Smallest volume this head pipettes accurately: a smaller volume goes to "
        "another head (e.g. a p20 single beside a p300 multi).")
    flow_ul_s: tuple[float, float] | None = Field(
        default=None, description="Its pipette's default aspirate and dispense flow rates "
        "(µL/s), set by the robot export's pipette choice: the run clock then adds each "
        "volume's time at the liquid kind's rate (plateflow.simulate.clock) to the fixed "
        "ASPIRATE, DISPENSE and MIX durations, which count the moves only.  None: the fixed "
        "durations alone.")

    partial_min: int | None = Field(
        default=None, ge=2,
        description="Partial tip pickup: the fewest nozzles of this multi-channel head that "
        "may pick up tips and pipette as a shorter column (Opentrons PARTIAL_COLUMN, 2-7 of "
        "an 8-channel); None: the head always uses every channel.")
    partial_refused: str = Field(
        default="",
        description="Why this robot keeps the head whole although its pipette could pick up "
        "fewer tips (a deck the unused nozzles would hit): said where short columns go to "
        "the 1-channel head.")
    partial_of: str | None = Field(
        default=None,
        description="Set on a partial configuration of a head (see :meth:`partial`): the name "
        "of the physical head whose nozzles it uses.")

    def partial(self, nozzles: int) -> Head:
        """This head picking up ``nozzles`` tips only: a narrower head on the same mount."""
        return self.model_copy(update={
            "name": f"{self.name} ({nozzles} nozzles)", "channels": nozzles,
            "partial_of": self.name, "partial_min": None,
            "axis": self.line_axis()})

    @property
    def physical(self) -> str:
        """The name of the mount's head (a partial configuration's own head)."""
        return self.partial_of or self.name

    def line_axis(self) -> Literal["row", "column"]:
        """The plate direction the channels line up along (see ``axis``)."""
        if self.axis is not None:
            return self.axis
        return "column" if self.channels >= 8 else "row"


class PlateTransporter(BaseModel):
    label: str
    exchange: list[SlotRef] = Field(min_length=2)


class LiquidHandler(BaseModel):
    label: str
    deck: str
    lid_holder: str
    heads: list[Head] = Field(min_length=1)
    touch_off: bool = Field(
        default=False,
        description="The head can touch a tip on a well's wall after a dispense from its top "
        "(Opentrons touch_tip): a drop too small to fall off the tip goes to the wall, the tip "
        "staying above the liquid.  False: such a dispense goes in contact with the well's "
        "bottom or contents instead, and the tip is fresh before it draws again.")

    def head_named(self, name: str) -> Head:
        """The head called ``name``, or the partial configuration of one of that name."""
        for head in self.heads:
            if head.name == name:
                return head
        for head in self.heads:
            prefix = f"{head.name} ("
            if head.partial_min and name.startswith(prefix) and name.endswith(" nozzles)"):
                return head.partial(int(name[len(prefix):-len(" nozzles)")]))
        raise KeyError(name)

    def head_for(self, channels: int) -> Head | None:
        """The head with ``channels`` channels, else a partial configuration of a wider one."""
        head = next((h for h in self.heads if h.channels == channels), None)
        if head is not None:
            return head
        wider = next((h for h in self.heads if h.partial_min is not None
                      and h.partial_min <= channels < h.channels), None)
        return wider.partial(channels) if wider is not None else None

    def widest_head(self) -> Head:
        return max(self.heads, key=lambda h: h.channels)

    def single_head(self) -> Head | None:
        return next((h for h in self.heads if h.channels == 1), None)


class PlateLoader(BaseModel):
    label: str
    deck: str
    lid_holder: str


class Handlers(BaseModel):
    plate_transporter: PlateTransporter
    liquid_handler: LiquidHandler
    plate_loader: PlateLoader


class Tips(BaseModel):
    capacity_ul: float = Field(gt=0)
    min_volume_ul: float | None = Field(
        default=None, gt=0,
        description="Smallest volume the pipette delivers with these tips; a step that "
        "pipettes less is refused (plateflow/validate/limits.py).  Default: the smallest "
        "pipette of the platform's backend, else plateflow's floor (validate/limits.yaml).")
    racks: int = Field(ge=1)
    rows: int = Field(ge=1)
    columns: int = Field(ge=1)

    @property
    def total(self) -> int:
        return self.racks * self.rows * self.columns


class PlateGeometry(BaseModel):
    well_capacity_ul: float = Field(gt=0)
    pitch_mm: float = Field(gt=0)
    a1_x: float
    a1_y: float


class Platform(BaseModel):
    """A robot the compiler can target and the simulator can run."""

    model_config = ConfigDict(extra="forbid")

    id: str
    name: str
    kind: str = "reference"
    decks: dict[str, Deck]
    stackers: dict[str, Stacker] = Field(default_factory=empty_dict)
    home: SlotRef
    handlers: Handlers
    tips: Tips
    plates: dict[int, PlateGeometry]
    reservoir: Reservoir
    solution_waste_capacity_ul: float = Field(gt=0)
    modules: Modules
    durations_s: dict[str, float]
    defaults: TechniqueDefaults = Field(
        default_factory=TechniqueDefaults,
        description="Handling technique for values a protocol leaves out (never chemistry).",
    )
    wash_policy: Literal["hygienic", "seed"] = Field(
        default="hygienic",
        description="How a wash is planned unless the caller says: 'hygienic' (a plate "
        "operation, fill tips that stay clean, separate emptying tips) or 'seed' (the "
        "paper's Fig. 5: each head block runs all its cycles with one tip set).")
    walk_away: WalkAway = Field(default_factory=WalkAway)
    backend: BackendSpec | None = Field(
        default=None,
        description="For a real robot driven by its own software: its deck map (plateflow.export).",
    )

    @model_validator(mode="after")
    def _consistent(self) -> Platform:
        for deck in (self.handlers.liquid_handler.deck, self.handlers.plate_loader.deck):
            if deck not in self.decks:
                raise ValueError(f"handler deck '{deck}' is not among the decks")
        modules = self.modules
        for ref in [self.home, *self.handlers.plate_transporter.exchange,
                    modules.heating_plate.slot, modules.shaker.slot, modules.reader.slot,
                    self.reservoir.slot]:
            self.require_slot(ref)
        rack = self.reservoir.samples
        for what, ref in (("reservoir", self.reservoir.slot),
                          ("sample rack", rack.slot if rack else None)):
            if ref is None:
                continue
            self.require_slot(ref)
            if ref.deck != self.handlers.liquid_handler.deck:
                raise ValueError(f"the {what} stands on deck '{ref.deck}', but the liquid "
                                 f"handler pipettes on deck '{self.handlers.liquid_handler.deck}'")
        self.defaults.check(self)
        for handler in (self.handlers.liquid_handler, self.handlers.plate_loader):
            self.require_slot(SlotRef(deck=handler.deck, slot=handler.lid_holder))
        if self.reservoir.wash_position > self.reservoir.troughs:
            raise ValueError("reservoir wash_position is outside the reservoir grid")
        return self

    def require_slot(self, ref: SlotRef) -> Slot:
        deck = self.decks.get(ref.deck)
        slot = deck.slot(ref.slot) if deck else None
        if slot is None:
            raise PlatformError(f"platform {self.id} has no slot {ref.deck}/{ref.slot}")
        return slot

    def holds_plate(self, ref: SlotRef) -> bool:
        """Whether a plate may stand on ``ref``: marked so, pipettable, a module or exchange."""
        slot = self.require_slot(ref)
        modules = self.modules
        special = {self.home, *self.handlers.plate_transporter.exchange,
                   modules.heating_plate.slot, modules.shaker.slot, modules.reader.slot}
        return slot.holds_plate or slot.pipettable or ref in special

    def lid_holder(self, deck: str) -> SlotRef | None:
        """The lid holder of the handler working on ``deck`` (None if that deck has none)."""
        for handler in (self.handlers.liquid_handler, self.handlers.plate_loader):
            if handler.deck == deck:
                return SlotRef(deck=deck, slot=handler.lid_holder)
        return None

    def slot_number(self, ref: SlotRef) -> int:
        return self.require_slot(ref).number

    def duration(self, op: str) -> float:
        return float(self.durations_s.get(op, 0.0))

    def well_capacity(self, plate_size: int) -> float:
        if plate_size not in self.plates:
            raise PlatformError(f"platform {self.id} has no {plate_size}-well plate geometry")
        return self.plates[plate_size].well_capacity_ul

    def well_xy(self, plate_size: int, row: int, column: int) -> tuple[float, float]:
        """Deck coordinates (mm) of a well's centre, 0-based row and column."""
        x0, y0, pitch = self.well_grid(plate_size)
        return x0 + column * pitch, y0 + row * pitch

    def well_grid(self, plate_size: int) -> tuple[float, float, float]:
        """(x, y) of well A1's centre on the deck (mm) and the well pitch: a well's centre is
        ``x + column * pitch, y + row * pitch`` (:meth:`well_xy`; a caller placing every
        well of a 1536-well plate asks for these once)."""
        geometry = self.plates[plate_size]
        slot = self.require_slot(self.home)
        return slot.x + geometry.a1_x, slot.y + geometry.a1_y, geometry.pitch_mm

    def reservoir_xy(self, position: int) -> tuple[float, float]:
        """Deck coordinates (mm) of a reservoir position, numbered row by row from 1
        (the troughs, then the sample rack's wells)."""
        grid = self.reservoir
        if grid.samples is not None and grid.is_sample_well(position):
            slot = self.require_slot(grid.samples.slot)
            row, column = grid.sample_well(position)
            return slot.x + column * grid.samples.pitch_mm, slot.y + row * grid.samples.pitch_mm
        slot = self.require_slot(grid.slot)
        row, column = divmod(position - 1, grid.columns)
        return slot.x + column * grid.pitch_mm, slot.y + row * grid.pitch_mm


@lru_cache(maxsize=16)
def _load_cached(path: str) -> Platform:
    try:
        data = safe_load(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise PlatformError(f"platform file {path} does not exist") from None
    except UnicodeDecodeError:
        raise PlatformError(f"platform file {path} is not UTF-8 text") from None
    except yamlio.YAMLError as exc:  # (looked up only here: PyYAML loads lazily)
        raise PlatformError(f"platform file {path} is not valid YAML: {exc}") from None
    if not isinstance(data, dict):
        raise PlatformError(f"platform file {path} must be a YAML mapping (id, name, decks, ...)")
    try:
        return Platform.model_validate(data)
    except ValidationError as exc:
        problem = exc.errors()[0]
        where = ".".join(str(p) for p in problem["loc"]) or "top level"
        raise PlatformError(f"platform file {path}: {where}: {problem_message(problem)}") from None
    except PlatformError as exc:  # a cross-reference check: say which file
        raise PlatformError(f"platform file {path}: {exc}") from None


def bundled_platforms() -> list[str]:
    return sorted(p.stem for p in PLATFORM_DIR.glob("*.yaml"))


def load_platform(spec: str | Path = "bioforge") -> Platform:
    """Load a bundled platform by id, or a YAML file by path."""
    text = str(spec)
    candidate = PLATFORM_DIR / f"{text}.yaml"
    if candidate.exists():
        return _load_cached(str(candidate))
    if Path(text).exists():
        return _load_cached(str(Path(text).resolve()))
    raise PlatformError(
        f"unknown platform '{text}': use one of {', '.join(bundled_platforms())} "
        "or a path to a platform YAML file"
    )
