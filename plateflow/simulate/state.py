"""The digital twin's state: everything a command can depend on or change.

Liquids are tracked as compositions (liquid name -> µL) in every well and every
tip, so that a transfer of a mixture keeps exact per-liquid volumes and the
ledger can say what went where.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from plateflow.model.commands import SlotRef
from plateflow.model.layout import PlateFormat
from plateflow.model.platform import Head, Platform
from plateflow.simulate.result import LedgerEntry

TOLERANCE = 1e-6
"""µL of floating-point slack allowed when comparing volumes."""

Composition = dict[str, float]


class Vessel:
    """Liquid in a well or a tip: volume per liquid, with the running total kept alongside."""

    __slots__ = ("entries", "parts", "volume")

    def __init__(self) -> None:
        self.parts: Composition = {}
        self.volume = 0.0
        self.entries: list[LedgerEntry] = []
        """A well's history (tips keep none)."""

    def add(self, parts: Composition, volume: float) -> None:
        """Add a mixture whose components sum to ``volume``."""
        mine = self.parts
        for liquid, amount in parts.items():
            mine[liquid] = mine.get(liquid, 0.0) + amount
        self.volume += volume

    def add_liquid(self, liquid: str, volume: float) -> None:
        """Add ``volume`` of one liquid: ``add({liquid: volume}, volume)`` without the dict."""
        mine = self.parts
        mine[liquid] = mine.get(liquid, 0.0) + volume
        self.volume += volume

    def drain(self, volume: float) -> None:
        """Remove ``volume`` in proportion to the mixture and discard it (into a waste).

        The same arithmetic as :meth:`take`, without building the composition taken:
        every wash cycle sends each tip's liquid to the waste.
        """
        held = self.volume
        if held <= 0:
            return
        parts = self.parts
        if volume >= held:
            parts.clear()
            self.volume = 0.0
            return
        fraction = volume / held
        for liquid, amount in parts.items():
            parts[liquid] = amount - amount * fraction
        self.volume = held - volume

    def pour(self, into: Vessel, volume: float) -> Composition:
        """Move ``volume`` from this vessel into ``into``; return the composition moved.

        The same numbers as ``into.add(self.take(volume), volume)``.  An empty receiver
        (a tip after the waste, a well after a wash) adopts the taken dict instead of
        copying it item by item: ``0.0 + amount`` is ``amount``.  The returned dict may be
        the receiver's own, so read it before the receiver changes again.
        """
        parts = self.take(volume)  # a dict nobody else holds (see take)
        if into.parts:
            into.add(parts, volume)
        else:
            into.parts = parts
            into.volume += volume
        return parts

    def take(self, volume: float) -> Composition:
        """Remove ``volume`` in proportion to the mixture; return what was taken.

        The returned dict is new or no longer this vessel's: the caller may keep it.
        """
        held = self.volume
        if held <= 0:
            return {}
        parts = self.parts
        if volume >= held:
            # Everything goes: hand over the dict itself instead of copying and clearing
            # it (a tip empties into a well, a wash empties a well, on every trip).
            self.parts = {}
            self.volume = 0.0
            return parts
        fraction = volume / held
        taken = {}
        for liquid, amount in list(parts.items()):
            part = amount * fraction
            taken[liquid] = part
            parts[liquid] = amount - part
        self.volume = held - volume
        return taken


@dataclass
class HeadState:
    """One pipetting head: its tips (one per channel) and what each tip holds."""

    head: Head
    tips: list[int] | None = None
    contents: list[Vessel] = field(default_factory=list)
    channels: int = field(init=False)
    """``head.channels``, kept here: every ASPIRATE and DISPENSE asks (a model's getattr
    costs several times a dataclass's)."""
    tip_ul: float | None = field(init=False)
    """``head.tip_capacity_ul`` (the head's own pipette's tips; None: the platform's)."""

    def __post_init__(self) -> None:
        self.channels = self.head.channels
        self.tip_ul = self.head.tip_capacity_ul


@dataclass
class RobotState:
    """The platform's state between two commands."""

    platform: Platform
    plate: PlateFormat
    well_capacity: float
    plate_at: SlotRef | None
    """Slot of the plate; None while the plate transporter holds it (set by ``place_plate``)."""
    tip_capacity: float = 0.0
    """µL one tip holds (the platform's, kept here: every ASPIRATE checks it)."""
    waste_capacity: float = 0.0
    """µL the solution waste holds."""
    plate_pipettable: bool = False
    """Whether the liquid handler can pipette where the plate is (kept by ``place_plate``)."""
    lid_at: SlotRef | None = None
    """Lid holder the lid is parked on; None when the lid is on the plate."""
    heads: dict[str, HeadState] = field(default_factory=dict)
    active: str | None = None
    current: HeadState | None = None
    """The active head's state (kept alongside ``active`` for speed)."""
    wells: dict[str, Vessel] = field(default_factory=dict)
    reservoir_liquid: dict[int, str] = field(default_factory=dict)
    drawn: dict[int, float] = field(default_factory=dict)
    waste_ul: float = 0.0
    used_tips: set[int] = field(default_factory=set)
    tip_types: dict[int, float] = field(default_factory=dict)
    """Tip index -> µL of the tip the head that first took it carries (the BOM's tip types)."""
    time_s: float = 0.0
    heater_c: float | None = None
    shaker_rpm: float | None = None
    reader_open: bool = False
    groups: dict[tuple[str | None, int], tuple[list[str], list[Vessel]]] = field(
        default_factory=dict)
    """(head, id of a PlateWells location) -> its checked canonical wells and their vessels.

    Keyed by object identity: the sequence keeps every location alive during the run, and
    the compiler shares one location among a group's commands.
    """
    groups_by_name: dict[tuple[str | None, tuple[str, ...]], tuple[list[str], list[Vessel]]] = (
        field(default_factory=dict))
    centres: dict[str, tuple[float, float]] = field(default_factory=dict)
    """Well -> deck coordinates of its centre (``centre``)."""
    grid: tuple[float, float, float] | None = None
    """The plate's A1 centre and well pitch on the deck (``Platform.well_grid``, asked once)."""
    durations: dict[str, float] = field(default_factory=dict)
    """The platform's seconds per command op (the run clock advances after each)."""
    source_limits: dict[int, tuple[str, float, float]] = field(default_factory=dict)
    """Reservoir position -> (liquid, dead µL, capacity µL), checked at its first draw."""
    parked: set[int] = field(default_factory=set)
    """Used tips put back in their rack spots (``EJECT park``), which INSTALL may take."""
    tip_dirt: dict[int, tuple[str, int]] = field(default_factory=dict)
    """Tip -> what it first touched besides a source liquid, and the command index."""
    wash_policy: str = "hygienic"
    """The sequence's wash policy: under ``seed`` dirty tips in a source are warnings."""
    source_returns: dict[tuple[int, str], list[int]] = field(default_factory=dict)
    """(position, liquid) -> [dirty-tip aspirations, first command index] (seed policy)."""
    empty_since: dict[str, float] = field(default_factory=dict)
    """Well -> run time (s) it was emptied, until its next addition."""
    longest_dry: tuple[float, str, int | None] = (0.0, "", None)
    """Longest dry interval so far: seconds, well, step of the addition that ended it."""
    dry_wells: frozenset[str] | None = None
    """The wells whose dry time counts (the layout's used wells); None: every well.  A
    free well a wash takes with its column (compile/wash_columns.py) holds no assay."""
    over_cells: frozenset[str] = frozenset()
    """Wells that hold cells on their bottom (``CommandSequence.over_cells``): a dispense
    into them runs down the wall, which takes a small drop (simulate/drops.py)."""
    took: float = 0.0
    """Seconds the command being run takes (the run clock's, set before its handler)."""

    @classmethod
    def initial(cls, platform: Platform, plate_size: int, reservoirs: dict[int, str]
                ) -> RobotState:
        """Plate at home with the lid off (parked on the home deck's lid holder)."""
        home = platform.home
        capacity = platform.well_capacity(plate_size)  # PlatformError for an unknown size
        state = cls(
            platform=platform,
            plate=PlateFormat(size=plate_size),  # type: ignore[arg-type]
            well_capacity=capacity,
            plate_at=None,
            tip_capacity=platform.tips.capacity_ul,
            waste_capacity=platform.solution_waste_capacity_ul,
            lid_at=platform.lid_holder(home.deck),
            heads={h.name: HeadState(head=h) for h in platform.handlers.liquid_handler.heads},
            reservoir_liquid=dict(reservoirs),
            durations=platform.durations_s,
        )
        state.place_plate(home)  # PlatformError for a home slot the decks lack
        return state

    def place_plate(self, ref: SlotRef | None) -> None:
        """The plate now stands on ``ref`` (a slot of the platform), or None: in transit.

        Whether it can be pipetted there is decided once per move, not per ASPIRATE.
        """
        self.plate_at = ref
        self.plate_pipettable = ref is not None and self.platform.require_slot(ref).pipettable

    @property
    def lid_on(self) -> bool:
        return self.lid_at is None

    def end_of(self, op: str = "") -> float:
        """Run time (s) at the end of the command (``op``) that starts now: ``took`` seconds
        on the run clock (plateflow.simulate.clock)."""
        return self.time_s + self.took

    def head(self) -> HeadState | None:
        return self.current

    def centre(self, well: str) -> tuple[float, float]:
        """Deck coordinates (mm) of a canonical well's centre, asked of the platform once."""
        xy = self.centres.get(well)
        if xy is None:
            grid = self.grid
            if grid is None:  # the plate's geometry on the deck, asked of the platform once
                grid = self.grid = self.platform.well_grid(self.plate.size)
            x0, y0, pitch = grid
            row, column = self.plate.position(well)
            xy = self.centres[well] = (x0 + column * pitch, y0 + row * pitch)  # well_xy's
        return xy

    def well(self, name: str) -> Vessel:
        vessel = self.wells.get(name)
        if vessel is None:
            vessel = self.wells[name] = Vessel()
        return vessel

    def record(self, well: str, index: int, step: int | None, kind: str,
               parts: Composition) -> None:
        """Append to a well's ledger, one entry per liquid of ``parts``."""
        entries = self.well(well).entries
        for liquid, volume in parts.items():
            entries.append(LedgerEntry(index, step, kind, liquid, volume))  # type: ignore[arg-type]
