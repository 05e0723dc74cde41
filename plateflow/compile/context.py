"""What the compiler knows while it emits: the plate, the lid, the heads, the wells.

The compiler keeps its own expectation of the robot's state (the simulator
re-derives it independently), so that a remove aspirates what a well really
holds, a dispense that would overfill a well is refused at compile time with
the step's name, and tips and plate moves are emitted only when needed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

from plateflow.compile.group_targets import is_well_name, resolve_selection
from plateflow.errors import CompileError, LayoutError
from plateflow.model.commands import (
    Aspirate,
    Assumption,
    Dispense,
    Eject,
    Install,
    PlateWells,
    Select1Channel,
    Select4Channel,
    SelectChannels,
    SlotRef,
)
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import Head, Platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.model.selection import WellSelection
from plateflow.model.trusted import trusted_factory

EPSILON = 1e-6
"""Volumes closer than this (µL) are equal: floating-point noise, not liquid."""

DEFAULT_LAYOUT_SOURCE = "default layout"
"""``Assumption.source`` of a step target widened to the whole default layout."""


_MARK = {
    "standards": "mark the standards in the layout (role calibrant, with their level)",
    "blanks": "mark the blanks in the layout (role blank)",
    "controls": "mark the controls in the layout (role control)",
    "samples": "mark the samples in the layout (role sample)",
    "sample_like": "mark the blanks, standards, samples and controls in the layout",
    "all": "give the layout its used wells",
}
"""How to fix a layout that has no well for a named target."""


_TRUSTED = {command: trusted_factory(command) for command in (
    Aspirate, Dispense, Install, Eject, Select4Channel, Select1Channel, SelectChannels)}
"""Commands built without validation: nearly all of a sequence, with values the liquid and
tip tiers compute themselves (trip volumes are float divisions of checked volumes, tips
come from ``range``, locations are validated instances).  Every other command, rare and
carrying values from the protocol or the platform file, is validated as it is built."""
_BUILD_ASPIRATE = _TRUSTED[Aspirate]
_BUILD_DISPENSE = _TRUSTED[Dispense]


@dataclass
class HeldTips:
    """Tips on one head: what liquid they carry and whether they touched only empty wells."""

    liquid: str
    clean: bool = True
    tips: list[int] = field(default_factory=list)
    """The rack indices of the tips (for parking them and picking them up again)."""
    role: str = ""
    """A wash's tip set ("fill" or "empty") that is parked between cycles; "" otherwise."""


@dataclass
class CompileContext:
    """Mutable state of one compilation; tiers read and update it while emitting."""

    protocol: StructuredProtocol
    layout: PlateLayout
    platform: Platform
    tip_policy: str
    wash_policy: str = "hygienic"
    """``hygienic`` (plate-wide cycles, clean fill tips, separate emptying tips) or ``seed``."""
    whole_columns: bool = True
    """A hygienic wash takes short columns whole with the plate's free wells, where the
    head may pick up partial columns (:mod:`plateflow.compile.wash_columns`)."""
    commands: list[Any] = field(default_factory=list)
    step: int = 0
    volumes: dict[str, float] = field(default_factory=dict)
    touched: set[str] = field(default_factory=set)
    given_own: set[str] = field(default_factory=set)
    """Blank and control wells an earlier step filled with a reservoir liquid aimed at them
    ("assay buffer into the NSB and B0 wells"): that was their own liquid, so a later
    "standard or sample" dispense of the layout's liquids passes them by."""
    preloaded: dict[str, float] = field(default_factory=dict)
    plate_at: SlotRef | None = None
    lid_on: bool = False
    active_head: str | None = None
    held: dict[str, HeldTips] = field(default_factory=dict)
    next_tip: int = 0
    partial_rows: list[int] = field(default_factory=list)
    """Tip indices still free in the rack column partial pickups are taking, back row first
    (compile/tips.py takes them from row A forward: the idle nozzles behind Opentrons' H1
    nozzle then hang over empty spots)."""
    partial_end: int | None = None
    """The first tip index of the columns partial pickups have taken (from the last rack
    column downwards, so that full-column pickups never meet a started column)."""
    parked: dict[tuple[str, str], list[int]] = field(default_factory=dict)
    """(head, wash tip role) -> the tips of that set parked in the rack during a wash."""
    positions: dict[str, int] = field(default_factory=dict)
    """Liquid key (lower case) -> reservoir position."""
    reservoirs: dict[int, str] = field(default_factory=dict)
    """Reservoir position -> liquid as the protocol spells it."""
    drawn: dict[int, float] = field(default_factory=dict)
    """Reservoir position -> µL aspirated so far."""
    channels: dict[int, list[int]] = field(default_factory=dict)
    """A reagent's first position -> every position it is loaded into, in the order its
    draws use them (:mod:`plateflow.compile.channels`)."""
    channel_at: dict[int, int] = field(default_factory=dict)
    """First position -> index in ``channels`` of the one its draws take now."""
    one_channel: set[int] = field(default_factory=set)
    """Positions whose liquid stays in them (the wash liquid, a layout liquid, a tube)."""
    waste: float = 0.0
    """µL sent to the solution waste so far."""
    sources: dict[int, Any] = field(default_factory=dict)
    """Reservoir position -> its (shared) ReservoirPosition location."""
    fill_ul: dict[int, float] = field(default_factory=dict)
    """Reservoir position -> µL one fill of it gives (compile/channels.py ``usable``)."""
    grid_limits: dict[int, tuple[float, float]] = field(default_factory=dict)
    """Reservoir position -> (capacity, dead volume) on the grid (compile/liquid.py)."""
    layout_keys: frozenset[str] | None = None
    """Liquid keys of the layout's own liquids (compile/channels.py; read once)."""
    plates: dict[tuple[str, ...], PlateWells] = field(default_factory=dict)
    """Wells (channel order) -> their (shared) PlateWells location: a 1536-well ELISA's
    washes pipette the same groups again every cycle (see :meth:`plate`)."""
    blocks: dict[tuple[Any, ...], Any] = field(default_factory=dict)
    """Wells (plate order, with what else the plan depends on) -> their head blocks: the
    grouping is planned once per well set (compile/liquid.py, compile/wash_columns.py)."""
    assumptions: list[Assumption] = field(default_factory=list)
    """Choices the text does not pin down (platform defaults, limits ...), in step order."""
    samples: str = "robot"
    """How sample-like dispenses are done: "robot", "manual" or "auto" (see compiler)."""
    samples_by_hand: bool = False
    """Decided by the reservoir allocation: the user pipettes the layout's liquids."""
    samples_reason: str = ""
    """Why they are pipetted by hand (the option, or the reservoir count)."""
    preloaded_liquids: dict[str, str] = field(default_factory=dict)
    """Well -> the liquid the user pipetted there before the run (with ``preloaded``)."""
    over_cells: set[str] = field(default_factory=set)
    """Wells whose plate start leaves cells on the bottom (emptied gently by a robot)."""
    manual_dispenses: int = 0
    """Sample-like dispenses done by hand so far (only the first can be before the start)."""
    care: dict[str, str] = field(default_factory=dict)
    """Liquid key -> why it is loaded at a pause before its step (kept cold or dark)."""
    late_loads: dict[int, str] = field(default_factory=dict)
    """Reservoir position -> why it was loaded at a pause before its step (so far)."""
    selected: dict[str, tuple[str, ...]] = field(default_factory=dict)
    """A named target of the (given) layout -> its wells in plate order (:meth:`select`)."""
    head_capacity: dict[str | None, float] = field(default_factory=dict)
    """Head name -> µL one of its tips holds (:meth:`active_capacity`, asked once)."""
    interleaved: set[int] = field(default_factory=set)
    """Removal steps compiled chunk by chunk with the addition after them (over cells)."""
    transfers: dict[tuple[Any, ...], Any] = field(default_factory=dict)
    """(op, id of the location, volume, liquid or above, step, rule) -> the ASPIRATE or
    DISPENSE made for them (:meth:`aspirate`); the command holds its location alive."""
    twins: dict[int, dict[str, int]] = field(default_factory=dict)
    """Step -> plate well -> the source-plate position of the same well, for a transfer well
    to well from another plate (:mod:`plateflow.compile.source_plates`)."""

    def __post_init__(self) -> None:
        if self.plate_at is None:
            self.plate_at = self.platform.home

    @property
    def plate_size(self) -> int:
        return self.layout.plate.size

    @property
    def well_capacity(self) -> float:
        return self.platform.well_capacity(self.plate_size)

    def capacity(self, head: Head) -> float:
        """µL one tip of ``head`` holds (a head's own pipette, else the platform's tips)."""
        return head.tip_capacity_ul or self.platform.tips.capacity_ul

    def active_capacity(self) -> float:
        """µL one tip of the active head holds (asked of the platform once per head: every
        emptying group asks)."""
        name = self.active_head
        capacity = self.head_capacity.get(name)
        if capacity is None:
            capacity = self.head_capacity[name] = (
                self.platform.tips.capacity_ul if name is None
                else self.capacity(self.head(name)))
        return capacity

    @property
    def tip_capacity(self) -> float:
        return self.platform.tips.capacity_ul

    def emit(self, command_type: type, rule: str, **params: Any) -> None:
        """Append one command, stamped with the current step and ``rule``."""
        build = _TRUSTED.get(command_type)
        if build is None:
            self.commands.append(command_type(step=self.step, rule=rule, **params))
            return
        params["step"] = self.step
        params["rule"] = rule
        self.commands.append(build(params))

    def aspirate(self, rule: str, source: Any, volume: float, liquid: str | None = None
                 ) -> None:
        """``emit(Aspirate, rule, source=..., volume_ul=..., liquid=...)`` (``liquid`` only
        when given) without the keyword packing and look-up: every trip emits one.

        The same ASPIRATE again (every fill draw of a wash cycle from its position, every
        cycle's emptying of a group) is the same command object: nothing changes a
        command once emitted, and a 1536-well ELISA emits each of its transfers ~4 times
        over.  Only a positive float volume is shared (4 and 4.0 are equal keys with
        another JSON).
        """
        step = self.step
        key = ("ASPIRATE", id(source), volume, liquid, step, rule)
        command = self.transfers.get(key)
        if command is None:
            values = {"source": source, "volume_ul": volume, "step": step, "rule": rule}
            if liquid is not None:
                values["liquid"] = liquid
            command = _BUILD_ASPIRATE(values)
            if type(volume) is float and volume > 0 and (liquid is None or
                                                         type(liquid) is str):
                self.transfers[key] = command
        self.commands.append(command)

    def dispense(self, rule: str, dest: Any, volume: float, above: bool | None = None,
                 touch_off: bool = False) -> None:
        """``emit(Dispense, rule, dest=..., volume_ul=..., above=...)`` (``above`` only when
        given, ``touch_off`` only when set), shared as :meth:`aspirate` shares."""
        step = self.step
        key = ("DISPENSE", id(dest), volume, above, step, rule, touch_off)
        command = self.transfers.get(key)
        if command is None:
            values = {"dest": dest, "volume_ul": volume, "step": step, "rule": rule}
            if above is not None:
                values["above"] = above
            if touch_off:
                values["touch_off"] = True
            command = _BUILD_DISPENSE(values)
            if type(volume) is float and volume > 0 and (above is None or
                                                         type(above) is bool):
                self.transfers[key] = command
        self.commands.append(command)

    def fail(self, reason: str) -> CompileError:
        """A CompileError naming the current step (1-based in the text, 0-based in ``step``)."""
        op = self.protocol.instrument[self.step].op if self.protocol.instrument else "?"
        return CompileError(f"step {self.step + 1} ({op}): {reason}", step=self.step)

    def assume(self, parameter: str, value: float | str, unit: str, message: str,
               source: str = "platform default") -> None:
        """Record a choice the text does not pin down for ``parameter`` of the current step.

        ``message`` says what was missing (or impossible) and what was used; the step is
        prefixed, e.g. ``step 4 wash: volume not stated, used the platform default 300 µL``.
        ``source`` says why (see :class:`~plateflow.model.commands.Assumption`).  The same
        choice made twice for a step (the reservoir allocation looks at steps before they
        are compiled) is recorded once.
        """
        op = self.protocol.instrument[self.step].op
        text = f"step {self.step + 1} {op}: {message}"
        for known in self.assumptions:
            if known.step == self.step and known.parameter == parameter \
                    and known.message == text:
                return
        self.assumptions.append(Assumption(
            step=self.step, parameter=parameter, value=value, unit=unit, source=source,
            message=text))

    def select(self, target: str | list[str] | WellSelection) -> list[str]:
        """The wells a step's target names, in plate order; an error names the step."""
        # A named target of a given layout resolves the same at every step (a 1536-well
        # ELISA asks for "all" at each of its steps, each a pass over every well): once.
        known = self.selected.get(target) if isinstance(target, str) else None
        if known is not None:
            return list(known)
        try:
            if isinstance(target, WellSelection):
                if self.layout.is_default:
                    return self._default_selection(target)
                wells = resolve_selection(self.layout, target)
            else:
                wells = self.layout.select(target)
        except LayoutError as exc:
            raise self.fail(str(exc)) from None
        if not wells and isinstance(target, str) and self.layout.is_default:
            # The user gave no layout, so nobody said where standards or blanks are: the
            # whole plate is one pooled sample, and the step applies to it.
            wells = self.layout.used_wells()
            self.assume("target", "all", "",
                        f"no layout given: {target!r} applied to all wells (give a layout "
                        f"that marks the {target} to target them alone)",
                        source=DEFAULT_LAYOUT_SOURCE)
        if not wells:
            fix = (_MARK.get(target, "give the layout wells with that role")
                   if isinstance(target, str) else "list the wells")
            raise self.fail(
                f"its target {target!r} selects no well of layout {self.layout.name!r}: "
                f"{fix}, or target other wells")
        order = self._order
        chosen = sorted(dict.fromkeys(wells), key=order.__getitem__)
        if isinstance(target, str) and not self.layout.is_default:
            self.selected[target] = tuple(chosen)
        return chosen

    def _default_selection(self, target: WellSelection) -> list[str]:
        # No layout given: as for a role target, nobody said where the NSB or B0 wells
        # are, so the step applies to the whole pooled plate (an assumption).
        if target.include:
            self.assume("target", "all", "",
                        f"no layout given: {target.describe()} applied to all wells (give a "
                        "layout with those groups to target them alone)",
                        source=DEFAULT_LAYOUT_SOURCE)
        # wells left out by name ("every well except A1 and A2") need no layout to find
        left_out = {n.upper() for n in target.exclude if is_well_name(n, self.layout)}
        return [w for w in self.layout.used_wells() if w not in left_out]

    @cached_property
    def _order(self) -> dict[str, int]:
        return self.layout.plate.order()

    def head(self, name: str) -> Head:
        """A head of the platform, or a partial configuration of one (compile/tips.py)."""
        return self.platform.handlers.liquid_handler.head_named(name)

    def plate(self, wells: list[str]) -> PlateWells:
        """The location of ``wells``, validated once and shared by every command that
        pipettes them (commands never mutate their locations; the simulator and the run
        clock then check and classify each group once)."""
        key = tuple(wells)
        location = self.plates.get(key)
        if location is None:
            location = self.plates[key] = PlateWells(wells=wells)
        return location

    def volume(self, well: str) -> float:
        return self.volumes.get(well, 0.0)

    def add(self, well: str, volume: float) -> None:
        volumes = self.volumes  # volume(), inline: every fill of every wash cycle asks
        volumes[well] = volumes.get(well, 0.0) + volume
        self.touched.add(well)

    def add_each(self, wells: list[str], volume: float) -> None:
        """:meth:`add` of ``volume`` to each of ``wells`` (a group, filled together)."""
        volumes, touched = self.volumes, self.touched
        for well in wells:
            volumes[well] = volumes.get(well, 0.0) + volume
        touched.update(wells)

    def take_each(self, wells: list[str], volume: float) -> None:
        """:meth:`take` of ``volume`` from each of ``wells`` (a group, emptied together)."""
        volumes = self.volumes
        for well in wells:
            left = volumes.get(well, 0.0) - volume
            volumes[well] = 0.0 if left < EPSILON else left
        self.touched.update(wells)

    def take(self, well: str, volume: float) -> None:
        volumes = self.volumes
        left = volumes.get(well, 0.0) - volume
        volumes[well] = 0.0 if left < EPSILON else left
        self.touched.add(well)
