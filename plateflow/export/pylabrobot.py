"""PyLabRobot backend: a PyLabRobot script for a Hamilton STARlet (or any deck in the file).

:func:`render` spells the lowered actions as ``LiquidHandler`` calls on the deck the
platform file describes (carriers on rails, PyLabRobot resource factories).  The
script simulates on its own (``LiquidHandlerChatterboxBackend``) and drives a robot
when given its backend.  What this deck has no module for (heating, shaking, reading)
is a pause for the user.

:func:`replay` (:mod:`plateflow.export.pylabrobot_replay`) runs the written script
on the simulating backend with PyLabRobot's trackers and rebuilds the per-well ledger.
"""

from __future__ import annotations

from plateflow.errors import PlatformError
from plateflow.export import actions as act
from plateflow.export.actions import PLATE, Lowered
from plateflow.export.contract import Replay, RobotBackend, register
from plateflow.export.emit import comment, docstring, integer, literal, number, symbol
from plateflow.export.handling import handling_table, off_centre
from plateflow.export.plan import Plan
from plateflow.export.plate_colour import plate_labware
from plateflow.export.pylabrobot_replay import (  # noqa: F401 - the sandbox child calls them here
    CHANNELS,
    import_simulator,
    replay,
    run_and_collect,
)
from plateflow.export.report import deck_lines, load_lines, plan_lines

DECKS = {"STARLet": "STARLetDeck", "STAR": "STARDeck"}
"""PyLabRobot deck class (in ``pylabrobot.resources.hamilton``) for each robot name."""


def _channels(count: int) -> str:
    return repr(list(range(count)))


_WALL = (
    "def off_centre(wells, fraction):",
    '    """Offsets from the centres toward the walls, ``fraction`` of each radius: onto cells',
    '    the liquid runs down the wall instead of striking the cell layer in the middle, and',
    '    off them medium is drawn where it drains."""',
    "    return [Coordinate(w.get_size_x() / 2 * fraction, 0, 0) for w in wells]",
    "", "",
    "def below_rim(wells, mm):",
    '    """Heights ``mm`` (negative) under the rims: above what the wells hold."""',
    "    return [w.get_size_z() + mm for w in wells]",
    "", "")
"""The script's helpers for a dispense against the well wall (written only where used)."""


class _Writer:
    def __init__(self, plan: Plan, lowered: Lowered, levels: dict[tuple[str, str], float]):
        self.plan, self.lowered, self.levels = plan, lowered, levels
        self.backend = plan.backend
        self.lines: list[str] = []
        self.held: dict[str, int] = {}
        """Pipette -> tips it holds (a partial pickup takes fewer)."""
        self.spots: dict[str, str] = {}
        """Pipette -> the tip spots it picked up last (a ``spots(...)`` expression)."""
        self.stashed: set[str] = set()
        """Pipettes whose tips wait in their rack spots while another uses the channels."""
        if self.backend.robot not in DECKS:
            raise PlatformError(f"the PyLabRobot backend knows the decks of "
                                f"{', '.join(DECKS)}, not {self.backend.robot!r}")
        if self.backend.modules:
            raise PlatformError("the PyLabRobot backend does not drive modules yet: leave "
                                "backend.modules empty (incubation and reads become pauses)")
        if self.backend.gripper:
            raise PlatformError("the PyLabRobot backend moves plates by hand only: set "
                                "backend.gripper to false")

    def walls(self) -> bool:
        """Whether a well is dispensed into or emptied off its centre (onto or off cells)."""
        return off_centre(self.lowered.actions)

    def out(self, text: str = "", depth: int = 0) -> None:
        self.lines.append(("    " * depth + text) if text else "")

    def factories(self) -> list[str]:
        names = {plate_labware(self.backend, self.plan.protocol, self.plan.layout).load_name}
        names |= {p.tip_rack for p in self.plan.pipettes.pipettes}
        names |= {lw.load_name for key, lw in self.backend.labware.items()
                  if key in self.lowered.labware_used or lw.location.startswith("rails:")}
        return sorted(symbol(name, "PyLabRobot resource") for name in names)

    def header(self) -> None:
        plan = self.plan
        title = plan.protocol.kit_title or "plateflow protocol"
        doc = [f"{title}: PyLabRobot protocol for a Hamilton {self.backend.robot}, written by "
               "plateflow.", "", "Deck:", *(f"  {x}" for x in deck_lines(plan, self.lowered)),
               "", "Load before the run (the script also tells PyLabRobot's volume trackers):",
               *(f"  {x}" for x in load_lines(plan, self.levels)), "",
               "Run as is to simulate (LiquidHandlerChatterboxBackend: pauses printed, waits",
               "skipped); on the robot call main(STARBackend()), STARBackend from",
               "pylabrobot.liquid_handling.backends: then it waits and asks at each pause.",
               "", *plan_lines(plan, self.lowered)]
        if self.lowered.warnings:
            doc += ["", "Warnings:", *(f"  {w}" for w in self.lowered.warnings)]
        self.lines += [docstring(doc), "", "import asyncio", "",
                       "from pylabrobot.liquid_handling import LiquidHandler",
                       "from pylabrobot.liquid_handling.backends import "
                       "LiquidHandlerChatterboxBackend",
                       "from pylabrobot.resources import (",
                       *(f"    {name}," for name in self.factories()),
                       *(["    Coordinate,"] if self.walls() else []),
                       "    set_tip_tracking,", "    set_volume_tracking,", ")",
                       f"from pylabrobot.resources.hamilton import {DECKS[self.backend.robot]}",
                       "", f"CHANNELS = {CHANNELS}"]
        # In the bill of materials' order (levels are filled position by position), so the
        # list agrees with the header: sorted, 'A10' came before 'A2' and rows before columns.
        loads = [f"    ({literal(key)}, {literal(well)}, {number(round(volume, 3))}),"
                 for (key, well), volume in self.levels.items() if volume > 0]
        self.lines += ["LOAD = [  # (labware, well, µL) to fill before the run", *loads, "]"]
        preloaded = plan.sequence.preloaded
        self.lines.append("PRELOADED = {  # µL the user left in plate wells")
        self.lines += [f"    {literal(well)}: {number(v)}," for well, v in preloaded.items()]
        self.lines += ["}", ""]

    def deck(self) -> None:
        backend, plan = self.backend, self.plan
        self.out()
        self.out("def build_deck():")
        self.out('"""The deck and every labware on it, by name."""', 1)
        self.out(f"deck = {DECKS[backend.robot]}()", 1)
        self.out("lw = {}", 1)
        placed = []
        for key, placement in backend.labware.items():
            if placement.location.startswith("rails:"):
                factory = symbol(placement.load_name, "PyLabRobot resource")
                self.out(f"lw[{literal(key)}] = {factory}(name={literal(placement.label or key)})",
                         1)
                rails = integer(int(placement.location.split(":", 1)[1]))
                self.out(f"deck.assign_child_resource(lw[{literal(key)}], rails={rails})", 1)
            elif key in self.lowered.labware_used:
                placed.append((key, placement.load_name, placement.label or key,
                               placement.location))
        plate = plate_labware(backend, plan.protocol, plan.layout)
        placed.insert(0, (PLATE, plate.load_name, plate.label or "sample plate", plate.location))
        for pipette in plan.pipettes.pipettes:
            for rack in self.lowered.racks.get(pipette.name, []):
                placed.append((f"tips_{rack + 1}", pipette.tip_rack, f"tips_{rack + 1}",
                               backend.tip_locations[rack]))
        for key, factory, label, location in placed:
            carrier, spot = self._spot(location)
            self.out(f"lw[{literal(carrier)}][{integer(spot)}] = lw[{literal(key)}] = "
                     f"{symbol(factory, 'PyLabRobot resource')}(name={literal(label)})", 1)
        self.out("return deck, lw", 1)
        self.out()
        self.out()
        self.lines += [
            "def container(labware, well):",
            '    """A well of a plate; a Hamilton trough is one container (its well is A1)."""',
            "    return labware.get_well(well) if hasattr(labware, \"get_well\") else labware",
            "", "",
            "def fill(lw):",
            '    """Tell the volume trackers what the user loaded."""',
            "    for key, well, volume in LOAD:",
            "        container(lw[key], well).tracker.set_volume(volume)",
            "    for well, volume in PRELOADED.items():",
            f"        lw[{PLATE!r}].get_well(well).tracker.set_volume(volume)",
            "", "",
            "def at(labware, *wells):",
            "    return [container(labware, w) for w in wells]",
            "", "",
            "def tops(wells):",
            '    """Liquid heights at the rim: dispense from above what the wells hold."""',
            "    return [w.get_size_z() for w in wells]",
            "", "",
            *(_WALL if self.walls() else ()),
            "def spots(rack, *names):",
            "    return [rack.get_item(n) for n in names]",
            "", "",
            "async def ask(message):",
            '    """The default pause: wait for the user to press Enter."""',
            "    await asyncio.get_running_loop().run_in_executor(None, input, "
            "f\"{message} [Enter] \")",
            "", "",
            "async def show(message):",
            '    """The pause of a simulation: say what the user would do."""',
            "    print(f\"PAUSE: {message}\")",
            "", "",
            "async def skip(seconds):",
            '    """A simulation does not wait out incubations."""',
            "    print(f\"(waiting {seconds:g} s: skipped in simulation)\")",
            "", "",
            "async def mix(lh, wells, volume, cycles, channels):",
            "    for _ in range(cycles):",
            "        await lh.aspirate(wells, vols=[volume] * len(wells), use_channels=channels)",
            "        await lh.dispense(wells, vols=[volume] * len(wells), use_channels=channels)",
            "", ""]

    def _spot(self, location: str) -> tuple[str, int]:
        carrier, _, spot = location.partition(":")
        if carrier not in self.backend.labware or not spot.isdigit():
            raise PlatformError(f"platform {self.plan.platform.id}: PyLabRobot location "
                                f"{location!r} must be '<carrier key>:<spot number>'")
        return carrier, int(spot)

    def where(self, labware: str, wells: tuple[str, ...]) -> str:
        names = ", ".join(literal(w) for w in wells)
        return f"at(lw[{literal(labware)}], {names})"

    def run(self) -> None:
        self.out("async def run(lh, lw, pause=ask, wait=asyncio.sleep):")
        self.out('"""The protocol, step by step as plateflow compiled it."""', 1)
        for action in self.lowered.actions:
            if isinstance(action, act.StepHeader):
                self.out()
                self.out(comment(action.text), 1)
                continue
            self.action(action)
        self.out()
        self.out()
        self.lines += [
            "async def main(backend=None):",
            '    """Simulate (no backend: pauses printed, waits skipped), or run on a robot."""',
            "    set_tip_tracking(True)",
            "    set_volume_tracking(True)",
            "    deck, lw = build_deck()",
            "    fill(lw)",
            "    simulating = backend is None",
            "    lh = LiquidHandler(backend=backend or LiquidHandlerChatterboxBackend("
            "num_channels=CHANNELS), deck=deck)",
            "    await lh.setup()",
            "    try:",
            "        await run(lh, lw, pause=show if simulating else ask,",
            "                  wait=skip if simulating else asyncio.sleep)",
            "    finally:",
            "        await lh.stop()",
            "", "",
            'if __name__ == "__main__":',
            "    asyncio.run(main())"]

    def free_channels(self, pipette: str) -> None:
        """The pipettes of a set share the robot's channels (channel 1 is the first of the
        eight): another pipette's tips go back to their spots before ``pipette`` picks up
        (a wash's parked set, while the single channel adds the samples)."""
        for other, count in self.held.items():
            if other != pipette and other not in self.stashed:
                self.out(f"await lh.return_tips(use_channels={_channels(count)})  "
                         f"{comment(other + ' waits in its rack spots: the channels are shared')}",
                         1)
                self.stashed.add(other)

    def ready(self, pipette: str) -> None:
        """``pipette``'s tips back on the channels if they wait in their rack spots."""
        if pipette in self.stashed:
            self.free_channels(pipette)
            self.out(f"await lh.pick_up_tips({self.spots[pipette]}, "
                     f"use_channels={_channels(self.held[pipette])})", 1)
            self.stashed.discard(pipette)

    def action(self, a: act.Action) -> None:  # noqa: C901 - one case per action
        if isinstance(a, act.PickUpTips):
            self.free_channels(a.pipette)
            names = ", ".join(literal(w) for w in a.wells)
            self.held[a.pipette] = len(a.wells)  # fewer than the channels: a partial pickup
            self.spots[a.pipette] = f"spots(lw['tips_{integer(a.rack + 1)}'], {names})"
            self.out(f"await lh.pick_up_tips({self.spots[a.pipette]}, "
                     f"use_channels={_channels(len(a.wells))})", 1)
        elif isinstance(a, act.DropTips):
            if a.park and a.pipette in self.stashed:  # already back in their spots
                self.stashed.discard(a.pipette)
                self.held.pop(a.pipette, None)
                return
            self.ready(a.pipette)
            channels = self.plan.pipettes.pipettes
            count = self.held.pop(a.pipette, None) or next(
                p.channels for p in channels if p.name == a.pipette)
            verb = "return_tips" if a.park else "discard_tips"  # park: back to its spots
            self.out(f"await lh.{verb}(use_channels={_channels(count)})", 1)
        elif isinstance(a, act.Aspirate | act.Dispense | act.Mix):
            self.ready(a.pipette)
            self.liquid(a)
        else:
            self.other(a)

    def liquid(self, a: act.Aspirate | act.Dispense | act.Mix) -> None:
        if isinstance(a, act.Dispense) and a.touch_off:
            raise PlatformError("PyLabRobot's front end has no touch_tip: compile for a "
                                "platform without touch_off (the drop goes in contact)")
        if isinstance(a, act.Aspirate | act.Dispense):
            verb = "aspirate" if isinstance(a, act.Aspirate) else "dispense"
            count = len(a.wells)
            # Several channels in one trough: packed at their 9 mm pitch (PyLabRobot's
            # default "wide" spread wants more room than a 71 mm trough has for eight).
            spread = ', spread="tight"' if count > 1 and len(set(a.wells)) == 1 else ""
            table = handling_table()
            handling = table.of(a.kind)
            default = table.pylabrobot_flow_ul_s
            rates = handling.ul_s(default, default)  # PyLabRobot takes absolute rates (µL/s)
            rate = rates[0] if isinstance(a, act.Aspirate) else rates[1]
            if rate != default:
                spread += f", flow_rates=[{number(rate)}] * {count}"
            wells = self.where(a.labware, a.wells)
            if isinstance(a, act.Dispense) and a.labware == PLATE and \
                    handling.wall_offset is not None:  # onto cells: down the wall
                spread += (f", offsets=off_centre({wells}, {number(handling.wall_offset)}), "
                           f"liquid_height=below_rim({wells}, "
                           f"{number(handling.dispense_top_mm)})")
            elif isinstance(a, act.Dispense) and a.above:
                spread += f", liquid_height=tops({wells})"
            elif isinstance(a, act.Dispense) and a.contact:  # a small drop: at the bottom
                spread += f", liquid_height=[{number(table.contact_bottom_mm)}] * {count}"
            elif isinstance(a, act.Aspirate) and a.labware == PLATE:
                if handling.aspirate_wall_offset is not None:  # off cells: where it drains
                    spread += (f", offsets=off_centre({wells}, "
                               f"{number(handling.aspirate_wall_offset)})")
                spread += (f", liquid_height=[{number(handling.aspirate_height_mm)}] * "
                           f"{count}")
            if a.air_ul:  # over-aspiration: air after the liquid, blown out at the waste
                spread += f", blow_out_air_volume=[{number(a.air_ul)}] * {count}"
            self.out(f"await lh.{verb}({wells}, "
                     f"vols=[{number(a.volume_ul)}] * {count}, use_channels={_channels(count)}"
                     f"{spread})", 1)
        else:
            self.out(f"await mix(lh, {self.where(a.labware, a.wells)}, {number(a.volume_ul)}, "
                     f"{integer(a.cycles)}, {_channels(len(a.wells))})", 1)

    def other(self, a: act.Action) -> None:
        if isinstance(a, act.MovePlate):
            self.out(f"await pause({literal(a.message or 'Move the plate to ' + a.target)})", 1)
        elif isinstance(a, act.MoveLid):
            text = act.LID_ON if a.on else act.LID_OFF
            self.out(f"await pause({literal(text)})", 1)
        elif isinstance(a, act.Delay):
            self.out(f"await wait({number(a.seconds)})  {comment(a.message)}", 1)
        elif isinstance(a, act.Pause):
            self.out(f"await pause({literal(a.message)})", 1)
        elif isinstance(a, act.ResetTips):
            for rack in self.lowered.racks[a.pipette]:
                self.out(f"lw['tips_{rack + 1}'].fill()", 1)
        elif isinstance(a, act.RefillSource):
            self.out(f"container(lw[{literal(a.labware)}], {literal(a.well)}).tracker.set_volume("
                     f"{number(a.volume_ul)})  # refilled by the user", 1)
        else:
            raise PlatformError(f"the PyLabRobot backend cannot write {type(a).__name__} "
                                "(this deck has no modules)")


def render(plan: Plan, lowered: Lowered, levels: dict[tuple[str, str], float]) -> str:
    """The PyLabRobot script for ``plan`` (Python source text)."""
    writer = _Writer(plan, lowered, levels)
    writer.header()
    writer.deck()
    writer.run()
    return "\n".join(writer.lines) + "\n"


class PyLabRobotBackend(RobotBackend):
    """Writes PyLabRobot scripts; replays them with volume and tip tracking on."""

    kind = "pylabrobot"
    suffix = ".py"
    imports = ("asyncio", "pylabrobot")

    def render(self, plan: Plan, lowered: Lowered, levels: dict[tuple[str, str], float]
               ) -> str:
        return render(plan, lowered, levels)

    def replay(self, script: str, plan: Plan) -> Replay:
        ledger, events = replay(script, plan)
        return Replay(simulator="PyLabRobot", ledger=ledger, log_lines=events)


register(PyLabRobotBackend())
