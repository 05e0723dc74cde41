"""A reagent's reservoir channels side by side (the robot plan's trough order).

A reagent larger than one 15 mL column gets a second one (:mod:`plateflow.compile.channels`),
but on a robot the troughs are handed out one liquid at a time while the 8-channel liquids
are pinned to them (:mod:`plateflow.export.plan_compile`), so the second column is the
first one free after every other reagent took its own: a conjugate in A2 and A5, a
substrate in A3 and A6.  The user then pours one liquid into two columns apart, with
another liquid between them, and a slip fills the wrong one.  Here the troughs are
renumbered once the plan has settled: the liquids in troughs keep their order (of their
first channel), each takes as many neighbouring troughs as it had channels, and the run
is compiled again with those first positions pinned; the new plan is kept only if every
reagent's channels then stand side by side and nothing else changed for the worse.
"""

from __future__ import annotations

from plateflow.compile.channel_spacing import default_map
from plateflow.compile.reservoirs import liquid_key
from plateflow.export.plan_tubes import user_mapped
from plateflow.model.backend import BackendSpec
from plateflow.model.commands import CommandSequence
from plateflow.model.protocol import ReservoirAssignment, StructuredProtocol


def trough_positions(backend: BackendSpec, wash: int) -> list[int]:
    """Positions a multichannel head can draw from (troughs), the wash position left out."""
    return [n for n in range(1, len(backend.positions) + 1)
            if n != wash and backend.labware[backend.position(n)[0]].multichannel]


def trough_chains(sequence: CommandSequence, troughs: list[int]) -> dict[str, list[int]]:
    """Liquid -> the troughs it stands in, in trough order, liquids by their first trough."""
    chains: dict[str, list[int]] = {}
    for n in troughs:
        liquid = sequence.reservoirs.get(n)
        if liquid is not None:
            chains.setdefault(liquid, []).append(n)
    return chains


def side_by_side(chains: dict[str, list[int]], troughs: list[int]) -> bool:
    """Whether every liquid's troughs are neighbours in ``troughs`` (no gap, no other
    liquid between them)."""
    index = {n: i for i, n in enumerate(troughs)}
    return all(index[b] - index[a] == 1 for chain in chains.values()
               for a, b in zip(chain, chain[1:], strict=False))


def regrouped(protocol: StructuredProtocol, sequence: CommandSequence, backend: BackendSpec,
              wash: int, named: set[int]) -> StructuredProtocol | None:
    """``protocol`` with reservoir map entries that give each trough liquid a block of
    neighbouring troughs (in the order of their first trough), or None when the channels
    already stand side by side or a position the user named stands in the way."""
    troughs = trough_positions(backend, wash)
    chains = trough_chains(sequence, troughs)
    if side_by_side(chains, troughs):
        return None
    if any(n in named for chain in chains.values() for n in chain):
        return None  # the user placed a liquid there: keep the user's deck
    start = troughs.index(min(n for chain in chains.values() for n in chain))
    firsts: dict[str, int] = {}
    for liquid, chain in chains.items():
        if start + len(chain) > len(troughs):
            return None
        firsts[liquid] = troughs[start]
        start += len(chain)
    moved = {liquid for liquid, first in firsts.items() if chains[liquid][0] != first}
    if not moved and all(len(c) == 1 for c in chains.values()):
        return None
    new = {liquid_key(liquid): first for liquid, first in firsts.items()}
    copy = protocol.model_copy(deep=True)
    roles = {liquid_key(item.reagent): item.role for item in copy.reservoirs}
    copy.reservoirs = [item for item in copy.reservoirs if liquid_key(item.reagent) not in new]
    copy.reservoirs += [ReservoirAssignment(reservoir=first, reagent=liquid,
                                            role=roles.get(liquid_key(liquid), "reagent"))
                        for liquid, first in firsts.items()]
    for step in copy.instrument:  # the steps that name a moved liquid's position follow it
        key = liquid_key(getattr(step, "reagent", "") or "")
        if getattr(step, "reservoir", None) is not None and key in new:
            step.reservoir = new[key]  # type: ignore[union-attr]
    return copy


def chosen_positions(protocol: StructuredProtocol) -> set[int]:
    """Positions the protocol's text chose: none when its reservoir map is the parser's
    default (:func:`plateflow.compile.channel_spacing.default_map`), which says nothing
    about where the user wants a liquid; else every named one."""
    return set() if default_map(protocol) else user_mapped(protocol)
