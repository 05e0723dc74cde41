"""Where a robot plan's liquids stand: troughs for what eight tips draw, tubes for samples.

The compiler numbers reservoir positions without knowing which are troughs and which are
tubes on a robot's deck; the backend's labware says so.  These functions move the layout's
standards and samples that only single channels draw into tubes (a trough would lose a
millilitre of each), in the order a person loads them: calibrants from the highest
concentration down, then blanks, samples and controls (``compile.reservoirs.loading_order``).
"""

from __future__ import annotations

from plateflow.compile.reservoirs import liquid_key, loading_order
from plateflow.export.heads import head_channels
from plateflow.model.backend import BackendSpec
from plateflow.model.commands import Aspirate, CommandSequence, ReservoirPosition
from plateflow.model.layout import PlateLayout
from plateflow.model.protocol import ReservoirAssignment, StructuredProtocol

__all__ = ["drawn_by_position", "multichannel_liquids", "tubes_for_samples", "user_mapped"]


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


def user_mapped(protocol: StructuredProtocol) -> set[int]:
    """Positions the protocol itself names (its reservoir map and steps' ``reservoir``)."""
    named = {item.reservoir for item in protocol.reservoirs}
    for step in protocol.instrument:
        position = getattr(step, "reservoir", None)
        if position is not None:
            named.add(position)
    return named


def drawn_by_position(sequence: CommandSequence) -> dict[int, float]:
    """µL the run draws from each reservoir position."""
    drawn: dict[int, float] = {}
    for command, channels in zip(sequence.commands, head_channels(sequence), strict=True):
        if isinstance(command, Aspirate) and isinstance(command.source, ReservoirPosition):
            position = command.source.position
            drawn[position] = drawn.get(position, 0.0) + command.volume_ul * max(channels, 1)
    return drawn


def tubes_for_samples(protocol: StructuredProtocol, layout: PlateLayout,
                      sequence: CommandSequence, backend: BackendSpec
                      ) -> tuple[StructuredProtocol, bool, int]:
    """Put the layout liquids that only single channels draw into tubes, in loading order.

    Returns the protocol with those positions pinned in its reservoir map (recompile it),
    whether anything changed, and how many liquids came out of troughs.  A liquid too
    large for a tube keeps its trough; liquids the protocol maps itself stay put.
    """
    _, multichannel = multichannel_liquids(sequence, backend)
    order = loading_order(layout)
    rank = {name: index for index, name in enumerate(order)}
    mapped = {liquid_key(item.reagent) for item in protocol.reservoirs}
    named = user_mapped(protocol)
    drawn = drawn_by_position(sequence)

    def trough(position: int) -> bool:
        return backend.labware[backend.position(position)[0]].multichannel

    def room(position: int) -> float:
        spot = backend.labware[backend.position(position)[0]]
        return (spot.well_capacity_ul or 0) - spot.dead_volume_ul

    movable = {position: liquid for position, liquid in sequence.reservoirs.items()
               if liquid in rank and liquid not in multichannel
               and liquid_key(liquid) not in mapped}
    tubes = [n for n in range(1, len(backend.positions) + 1)
             if not trough(n) and n not in named
             and (n not in sequence.reservoirs or n in movable)]
    placed: list[tuple[int, str]] = []
    from_troughs = 0
    for position, liquid in sorted(movable.items(), key=lambda item: rank[item[1]]):
        tube = next((n for n in tubes if drawn.get(position, 0.0) <= room(n)), None)
        if tube is None:
            if not trough(position):
                return protocol, False, 0  # a tube liquid with no tube left: leave all as is
            continue  # too much for a tube: it keeps its trough
        tubes.remove(tube)
        placed.append((tube, liquid))
        from_troughs += trough(position)
    if all(sequence.reservoirs.get(tube) == liquid for tube, liquid in placed):
        return protocol, False, 0
    copy = protocol.model_copy(deep=True)
    copy.reservoirs.extend(ReservoirAssignment(reservoir=n, reagent=liquid)
                           for n, liquid in placed)
    return copy, True, from_troughs
