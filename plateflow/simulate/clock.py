"""The run clock: how long each command takes on the robot.

Every op has the platform's fixed duration (``Platform.durations_s``: the moves).  A head
whose pipette's flow rates are known (``Head.flow_ul_s``, set by a robot export's pipette
choice) also takes the liquid's own time, at the rates the exported script sets:

* ``ASPIRATE`` of v µL: v / (aspirate fraction of the liquid's kind × the pipette's
  default aspirate rate);
* ``DISPENSE``: likewise at the dispense fraction of the kind the tips hold, or of
  ``onto_cells`` into wells that hold cells (slow, at the wall);
* the aspiration that empties its wells into the waste draws the kind's over-aspiration
  margin too (air, within the tip's room), and the dispense into the waste lets it out:
  both take that much longer, as on the robot (the lowering adds the same margin);
* ``MIX``: each cycle an aspirate and a dispense of its volume, at the held kind's rates.

The kinds and fractions are the liquid-handling table's (:mod:`plateflow.model.handling`,
``export/liquid_handling.yaml``), decided as the lowering decides them: a source liquid by
its name, the contents of wells emptied into the waste as ``emptying`` (``emptying_cells``
over cells), anything else taken from the plate as aqueous.  So a wash over cells, drawn
at a fifth of the pipette's rate, takes the plan as long as it takes the robot, and the
time limits a text states ("read within 10 min") are judged on that.

WAIT and a kinetic read's program add their own seconds (the simulator's handlers and
:func:`command_times` count them); the clock gives the command's own duration.
"""

from __future__ import annotations

from typing import Any

from plateflow.model.backend import PipetteSet
from plateflow.model.commands import CommandSequence, PlateWells
from plateflow.model.handling import (
    DEFAULT_KIND,
    EMPTYING,
    EMPTYING_CELLS,
    HandlingTable,
    PlateLevels,
    handling_table,
)
from plateflow.model.platform import Head, Platform

_SELECTS = {"SELECT_4_CHANNEL": 4, "SELECT_1_CHANNEL": 1}
_TIMED = frozenset({"ASPIRATE", "DISPENSE", "MIX"})


class Clock:
    """Seconds per command of one sequence on one platform, fed the commands in order."""

    def __init__(self, platform: Platform, sequence: CommandSequence) -> None:
        self.durations = platform.durations_s
        self.heads = platform.handlers.liquid_handler.heads
        self.timed = any(h.flow_ul_s for h in self.heads)
        """False: the fixed durations alone (no pipette flow rates are known)."""
        self.table: HandlingTable | None = handling_table() if self.timed else None
        self.reservoirs = sequence.reservoirs
        self.over_cells = set(sequence.over_cells)
        self.head: Head | None = None
        self.held: dict[str, str] = {}
        """Head name -> liquid-handling kind of what its tips hold (the last aspiration)."""
        self.kind = ""
        """The kind the last ASPIRATE, DISPENSE or MIX was timed at ("": not timed)."""
        self._rates_of: dict[tuple[str, tuple[float, float]], tuple[float, float]] = {}
        self._sources: dict[tuple[int, str], str] = {}
        """(id of a location, shared among a group's commands; rule) -> the kind drawn."""
        self.levels = PlateLevels(sequence.preloaded) if self.timed else None
        self.air: dict[str, float] = {}
        """Head name -> µL of over-aspirated air its tips hold (let out at the waste)."""
        self.capacity = platform.tips.capacity_ul

    def seconds(self, command: Any, head: Head | None = None) -> float:
        """The duration of ``command`` (the next one of the sequence), WAIT seconds aside.

        ``head``: the active head as the simulator knows it; without it the clock follows
        the selections itself (:meth:`_select`).
        """
        op = command.op
        base = self.durations.get(op, 0.0)
        if op == "DISPENSE" and command.touch_off:  # then the touch on the well's wall
            base += self.durations.get("TOUCH_OFF", 0.0)
        if not self.timed:
            return base
        if op in _SELECTS or op == "SELECT_HEAD":
            self._select(op, getattr(command, "channels", _SELECTS.get(op, 0)))
            return base
        head = head or self.head
        if op not in _TIMED or head is None or head.flow_ul_s is None:
            return base
        volume = command.volume_ul
        if op == "ASPIRATE":
            kind = self.kind = self.held[head.name] = self._aspirated(command)
            volume += self._air(command, head, kind)
            return base + volume / self._rates(kind, head.flow_ul_s)[0]
        held = self.held.get(head.name, DEFAULT_KIND)
        if op == "DISPENSE":
            dest = command.dest
            if isinstance(dest, PlateWells):
                assert self.levels is not None and self.table is not None
                self.levels.add(dest.wells, volume)
                kind = self.table.dispense_kind(held, not self.over_cells.isdisjoint(dest.wells))
            else:
                kind = held
                volume += self.air.pop(head.name, 0.0)
            self.kind = kind
            return base + volume / self._rates(kind, head.flow_ul_s)[1]
        kind = self.kind = held
        aspirate, dispense = self._rates(kind, head.flow_ul_s)
        cycle = volume / aspirate + volume / dispense
        return base + command.cycles * cycle

    def _air(self, command: Any, head: Head, kind: str) -> float:
        """µL of air an aspiration draws beyond its volume (0 unless it empties its wells)."""
        self.air[head.name] = 0.0
        source = command.source
        if not isinstance(source, PlateWells):
            return 0.0
        assert self.levels is not None and self.table is not None
        emptied = self.levels.take(source.wells, command.volume_ul)
        if not emptied or kind not in (EMPTYING, EMPTYING_CELLS):
            return 0.0
        air = self.air[head.name] = self.table.air_ul(
            kind, command.volume_ul, head.tip_capacity_ul or self.capacity)
        return air

    def _rates(self, kind: str, defaults: tuple[float, float]) -> tuple[float, float]:
        """(aspirate, dispense) µL/s of ``kind`` on a head whose default rates are these."""
        key = (kind, defaults)
        rates = self._rates_of.get(key)
        if rates is None:
            assert self.table is not None
            rates = self._rates_of[key] = self.table.of(kind).ul_s(*defaults)
        return rates

    def _select(self, op: str, channels: int) -> None:
        # As the simulator resolves a selection: the head the op names (of that channel
        # count), else the head of that count, else the narrowest wider one (a partial
        # tip pickup of a multi-channel head: its pipette, its rates).
        heads = self.heads
        self.head = next((h for h in heads if h.select == op and h.channels == channels),
                         None) or next((h for h in heads if h.channels == channels), None) \
            or min((h for h in heads if h.channels > channels), default=None,
                   key=lambda h: h.channels)

    def _aspirated(self, command: Any) -> str:
        source = command.source
        key = (id(source), command.rule)  # the sequence keeps its locations alive
        kind = self._sources.get(key)
        if kind is not None:
            return kind
        table = self.table
        assert table is not None
        if isinstance(source, PlateWells):
            cells = not self.over_cells.isdisjoint(source.wells)
            kind = table.aspirate_kind(True, command.rule, "", cells)
        else:
            liquid = self.reservoirs.get(getattr(source, "position", 0), command.liquid)
            kind = table.aspirate_kind(False, command.rule, liquid, False)
        self._sources[key] = kind
        return kind


def command_times(sequence: CommandSequence, platform: Platform) -> list[tuple[float, float]]:
    """(start, end) run time (s) of every command, as the simulator's clock counts it."""
    clock = Clock(platform, sequence)
    times: list[tuple[float, float]] = []
    now = 0.0
    if not clock.timed:  # the fixed durations alone: Clock.seconds' answer, without the call
        durations = clock.durations
        for command in sequence.commands:
            start = now
            op = command.op
            if op == "WAIT":
                now += command.seconds
            elif op == "ANALYZER_START":
                now += command.program_s
            now += durations.get(op, 0.0)
            times.append((start, now))
        return times
    for command in sequence.commands:
        start = now
        if command.op == "WAIT":
            now += command.seconds
        elif command.op == "ANALYZER_START":
            now += command.program_s  # a kinetic program: every read after the first
        now += clock.seconds(command)
        times.append((start, now))
    return times


def timed_heads(platform: Platform, pipettes: PipetteSet) -> Platform:
    """``platform`` (with ``pipettes`` mounted) whose heads know their pipettes' flow rates.

    Each head is matched to the pipette of its channel count and smallest volume (a p20
    single beside a p300 single differ there); its default rates come from the liquid-
    handling table (``pipette_flow_ul_s``; PyLabRobot: ``pylabrobot_flow_ul_s``).
    """
    backend = platform.backend
    if backend is None:
        return platform
    table = handling_table()
    handler = platform.handlers.liquid_handler
    heads = []
    for head in handler.heads:
        same = [p for p in pipettes.pipettes if p.channels == head.channels]
        spec = next((p for p in same
                     if head.min_ul is None or pipettes.floor_ul(p) == head.min_ul),
                    same[0] if same else None)
        flow = table.flow_of(backend.kind, spec.name) if spec is not None else None
        heads.append(head.model_copy(update={"flow_ul_s": flow}))
    handlers = platform.handlers.model_copy(update={
        "liquid_handler": handler.model_copy(update={"heads": heads})})
    return platform.model_copy(update={"handlers": handlers})
