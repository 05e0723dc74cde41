"""Room on a robot's deck for more standards and samples than its own tubes hold.

The platform file's deck has two 24-tube racks (47 positions after the troughs).  A full
plate of standards and samples in duplicate needs more, and a trough would lose a
millilitre of each.  The slots a run leaves free (``backend.spare_slots``: no plate, no
module the run uses, no partial pickup's idle nozzles over them) take further sources
(``backend.spare_sources``): tube racks while the overflow fits them, else the kind with
the most wells (a 96-well source plate).  Their positions follow the deck's own, so the
compiler fills them in loading order after racks A and B.

The plan records what it added (``CommandSequence.spare_labware``, ``"kind@slot"``), so a
stored plan is lowered onto the deck it was made for (:func:`with_spares`).
"""

from __future__ import annotations

from plateflow.compile import compile_protocol
from plateflow.errors import PlateflowError, PlatformError
from plateflow.model.backend import BackendSpec, LabwarePlacement, SpareSource
from plateflow.model.commands import (
    CommandSequence,
    Put,
    SelectChannels,
    ShakeOn,
    TempPlateOn,
    Trans,
)
from plateflow.model.layout import PlateLayout, WellRole
from plateflow.model.platform import Platform
from plateflow.model.protocol import DispenseStep, StructuredProtocol, WashStep

__all__ = ["choose", "free_spare_slots", "occupied_slots", "plan_spares", "sample_shortage",
           "with_spares"]

_LETTERS = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"


def with_spares(platform: Platform, spares: list[str]) -> Platform:
    """``platform`` with the spare sources ``spares`` ("kind@slot") on its deck, their
    wells numbered after its own positions.  Returns ``platform`` itself for none."""
    backend = platform.backend
    if not spares or backend is None:
        return platform
    labware = dict(backend.labware)
    positions = list(backend.positions)
    for spare in spares:
        kind, _, slot = spare.partition("@")
        source = backend.spare_sources.get(kind)
        if source is None or not slot:
            raise PlatformError(
                f"the plan puts a spare source {spare!r} on platform {platform.id}, whose "
                f"backend.spare_sources has {', '.join(backend.spare_sources) or 'none'}: "
                "translate the protocol again for this platform file")
        key = f"{kind}_{slot.lower()}"
        labware[key] = LabwarePlacement(
            load_name=source.load_name, location=slot, label=_label(source, labware),
            well_capacity_ul=source.well_capacity_ul, dead_volume_ul=source.dead_volume_ul)
        positions += [f"{key}/{well}" for well in source.wells()]
    grid = platform.reservoir
    reservoir = grid.model_copy(update={"columns": grid.columns + len(positions)
                                        - len(backend.positions)})
    extended = backend.model_copy(update={"labware": labware, "positions": positions})
    return platform.model_copy(update={"backend": extended, "reservoir": reservoir})


def _label(source: SpareSource, labware: dict[str, LabwarePlacement]) -> str:
    """``tube rack C`` after racks A and B; ``source plate`` for the first of its kind,
    ``source plate B`` for the next."""
    same = [lw for lw in labware.values() if lw.label.startswith(source.label)]
    return f"{source.label} {_LETTERS[len(same)]}" if same else source.label


def sample_shortage(protocol: StructuredProtocol, layout: PlateLayout, backend: BackendSpec,
                    samples: str) -> int:
    """How many of the layout's liquids find no tube on the deck as it is (0: all fit).

    Reagents take the troughs; those the troughs cannot hold take tubes too.
    """
    if samples == "manual" or not any(isinstance(s, DispenseStep) and s.from_layout
                                      for s in protocol.instrument):
        return 0
    liquids = {item.liquid() for item in layout.wells if item.role is not WellRole.EMPTY}
    reagents = {" ".join(s.reagent.lower().split()) for s in protocol.instrument
                if isinstance(s, DispenseStep) and not s.from_layout}
    washes = any(isinstance(s, WashStep) for s in protocol.instrument)
    kinds = [backend.labware[backend.position(n)[0]].multichannel
             for n in range(1, len(backend.positions) + 1)]
    troughs = sum(kinds) - (1 if washes else 0)
    tubes = len(kinds) - sum(kinds)
    return max(0, len(liquids) + max(0, len(reagents) - troughs) - tubes)


def occupied_slots(sequence: CommandSequence, platform: Platform) -> set[str]:
    """Deck locations the run uses beyond labware and tips: where the plate stands or
    goes, and the modules it heats or shakes with."""
    backend = platform.backend
    assert backend is not None

    def location(slot: str) -> str | None:
        target = backend.slots.get(slot, "")
        if target.startswith("module:"):
            module = backend.modules.get(target[len("module:"):])
            return module.location if module is not None else None
        return target if target and target != "offdeck" else None

    used = {location(platform.home.slot)}
    for command in sequence.commands:
        if isinstance(command, Trans | Put):
            used.add(location(command.dest.slot))
        elif isinstance(command, TempPlateOn) and "heating_plate" in backend.modules:
            used.add(backend.modules["heating_plate"].location)  # conservative: any heating
        elif isinstance(command, ShakeOn) and "shaker" in backend.modules:
            used.add(backend.modules["shaker"].location)
    return {slot for slot in used if slot is not None}


def _partial(sequence: CommandSequence, platform: Platform) -> bool:
    wide = platform.handlers.liquid_handler.widest_head().channels
    return any(isinstance(c, SelectChannels) and 1 < c.channels < wide
               for c in sequence.commands)


def free_spare_slots(sequence: CommandSequence, platform: Platform) -> list[str]:
    """The spare slots this run leaves free, in the platform file's order."""
    backend = platform.backend
    assert backend is not None
    taken = occupied_slots(sequence, platform) | {lw.location for lw in backend.labware.values()}
    taken |= set(backend.tip_locations) | {backend.trash}
    taken |= {lid.location for lid in backend.lids.values()}
    partial = _partial(sequence, platform)
    return [slot for slot in backend.spare_slots if slot not in taken
            and not (partial and slot in backend.spare_slots_partial)]


def choose(shortage: int, slots: list[str], sources: dict[str, SpareSource]) -> list[str]:
    """``kind@slot`` for each slot a spare source goes to: the first kind while the rest of
    the overflow fits the slots left in it, else the kind with the most wells.  As many as
    there are slots when even that is short (the compiler then says what does not fit)."""
    if shortage <= 0 or not sources:
        return []
    kinds = list(sources.items())
    first, first_source = kinds[0]
    big, big_source = max(kinds, key=lambda kv: kv[1].rows * kv[1].columns)
    chosen: list[str] = []
    left = shortage
    for index, slot in enumerate(slots):
        if left <= 0:
            break
        per = first_source.rows * first_source.columns
        if left <= per * (len(slots) - index):
            chosen.append(f"{first}@{slot}")
            left -= per
        else:
            chosen.append(f"{big}@{slot}")
            left -= big_source.rows * big_source.columns
    return chosen


def plan_spares(protocol: StructuredProtocol, layout: PlateLayout, platform: Platform,
                tip_policy: str, samples: str) -> list[str]:
    """The spare sources a run needs on ``platform``'s deck (none when its tubes hold the
    layout's liquids).  A first compile on the deck as it is says which slots the run
    leaves free."""
    backend = platform.backend
    if backend is None or not backend.spare_slots:
        return []
    shortage = sample_shortage(protocol, layout, backend, samples)
    if shortage <= 0:
        return []
    try:
        probe = compile_protocol(protocol, layout, platform, tip_policy=tip_policy,  # type: ignore[arg-type]
                                 samples=samples)  # type: ignore[arg-type]
    except PlateflowError:
        return []  # the compile proper says what is wrong, naming its step
    return choose(shortage, free_spare_slots(probe, platform), backend.spare_sources)
