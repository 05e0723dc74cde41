"""Where the plate lives for a run: its home slot, chosen before compiling.

A robot without a gripper (the OT-2) moves every plate by hand, so a shaken incubation
on its heater-shaker costs two user interventions (onto the module and back) unless the
plate stays on the module for the whole run.  Opentrons' heater-shaker allows pipetting
into its plate when the labware latch is closed and it is not shaking, so a platform
whose ``walk_away.plate_on_shaker`` is set and whose shaker slot is pipettable gets that
slot as the plate's home (and as the deck's exchange slot, where the user picks the
plate up for a bench read) for runs with a shaken incubation.  Runs without shaking keep
the platform's own home.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from plateflow.model.commands import CommandSequence, Put, ShakeOn, Trans
from plateflow.model.platform import Platform
from plateflow.model.protocol import IncubateStep, ShakeStep, StructuredProtocol

if TYPE_CHECKING:
    from plateflow.compile.context import CompileContext


def shaken(protocol: StructuredProtocol) -> bool:
    """Whether any step shakes the plate (a shake step or a shaken incubation).

    An incubation in a CO2 incubator leaves the deck whatever it says about shaking.
    """
    for step in protocol.instrument:
        if isinstance(step, ShakeStep):
            return True
        if (isinstance(step, IncubateStep) and step.shake_rpm is not None
                and not step.atmosphere):
            return True
    return False


def plate_home(protocol: StructuredProtocol, platform: Platform) -> Platform:
    """``platform`` with the plate's home on the shaker when the run shakes and it may.

    Returns ``platform`` itself when nothing changes (the compiler, simulator and every
    export then see one and the same platform).
    """
    if not _may_live_on_shaker(platform) or not shaken(protocol):
        return platform
    return _on_shaker(platform)


def home_of(sequence: CommandSequence, platform: Platform) -> Platform:
    """``platform`` with the home ``sequence`` was compiled for (no protocol at hand).

    A sequence that starts the shaker before any move onto it was compiled with the plate
    living on the shaker (:func:`plate_home`); any other keeps the platform's home.
    """
    if not _may_live_on_shaker(platform):
        return platform
    shaker = platform.modules.shaker.slot
    for command in sequence.commands:
        if isinstance(command, Trans | Put) and command.dest == shaker:
            return platform
        if isinstance(command, ShakeOn):
            return _on_shaker(platform)
    return platform


def _may_live_on_shaker(platform: Platform) -> bool:
    shaker = platform.modules.shaker.slot
    return (platform.walk_away.plate_on_shaker and platform.home != shaker
            and platform.require_slot(shaker).pipettable)


def _on_shaker(platform: Platform) -> Platform:
    shaker = platform.modules.shaker.slot
    transporter = platform.handlers.plate_transporter
    exchange = [shaker if ref.deck == shaker.deck else ref for ref in transporter.exchange]
    handlers = platform.handlers.model_copy(update={
        "plate_transporter": transporter.model_copy(update={"exchange": exchange})})
    return platform.model_copy(update={"home": shaker, "handlers": handlers})


def note_home(ctx: CompileContext) -> None:
    """Say once, at the first shaken step, that the plate lives on the shaker for the run.

    The user must put the plate there before the run (the script's deck map says so), and
    whoever reads the command listing sees why no move comes before the shaking.
    """
    platform = ctx.platform
    shaker = platform.modules.shaker.slot
    if platform.home != shaker or not platform.walk_away.plate_on_shaker:
        return
    if any(a.parameter == "plate_home" for a in ctx.assumptions):
        return
    fixture = platform.require_slot(shaker).fixture or shaker.slot
    ctx.assume("plate_home", shaker.slot, "",
               f"the plate stays on the {fixture} from the start to the end of the run and is "
               "pipetted there (latched, not shaking): no move by hand onto it and back "
               "(platform walk-away setting)")


def heats_in_place(ctx: CompileContext, celsius: float) -> bool:
    """Whether an unshaken incubation at ``celsius`` runs on the shaker the plate lives on.

    A heated shaker holds a temperature without shaking; when the plate lives on it
    (:func:`plate_home`) and the temperature is within its range, moving the plate to the
    temperature module and back would be two moves by hand for nothing.  Recorded as an
    assumption, since the listing's TEMPPLATE_ON then heats the plate where it stands.
    """
    if not can_heat_in_place(ctx, celsius):
        return False
    shaker = ctx.platform.modules.shaker.slot
    fixture = ctx.platform.require_slot(shaker).fixture or shaker.slot
    ctx.assume("temperature_c", celsius, "°C",
               f"{celsius:g} °C on the {fixture} the plate stands on, heated without shaking "
               "(no move to the temperature module and back)")
    return True


def can_heat_in_place(ctx: CompileContext, celsius: float) -> bool:
    """:func:`heats_in_place` without its assumption line (a look only)."""
    platform = ctx.platform
    modules = platform.modules
    shaker = modules.shaker.slot
    span = modules.shaker.temperature_range(modules.heating_plate)
    return not (span is None or ctx.plate_at != shaker or platform.home != shaker
                or not platform.walk_away.plate_on_shaker
                or not span[0] - 1e-9 <= celsius <= span[1] + 1e-9)
