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

from plateflow.model.platform import Platform
from plateflow.model.protocol import IncubateStep, ShakeStep, StructuredProtocol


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
    shaker = platform.modules.shaker.slot
    if (not platform.walk_away.plate_on_shaker or platform.home == shaker
            or not platform.require_slot(shaker).pipettable or not shaken(protocol)):
        return platform
    transporter = platform.handlers.plate_transporter
    exchange = [shaker if ref.deck == shaker.deck else ref for ref in transporter.exchange]
    handlers = platform.handlers.model_copy(update={
        "plate_transporter": transporter.model_copy(update={"exchange": exchange})})
    return platform.model_copy(update={"home": shaker, "handlers": handlers})
