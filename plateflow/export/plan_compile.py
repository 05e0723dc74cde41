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
from plateflow.compile.reservoirs import liquid_key
from plateflow.compile.wash_columns import washed_free_wells
from plateflow.errors import CompileError
from plateflow.export.heads import head_channels, partial_note, whole_heads
from plateflow.export.plan_channels import (
    chosen_positions,
    regrouped,
    side_by_side,
    trough_chains,
    trough_positions,
)
from plateflow.export.plan_tubes import (
    drawn_by_position,
    multichannel_liquids,
    tubes_for_samples,
    user_mapped,
)
from plateflow.model.backend import BackendSpec
from plateflow.model.commands import (
    Assumption,
    CommandSequence,
    Dispense,
    SolutionWaste,
)
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import Platform
from plateflow.model.protocol import ReservoirAssignment, StructuredProtocol
from plateflow.simulate import simulate

MAX_PINNING_ROUNDS = 8
"""Re-compilations allowed while moving 8-channel liquids to troughs (one liquid each)."""


def _pin(protocol: StructuredProtocol, sequence: CommandSequence, backend: BackendSpec,
         liquid: str, step: int, multichannel: set[str], platform_id: str
         ) -> tuple[StructuredProtocol, str]:
    """Give ``liquid`` a trough position in a copy of the protocol's reservoir map.

    A free trough is taken first, then a reagent's extra channel; otherwise one holding a
    liquid only single channels draw, which the compiler then moves to a tube.
    """
    named = user_mapped(protocol)
    troughs = [n for n in range(1, len(backend.positions) + 1)
               if backend.labware[backend.position(n)[0]].multichannel and n not in named]
    free = [n for n in troughs if n not in sequence.reservoirs]
    # A reagent's second or third channel (compile/channels.py) gives way: it spares a
    # refill, but an 8-channel liquid has no other place than a trough.
    firsts: dict[str, int] = {}
    for n, held in sorted(sequence.reservoirs.items()):
        firsts.setdefault(held, n)
    spares = [n for n in troughs if n in sequence.reservoirs
              and firsts[sequence.reservoirs[n]] != n]
    movable = [n for n in troughs if sequence.reservoirs.get(n) not in multichannel]
    choice = (free or spares or movable or [None])[0]
    if choice is None:
        # A dose series down whole columns (11 points of a compound on a 384-well plate) is
        # no reagent list to shorten: a person would draw it by column from a source plate.
        raise CompileError(
            f"step {step + 1}: the 8-channel pipette draws {liquid!r}, but every trough "
            f"position of platform {platform_id} holds a liquid the 8-channel pipette also "
            f"draws ({len(multichannel)} such liquids for {len(troughs)} troughs), and eight "
            "tips do not fit a tube: liquids laid out in whole columns (a dose series, one "
            "concentration per column) are drawn column by column from a source plate (a 96- "
            "or 384-well compound plate), which this export does not load, so put them into "
            "the plate by hand before the run and state what its wells hold at the start, use "
            "a layout whose wells of one liquid do not fill whole columns, or use fewer "
            "reagents", step=step)
    copy = protocol.model_copy(deep=True)
    copy.reservoirs.append(ReservoirAssignment(reservoir=choice, reagent=liquid))
    labware, well = backend.position(choice)
    place = backend.labware[labware].label or labware
    return copy, (f"{liquid!r} is drawn by the 8-channel pipette, so it goes to position "
                  f"{choice} ({place} {well}) rather than a tube")


def _compile(protocol: StructuredProtocol, layout: PlateLayout, platform: Platform,
             backend: BackendSpec, tip_policy: str, samples: str = "auto",
             whole_columns: bool = True,
             ) -> tuple[StructuredProtocol, CommandSequence, list[str]]:
    notes: list[str] = []
    moved = 0
    named = chosen_positions(protocol)  # (before this run's tube and trough pins)
    mapping = {liquid_key(item.reagent): item.reservoir for item in protocol.reservoirs}
    for _ in range(MAX_PINNING_ROUNDS):
        # Freed troughs take the next layout liquids on recompiling: repeat until settled.
        sequence = compile_protocol(protocol, layout, platform, tip_policy=tip_policy,  # type: ignore[arg-type]
                                    samples=samples, whole_columns=whole_columns)  # type: ignore[arg-type]
        protocol, changed, count = tubes_for_samples(protocol, layout, sequence, backend)
        if not changed:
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
            return _regroup(protocol, sequence, layout, platform, backend, (named, mapping),
                            (tip_policy, samples, whole_columns)) + (notes,)
        liquid, step = draws[0]
        protocol, note = _pin(protocol, sequence, backend, liquid, step, multichannel,
                              platform.id)
        notes.append(note)
    raise CompileError(
        f"platform {platform.id}: could not place every 8-channel liquid in a trough after "
        f"{MAX_PINNING_ROUNDS} tries: give them reservoir positions in the protocol")


def _regroup(protocol: StructuredProtocol, sequence: CommandSequence, layout: PlateLayout,
             platform: Platform, backend: BackendSpec,
             user: tuple[set[int], dict[str, int]], options: tuple[str, str, bool],
             ) -> tuple[StructuredProtocol, CommandSequence]:
    """The plan with each reagent's channels side by side (:mod:`plateflow.export.
    plan_channels`) where a recompilation with those troughs pinned gives it, else as is."""
    wash = platform.reservoir.wash_position
    named, mapping = user  # positions the text chose; the structured protocol's mapping
    pinned = regrouped(protocol, sequence, backend, wash, named)
    if pinned is None:
        return protocol, sequence
    tip_policy, samples, whole_columns = options
    try:
        again = compile_protocol(pinned, layout, platform, tip_policy=tip_policy,  # type: ignore[arg-type]
                                 samples=samples, whole_columns=whole_columns)  # type: ignore[arg-type]
    except CompileError:
        return protocol, sequence
    troughs = trough_positions(backend, wash)
    kept = sorted(map(len, trough_chains(sequence, troughs).values()))
    chains = trough_chains(again, troughs)
    if multichannel_liquids(again, backend)[0] or not side_by_side(chains, troughs) \
            or sorted(map(len, chains.values())) != kept:
        return protocol, sequence
    _say_moved(mapping, pinned, again)
    return pinned, again


def _say_moved(old: dict[str, int], after: StructuredProtocol,
               sequence: CommandSequence) -> None:
    """One assumption per reagent whose first position is not the one the structured
    protocol's mapping gives it (structured.txt numbers reagents in order of first use)."""
    for item in after.reservoirs:
        key = liquid_key(item.reagent)
        if key not in old or old[key] == item.reservoir:
            continue
        step = next((i for i, s in enumerate(after.instrument)
                     if liquid_key(getattr(s, "reagent", "") or "") == key), None)
        if step is None:
            continue
        sequence.assumptions.append(Assumption(
            step=step, parameter="reservoir", value=item.reservoir, source="platform limit",
            message=f"step {step + 1} {after.instrument[step].op}: {item.reagent} stands at "
                    f"position {item.reservoir} on this robot, not {old[key]} as the "
                    "reagent-reservoir mapping numbers it, so that each reagent's channels "
                    "are side by side"))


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
    drawn = drawn_by_position(sequence).get(wash, 0.0) if wash is not None else 0.0
    if drawn:
        placement = backend.labware[backend.position(wash)[0]]  # type: ignore[arg-type]
        usable = (placement.well_capacity_ul or 0.0) - placement.dead_volume_ul
        if usable > 0:
            stops += max(0, math.ceil(drawn / usable - 1e-9) - 1)
    waste = sum(c.volume_ul * max(channels, 1) for c, channels in
                zip(sequence.commands, head_channels(sequence), strict=True)
                if isinstance(c, Dispense) and isinstance(c.dest, SolutionWaste))
    spot = backend.labware[backend.waste_location()[0]]
    room = spot.fill_limit_ul or spot.well_capacity_ul  # emptied before it is brim-full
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
