"""The compiler's driver: one pass over the instrument steps, tier by tier."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Literal

from pydantic import ValidationError

from plateflow.compile import (
    barrier,
    care,
    channels,
    environment,
    hand,
    liquid,
    removal,
    start,
    tips,
    wash,
    wash_handoff,
)
from plateflow.compile.context import CompileContext
from plateflow.compile.reservoirs import allocate
from plateflow.errors import CompileError, problem_message
from plateflow.gcpause import gc_paused
from plateflow.model.commands import CommandSequence
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import Platform
from plateflow.model.protocol import StructuredProtocol

TipPolicy = Literal["per-liquid", "per-well", "reuse"]
TIP_POLICIES: tuple[str, ...] = ("per-liquid", "per-well", "reuse")

SampleMode = Literal["robot", "manual", "auto"]
SAMPLE_MODES: tuple[str, ...] = ("auto", "robot", "manual")

WASH_POLICIES: tuple[str, ...] = ("hygienic", "seed")


def compile_protocol(
    protocol: StructuredProtocol,
    layout: PlateLayout,
    platform: Platform,
    *,
    tip_policy: TipPolicy = "per-liquid",
    samples: SampleMode = "auto",
    wash_policy: str | None = None,
    whole_columns: bool = True,
) -> CommandSequence:
    """Compile a structured protocol into the platform's command sequence.

    Every command carries ``step`` (0-based index into ``protocol.instrument``) and
    ``rule`` (e.g. ``"2.3 wash"``).  ``tip_policy`` is ``"per-liquid"`` (one set of
    tips per head per liquid per step, as the paper's Fig. 5), ``"per-well"``
    (fresh tips for every group) or ``"reuse"`` (keep tips across steps for the
    same liquid while they only touched empty wells).

    ``wash_policy`` (default: the platform's ``wash_policy``) is ``"hygienic"``: each wash
    cycle fills every target well from above with tips that stay clean, then empties them
    with separate tips (both parked in the rack between cycles); or ``"seed"``: the paper's
    Fig. 5, every head block runs all its cycles with one tip set, which the simulator
    lists as tip hygiene warnings.  ``whole_columns=False`` keeps a hygienic wash off the
    plate's free wells (:mod:`plateflow.compile.wash_columns`).

    Handling values the protocol leaves out (wash volume, shake speed and time, the
    temperature and lid of an incubation) come from ``platform.defaults`` and are listed
    in ``sequence.assumptions``.  Assay chemistry is never defaulted.  A stated range the
    platform cannot run at its resolved value runs at the closest value inside both the
    range and the module's limits; on the default layout (the user gave none) a step
    aimed at standards, blanks or controls applies to every well; where the shaker is
    not heated, a heated, shaken incubation is done on the heating plate without shaking.
    Each of these is an assumption too.

    ``samples`` says who dispenses the layout's liquids (blanks, calibrant levels,
    samples, controls: ``DispenseStep.from_layout``): ``"robot"`` draws each from its own
    reservoir position; ``"manual"`` leaves them to the user (a PAUSE where the step is,
    the first one as the plate's starting state in ``preloaded``); ``"auto"`` (default)
    is ``"robot"`` when every liquid fits the reservoir grid, else ``"manual"``.

    Raises :class:`~plateflow.errors.CompileError` (with ``step``) for a step the
    platform cannot do: a missing dispense volume, incubation time or read wavelength,
    a value outside a module's limits, an overfilled well, more liquids than reservoir
    positions, too few tips.
    """
    if tip_policy not in TIP_POLICIES:
        raise CompileError(
            f"unknown tip policy {tip_policy!r}: use one of {', '.join(TIP_POLICIES)}")
    wash_policy = wash_policy or platform.wash_policy
    if wash_policy not in WASH_POLICIES:
        raise CompileError(
            f"unknown wash policy {wash_policy!r}: use one of {', '.join(WASH_POLICIES)}")
    if samples not in SAMPLE_MODES:
        raise CompileError(
            f"unknown samples mode {samples!r}: use one of {', '.join(SAMPLE_MODES)}")
    size = layout.plate.size
    if size not in platform.plates:
        raise CompileError(
            f"platform {platform.id} has no {size}-well plate geometry "
            f"(it knows {', '.join(str(s) for s in sorted(platform.plates))}-well plates)")
    if not protocol.instrument:
        raise CompileError("the protocol has no INSTRUMENT steps: there is nothing to compile")
    layout, barrier_notes = barrier.set_aside(protocol, layout)  # a moat is no assay well
    ctx = CompileContext(protocol=protocol, layout=layout, platform=platform,
                         tip_policy=tip_policy, samples=samples, wash_policy=wash_policy,
                         whole_columns=whole_columns)
    with gc_paused():
        for index, note in barrier_notes.items():
            ctx.step = index
            ctx.assume("target", "barrier", "", note, source=barrier.BARRIER_SOURCE)
        allocate(ctx)
        start.seed_plate(ctx)  # what a person put on the plate before the run
        ctx.care = care.reagent_care(protocol)
        loads = care.load_points(protocol, ctx.care)
        paired = -1  # an addition already compiled with the removal before it
        for index, step in enumerate(protocol.instrument):
            if index == paired:
                continue
            ctx.step = index
            together = removal.interleaves(ctx, index)  # cells must not dry in between
            if together:
                ctx.interleaved.add(index)
            handed = not together and wash_handoff.hands_over(ctx, index)  # nor washed wells
            for at in (index, index + 1) if together or handed else (index,):
                for later in loads.get(at, ()):  # a reagent kept cold or dark, loaded now
                    care.load_before(ctx, protocol.instrument[later], for_step=later)
            if together:
                removal.interleave(ctx, index)
                paired = index + 1
            elif handed:
                wash_handoff.hand_over(ctx, index)
                paired = index + 1
            else:
                _TIERS[step.op](ctx, step)
        ctx.step = len(protocol.instrument) - 1
        tips.flush(ctx)
        channels.finish(ctx)  # a reagent spread over channels: the unused ones go, a note
    try:
        sequence = CommandSequence.model_validate({
            "platform": platform.id,
            "plate_size": size,
            "commands": [],
            "reservoirs": dict(sorted(ctx.reservoirs.items())),
            "wells": layout.used_wells(),
            "preloaded": dict(ctx.preloaded),
            "preloaded_liquids": dict(ctx.preloaded_liquids),
            "over_cells": sorted(ctx.over_cells, key=layout.plate.order().__getitem__),
            "assumptions": ctx.assumptions,
            "wash_policy": wash_policy,
            "late_loads": dict(sorted(ctx.late_loads.items())),
        })
    except ValidationError as exc:  # a compiler bug, not a user error: say so plainly
        problem = exc.errors()[0]
        raise CompileError(
            "the compiler produced an invalid sequence (a plateflow bug, please report it): "
            f"{'.'.join(str(p) for p in problem['loc'])}: {problem_message(problem)}") from None
    # The commands are model instances already (validated as built, or built trusted by
    # ctx.emit): validating the list again would only re-check each one's type, which
    # costs a Python-level isinstance per command.
    sequence.commands = ctx.commands
    return sequence


_TIERS: dict[str, Callable[[CompileContext, Any], None]] = {
    "dispense": liquid.dispense,
    "remove": removal.remove,
    "wash": wash.wash,
    "transfer": liquid.transfer,
    "incubate": environment.incubate,
    "shake": environment.shake,
    "read": environment.read,
    "lid": environment.lid,
    "hand": hand.hand,
}
"""Which tier handles each instrument operation."""
