"""Compiling for a robot: troughs for 8-channel liquids, tubes for samples, partial pickups.

The part of :mod:`plateflow.export.plan` that calls the shared compiler: liquids an
8-channel pipette draws are moved to trough positions and layout liquids drawn one well
at a time to tubes (reservoir map entries, the compiler's own mechanism); the heads'
partial pickups are tried first and dropped where the racks or the simulator refuse
them; washes keep off the plate's free wells where filling them would cost the user
more buffer refills or waste emptyings.
"""

from __future__ import annotations

import math

from plateflow.compile import compile_protocol
from plateflow.compile.wash_columns import washed_free_wells
from plateflow.errors import CompileError
from plateflow.export.heads import head_channels, partial_note, whole_heads
from plateflow.model.backend import BackendSpec
from plateflow.model.commands import (
    Aspirate,
    CommandSequence,
    Dispense,
    ReservoirPosition,
    SolutionWaste,
)
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import Platform
from plateflow.model.protocol import ReservoirAssignment, StructuredProtocol
from plateflow.simulate import simulate

MAX_PINNING_ROUNDS = 8
"""Re-compilations allowed while moving 8-channel liquids to troughs (one liquid each)."""


def multichannel_liquids(sequence: CommandSequence, backend: BackendSpec
                          ) -> tuple[list[tuple[str, int]], set[str]]:
    """Liquids a multi-channel pipette draws: (liquid, step) from non-trough positions, and all.

    Eight tips fit a trough, not a tube.
    """
    misplaced: dict[str, int] = {}
    drawn: set[str] = set()
    for command, channels in zip(sequence.commands, head_channels(sequence), strict=True):
        if channels > 1 and isinstance(command, Aspirate) and isinstance(
                command.source, ReservoirPosition):
            liquid = sequence.reservoirs.get(command.source.position, command.liquid)
            drawn.add(liquid)
            labware, _ = backend.position(command.source.position)
            if not backend.labware[labware].multichannel:
                misplaced.setdefault(liquid, command.step or 0)
    return list(misplaced.items()), drawn


def _user_mapped(protocol: StructuredProtocol) -> set[int]:
    """Positions the protocol itself names (its reservoir map and steps' ``reservoir``)."""
    named = {item.reservoir for item in protocol.reservoirs}
    for step in protocol.instrument:
        position = getattr(step, "reservoir", None)
        if position is not None:
            named.add(position)
    return named


def _pin(protocol: StructuredProtocol, sequence: CommandSequence, backend: BackendSpec,
         liquid: str, step: int, multichannel: set[str], platform_id: str
         ) -> tuple[StructuredProtocol, str]:
    """Give ``liquid`` a trough position in a copy of the protocol's reservoir map.

    A free trough is taken first; otherwise one holding a liquid only single channels
    draw, which the compiler then moves to a tube.
    """
    named = _user_mapped(protocol)
    troughs = [n for n in range(1, len(backend.positions) + 1)
               if backend.labware[backend.position(n)[0]].multichannel and n not in named]
    free = [n for n in troughs if n not in sequence.reservoirs]
    movable = [n for n in troughs if sequence.reservoirs.get(n) not in multichannel]
    choice = (free or movable or [None])[0]
    if choice is None:
        raise CompileError(
            f"step {step + 1}: the 8-channel pipette draws {liquid!r}, but every trough "
            f"position of platform {platform_id} holds a liquid the 8-channel pipette also "
            "draws, and eight tips do not fit a tube: use fewer reagents, or a layout whose "
            "wells of one liquid do not fill whole columns", step=step)
    copy = protocol.model_copy(deep=True)
    copy.reservoirs.append(ReservoirAssignment(reservoir=choice, reagent=liquid))
    labware, well = backend.position(choice)
    place = backend.labware[labware].label or labware
    return copy, (f"{liquid!r} is drawn by the 8-channel pipette, so it goes to position "
                  f"{choice} ({place} {well}) rather than a tube")


def _drawn(sequence: CommandSequence) -> dict[int, float]:
    """µL the run draws from each reservoir position."""
    drawn: dict[int, float] = {}
    for command, channels in zip(sequence.commands, head_channels(sequence), strict=True):
        if isinstance(command, Aspirate) and isinstance(command.source, ReservoirPosition):
            position = command.source.position
            drawn[position] = drawn.get(position, 0.0) + command.volume_ul * max(channels, 1)
    return drawn


def _tubes_for_samples(protocol: StructuredProtocol, layout: PlateLayout,
                       sequence: CommandSequence, backend: BackendSpec
                       ) -> tuple[StructuredProtocol, int]:
    """Move layout liquids that only single channels draw from troughs into tubes.

    A sample of a few hundred µL would lose a trough's dead volume (a millilitre or
    more); a tube loses tens of µL.  Liquids the protocol maps itself stay put.
    """
    _, multichannel = multichannel_liquids(sequence, backend)
    layout_liquids = {item.liquid() for item in layout.wells} - {""}
    named = _user_mapped(protocol)
    mapped = {" ".join(item.reagent.lower().split()) for item in protocol.reservoirs}
    drawn = _drawn(sequence)
    tubes = [n for n in range(1, len(backend.positions) + 1)
             if not backend.labware[backend.position(n)[0]].multichannel
             and n not in sequence.reservoirs and n not in named]
    moves: list[tuple[int, str]] = []
    for position, liquid in sorted(sequence.reservoirs.items()):
        placement = backend.labware[backend.position(position)[0]]
        if (liquid not in layout_liquids or liquid in multichannel or not placement.multichannel
                or " ".join(liquid.lower().split()) in mapped):
            continue
        for tube in tubes:
            spot = backend.labware[backend.position(tube)[0]]
            room = (spot.well_capacity_ul or 0) - spot.dead_volume_ul
            if drawn.get(position, 0.0) <= room:
                moves.append((tube, liquid))
                tubes.remove(tube)
                break
    if not moves:
        return protocol, 0
    copy = protocol.model_copy(deep=True)
    copy.reservoirs.extend(ReservoirAssignment(reservoir=n, reagent=liquid) for n, liquid in moves)
    return copy, len(moves)


def _compile(protocol: StructuredProtocol, layout: PlateLayout, platform: Platform,
             backend: BackendSpec, tip_policy: str, samples: str = "auto",
             whole_columns: bool = True,
             ) -> tuple[StructuredProtocol, CommandSequence, list[str]]:
    notes: list[str] = []
    moved = 0
    for _ in range(MAX_PINNING_ROUNDS):
        # Freed troughs take the next layout liquids on recompiling: repeat until settled.
        sequence = compile_protocol(protocol, layout, platform, tip_policy=tip_policy,  # type: ignore[arg-type]
                                    samples=samples, whole_columns=whole_columns)  # type: ignore[arg-type]
        protocol, count = _tubes_for_samples(protocol, layout, sequence, backend)
        if not count:
            break
        moved += count
    if moved:
        notes.append(f"{moved} layout liquid(s) drawn one well at a time go to tubes, not "
                     "troughs, to save their dead volume")
    for _ in range(MAX_PINNING_ROUNDS):
        sequence = compile_protocol(protocol, layout, platform, tip_policy=tip_policy,  # type: ignore[arg-type]
                                    samples=samples, whole_columns=whole_columns)  # type: ignore[arg-type]
        draws, multichannel = multichannel_liquids(sequence, backend)
        if not draws:
            return protocol, sequence, notes
        liquid, step = draws[0]
        protocol, note = _pin(protocol, sequence, backend, liquid, step, multichannel,
                              platform.id)
        notes.append(note)
    raise CompileError(
        f"platform {platform.id}: could not place every 8-channel liquid in a trough after "
        f"{MAX_PINNING_ROUNDS} tries: give them reservoir positions in the protocol")


def compile_for_robot(protocol: StructuredProtocol, layout: PlateLayout, platform: Platform,
                     backend: BackendSpec, tip_policy: str, samples: str
                     ) -> tuple[StructuredProtocol, CommandSequence, list[str]]:
    """:func:`_compile`, with partial tip pickup where the platform's heads allow it.

    Partial pickups leave part of a rack column unused; when the racks run short for them
    (or plateflow's simulator refuses the result) the run is compiled with whole heads,
    and a note says so.
    """
    partial = any(h.partial_min for h in platform.handlers.liquid_handler.heads)
    if not partial:
        used, sequence, notes = _compile(protocol, layout, platform, backend, tip_policy,
                                         samples)
        return used, sequence, notes
    try:
        used, sequence, notes = _compile(protocol, layout, platform, backend, tip_policy,
                                         samples)
        if simulate(sequence, platform).ok:
            used, sequence, notes = _fewer_refills(protocol, layout, platform, backend,
                                                   tip_policy, samples, (used, sequence, notes))
            return used, sequence, notes + partial_note(sequence, platform, backend)
        why = "plateflow's simulator refuses the partial pickups"
    except CompileError as exc:
        if "tips" not in str(exc):
            raise
        why = f"they would need more tips than the {platform.tips.total} the deck holds"
    used, sequence, notes = _compile(protocol, layout, whole_heads(platform), backend,
                                     tip_policy, samples)
    return used, sequence, notes + [f"no partial tip pickup for the short columns: {why}"]


def _buffer_stops(sequence: CommandSequence, platform: Platform, backend: BackendSpec) -> int:
    """Refills of the wash reservoir and emptyings of the waste the run's volumes need."""
    stops = 0
    wash = platform.reservoir.wash_position
    drawn = _drawn(sequence).get(wash, 0.0) if wash is not None else 0.0
    if drawn:
        placement = backend.labware[backend.position(wash)[0]]  # type: ignore[arg-type]
        usable = (placement.well_capacity_ul or 0.0) - placement.dead_volume_ul
        if usable > 0:
            stops += max(0, math.ceil(drawn / usable - 1e-9) - 1)
    waste = sum(c.volume_ul * max(channels, 1) for c, channels in
                zip(sequence.commands, head_channels(sequence), strict=True)
                if isinstance(c, Dispense) and isinstance(c.dest, SolutionWaste))
    room = backend.labware[backend.waste_location()[0]].well_capacity_ul
    if waste and room:
        stops += max(0, math.ceil(waste / room - 1e-9) - 1)
    return stops


def _fewer_refills(protocol: StructuredProtocol, layout: PlateLayout, platform: Platform,
                   backend: BackendSpec, tip_policy: str, samples: str,
                   compiled: tuple[StructuredProtocol, CommandSequence, list[str]]
                   ) -> tuple[StructuredProtocol, CommandSequence, list[str]]:
    """The compiled run, or the one whose washes keep off the plate's free wells where
    those would cost the user more stops (wash buffer refills, waste emptyings): a sparse
    layout's short columns filled whole can take several times the buffer."""
    sequence = compiled[1]
    if not washed_free_wells(sequence.assumptions):
        return compiled
    used, plain, notes = _compile(protocol, layout, platform, backend, tip_policy, samples,
                                  whole_columns=False)
    more = _buffer_stops(sequence, platform, backend) - _buffer_stops(plain, platform, backend)
    if more <= 0 or not simulate(plain, platform).ok:
        return compiled
    return used, plain, notes + [
        f"short columns are washed without the plate's free wells: filling them whole "
        f"would need {more} more stop(s) to refill the wash buffer or empty the waste"]
