"""Replaying an exported PyLabRobot script with PyLabRobot's own trackers.

:func:`replay` runs the written script in a fenced child process
(:mod:`plateflow.export.sandbox`) on the simulating backend with PyLabRobot's tip and
volume tracking on, so PyLabRobot itself refuses a missing tip, a second tip, an
overfilled well or tip, or aspirating more than a well holds.  The ledger is rebuilt
from its volume trackers: every change of a well's or a tip's volume, in order, paired
into aspirate (well down, tip up) and dispense (well up, tip down).
"""

from __future__ import annotations

import asyncio
import importlib.util
from collections.abc import Callable
from typing import Any

from plateflow.errors import PlatformError, SimulationError
from plateflow.export import sandbox
from plateflow.export.actions import PLATE
from plateflow.export.ledger import LedgerFold, Place
from plateflow.export.plan import Plan
from plateflow.simulate import WellLedger

CHANNELS = 8
"""Channels of the simulated liquid handler (the scripts' ``CHANNELS``)."""


class _Tap:
    """Records every change of a tracked volume, in the order PyLabRobot makes them."""

    def __init__(self) -> None:
        self.events: list[tuple[str, Any, float]] = []
        self.last: dict[Any, float] = {}
        self.tips: dict[int, int | None] = {}
        self.mixing = 0

    def well(self, place: Place, tracker: Any) -> Callable[[], None]:
        self.last[place] = tracker.get_used_volume()

        def changed() -> None:
            volume = tracker.get_used_volume()
            delta = volume - self.last[place]
            self.last[place] = volume
            if abs(delta) > 1e-9 and not self.mixing:
                self.events.append(("well", place, delta))
        return changed

    def channel(self, head: Any, channel: int) -> Callable[[], None]:
        self.tips[channel] = None

        def changed() -> None:
            tracker = head[channel]
            tip = tracker._tip  # the committed tip; PyLabRobot has no public getter for None
            if tip is None:
                if self.tips[channel] is not None:
                    self.events.append(("drop", channel, 0.0))
                self.tips[channel] = None
                return
            if id(tip) != self.tips[channel]:
                self.tips[channel] = id(tip)
                self.last[("tip", channel)] = tip.tracker.get_used_volume()
                return
            volume = tip.tracker.get_used_volume()
            delta = volume - self.last[("tip", channel)]
            self.last[("tip", channel)] = volume
            if abs(delta) > 1e-9 and not self.mixing:
                self.events.append(("tip", channel, delta))
        return changed


def _fold(events: list[tuple[str, Any, float]], fold: LedgerFold) -> None:
    pending: tuple[Place, float] | None = None
    for kind, where, delta in events:
        if kind == "well":
            if pending is not None and pending[0][0] == PLATE:
                raise SimulationError(f"PyLabRobot changed plate well {pending[0][1]} by "
                                      f"{pending[1]:g} µL with no tip involved")
            pending = (where, delta)
        elif kind == "tip":
            if pending is None or abs(pending[1] + delta) > 1e-6:
                raise SimulationError(f"PyLabRobot changed the tip on channel {where + 1} by "
                                      f"{delta:g} µL with no matching well change")
            place, _ = pending
            if delta > 0:
                fold.aspirate(where, place, delta)
            else:
                fold.dispense(where, place, -delta)
            pending = None
        else:
            fold.drop(where)


def import_simulator() -> None:
    """Import PyLabRobot's simulating parts, or say how to install them."""
    try:
        import pylabrobot.liquid_handling  # noqa: F401
        import pylabrobot.liquid_handling.backends  # noqa: F401
        import pylabrobot.resources  # noqa: F401
    except ImportError as exc:
        raise PlatformError("PyLabRobot is not installed: pip install 'plateflow[robots]' "
                            f"({exc})") from None


def run_and_collect(script: str) -> list[list[Any]]:
    """Run ``script`` here on PyLabRobot's simulating backend; its volume events as data.

    Called in the sandbox child (:mod:`plateflow.export.sandbox_child`), never in the
    plateflow process that wrote the script.  Each event is ``["well", [labware, well],
    delta]``, ``["tip", channel, delta]`` or ``["drop", channel, 0]``.
    """
    from pylabrobot.liquid_handling import LiquidHandler
    from pylabrobot.liquid_handling.backends import LiquidHandlerChatterboxBackend
    from pylabrobot.resources import tip_tracker, volume_tracker

    namespace: dict[str, Any] = {"__name__": "plateflow_pylabrobot_replay"}
    exec(compile(script, "protocol.py", "exec"), namespace)  # noqa: S102 - in the sandbox
    tap = _Tap()
    original_mix = namespace["mix"]

    async def mix(*args: Any, **kwargs: Any) -> None:
        tap.mixing += 1
        try:
            await original_mix(*args, **kwargs)
        finally:
            tap.mixing -= 1

    async def pause(message: str) -> None:
        return None

    async def wait(seconds: float) -> None:
        return None  # a simulation skips waiting, as opentrons.simulate does

    namespace["mix"] = mix

    async def go() -> None:
        deck, lw = namespace["build_deck"]()
        namespace["fill"](lw)
        for key, resource in lw.items():
            if key.startswith("tips_"):
                continue
            if hasattr(resource, "get_well"):
                for well in resource.children:
                    well.tracker.register_callback(
                        tap.well((key, well.get_identifier()), well.tracker))
            elif hasattr(resource, "tracker"):  # a trough: one container, called A1
                resource.tracker.register_callback(tap.well((key, "A1"), resource.tracker))
        handler = LiquidHandler(backend=LiquidHandlerChatterboxBackend(num_channels=CHANNELS),
                                deck=deck)
        await handler.setup()
        for channel in range(CHANNELS):
            handler.head[channel].register_callback(tap.channel(handler.head, channel))
        try:
            await namespace["run"](handler, lw, pause=pause, wait=wait)
        finally:
            await handler.stop()

    tip_tracker.set_tip_tracking(True)
    volume_tracker.set_volume_tracking(True)
    try:
        asyncio.run(go())
    except SimulationError:
        raise
    except Exception as exc:  # PyLabRobot's own refusals: NoTipError, TooLittleLiquidError ...
        raise SimulationError(f"PyLabRobot rejects the exported script: {type(exc).__name__}: "
                              f"{str(exc)[:400]}") from None
    return [[kind, list(where) if isinstance(where, tuple) else where, delta]
            for kind, where, delta in tap.events]


def replay(script: str, plan: Plan) -> tuple[dict[str, WellLedger], int]:
    """Run ``script`` on PyLabRobot's simulating backend in the sandbox; ledger and event count."""
    if importlib.util.find_spec("pylabrobot") is None:
        raise PlatformError("PyLabRobot is not installed: pip install 'plateflow[robots]'")
    raw = sandbox.run_script("pylabrobot", script)["events"]
    events = [(kind, tuple(where) if isinstance(where, list) else where, float(delta))
              for kind, where, delta in raw]
    backend = plan.backend
    sources = {backend.position(p): liquid for p, liquid in plan.sequence.reservoirs.items()}
    fold = LedgerFold(sources=sources, preloaded=dict(plan.sequence.preloaded),
                      preloaded_liquids=dict(plan.sequence.preloaded_liquids))
    _fold(events, fold)
    return fold.result(), len(events)
