"""Opentrons backend: a Python Protocol API v2 script for the OT-2 or the Flex.

:func:`render` spells the lowered actions (:mod:`plateflow.export.lowering`) as Protocol
API calls on the deck the platform file describes: labware from Opentrons' own
definitions, the pipette set chosen for the volumes, the Temperature Module and
Heater-Shaker for incubation and shaking, the Flex gripper and Absorbance Plate Reader
where the platform has them, and ``protocol.pause`` for what the robot cannot do.

:mod:`plateflow.export.opentrons_replay` runs a script on ``opentrons.simulate`` and
rebuilds the per-well ledger from its run log for the cross-check.  Every value in a
script is written through :mod:`plateflow.export.emit`.
"""

from __future__ import annotations

from plateflow.errors import PlatformError
from plateflow.export import actions as act
from plateflow.export.actions import PLATE, Lowered
from plateflow.export.contract import Replay, RobotBackend, register
from plateflow.export.emit import boolean, comment, docstring, integer, literal, number
from plateflow.export.opentrons_liquid import WALL_HELPER, LiquidWriter, dispense_kinds
from plateflow.export.opentrons_names import (
    _COLORS,
    _START_COLORS,
    _module_kind,
    _var,
    read_export_name,
)
from plateflow.export.opentrons_replay import (  # noqa: F401 - the sandbox child calls them here
    CHANNEL_SPACING_MM,
    ledger_from_events,
    run_and_collect,
    simulate_module,
    simulate_script,
)
from plateflow.export.plan import Plan
from plateflow.export.plate_colour import plate_labware
from plateflow.export.report import deck_lines, load_lines, plan_lines


class _Writer(LiquidWriter):
    def __init__(self, plan: Plan, lowered: Lowered, levels: dict[tuple[str, str], float]):
        self.plan, self.lowered, self.levels = plan, lowered, levels
        self.backend = plan.backend
        self.lines: list[str] = []
        self.pipettes = {p.name: _var(p.name) for p in plan.pipettes.pipettes}
        self.full = {p.name: p.channels for p in plan.pipettes.pipettes}
        self.nozzles: dict[str, int] = {}
        """Pipette -> nozzles of its current layout (a partial tip pickup's; default all)."""
        self.racks: dict[int, str] = {}
        self.modules = {name: _var(name) for name in lowered.modules_used}
        self.current_rates: dict[str, tuple[float, float]] = {}
        """Pipette -> the fractions of its default flow rates it is set to."""
        self.then: dict[int, str] = {}
        """id of an aspiration -> the kind of the dispense that follows it."""

    def line(self, text: str = "", depth: int = 1) -> None:
        self.lines.append(("    " * depth + text) if text else "")

    # --- header and deck ------------------------------------------------------------------

    def pipette_line(self) -> str:
        """The pipettes the script loads (those the run uses), of the platform's set: a
        header that named the set's pair over a script loading one of them misled."""
        used = [p for p in self.plan.pipettes.pipettes if self.lowered.racks.get(p.name)]
        said = ", ".join(f"{p.name} on the {p.mount} mount ({p.min_ul:g}-{p.max_ul:g} uL)"
                         for p in used) or "none"
        idle = [p.name for p in self.plan.pipettes.pipettes if p not in used]
        return f"Pipettes: {said}" + (f"; the set's {', '.join(idle)} is not needed by this "
                                      "run." if idle else ".")

    def header(self) -> None:
        plan, backend = self.plan, self.backend
        title = plan.protocol.kit_title or "plateflow protocol"
        doc = [f"{title}: Opentrons {backend.robot} protocol written by plateflow.", "",
               "Deck:", *(f"  {line}" for line in deck_lines(plan, self.lowered)), "",
               "Load before the run:", *(f"  {line}" for line in load_lines(plan, self.levels)),
               "", self.pipette_line(),
               *plan_lines(plan, self.lowered)]
        if self.lowered.warnings:
            doc += ["", "Warnings:", *(f"  {w}" for w in self.lowered.warnings)]
        summary = f"{len(plan.sequence.commands)} plateflow commands on {plan.platform.id}"
        walls = self.walls()
        self.lines += [docstring(doc), "",
                       "from opentrons import protocol_api" + (", types" if walls else ""), "",
                       "metadata = {",
                       f"    \"protocolName\": {literal(title[:80])},",
                       "    \"author\": \"plateflow\",",
                       f"    \"description\": {literal(summary)},",
                       "}",
                       f"requirements = {{\"robotType\": {literal(backend.robot)}, "
                       f"\"apiLevel\": {literal(backend.api_level)}}}", "", "",
                       *(WALL_HELPER if walls else ()),
                       "def run(protocol: protocol_api.ProtocolContext) -> None:"]

    def deck(self) -> None:
        backend = self.backend
        self.line("# Modules first, so that Opentrons checks the labware around them.")
        for name in sorted(self.lowered.modules_used):
            module = backend.modules[name]
            var = self.modules[name]
            self.line(f"{var} = protocol.load_module({literal(module.load_name)}, "
                      f"{literal(module.location)})")
            if module.adapter:
                self.line(f"{var}_adapter = {var}.load_adapter({literal(module.adapter)})")
            if _module_kind(module.load_name) == "heater_shaker":
                self.line(f"{var}.close_labware_latch()  # pipettes may pass it only latched")
            if _module_kind(module.load_name) == "absorbance_reader":
                self.line(f"{var}.close_lid()")
        if backend.trash:
            self.line(f"protocol.load_trash_bin({literal(backend.trash)})")
        plate = plate_labware(backend, self.plan.protocol, self.plan.layout)
        home = backend.slots.get(self.plan.platform.home.slot, "")
        # On a module for the whole run (the heater-shaker): loaded onto it, not its slot.
        label = literal(plate.label or 'sample plate')
        if home.startswith("module:"):
            self.line(f"plate = {self.target(home)}.load_labware({literal(plate.load_name)}, "
                      f"label={label})")
        else:
            self.line(f"plate = protocol.load_labware({literal(plate.load_name)}, "
                      f"{literal(plate.location)}, label={label})")
        if self.lowered.lid_moves:  # the gripper puts it on and takes it off (API 2.23)
            lid = backend.lids[self.plan.layout.plate.size]
            self.line(f"protocol.load_lid_stack({literal(lid.load_name)}, "
                      f"{literal(lid.location)}, quantity=1)")
        # In the platform file's order (spare sources after its own labware): sorted by
        # key, a spare 'tubes_11' (tube rack C) was loaded before 'tubes_a' (tube rack A).
        for key in [k for k in backend.labware if k in self.lowered.labware_used]:
            placement = backend.labware[key]
            self.line(f"{_var(key)} = protocol.load_labware({literal(placement.load_name)}, "
                      f"{literal(placement.location)}, label={literal(placement.label or key)})")
        self.line("default_rates = {}")
        for pipette in self.plan.pipettes.pipettes:
            racks = self.lowered.racks.get(pipette.name)
            if not racks:
                continue
            names = []
            for rack in racks:
                var = f"tips_{rack + 1}"
                self.racks[rack] = var
                names.append(var)
                self.line(f"{var} = protocol.load_labware({literal(pipette.tip_rack)}, "
                          f"{literal(backend.tip_locations[rack])})")
            var = self.pipettes[pipette.name]
            self.line(f"{var} = protocol.load_instrument("
                      f"{literal(pipette.name)}, {literal(pipette.mount)}, "
                      f"tip_racks=[{', '.join(names)}])")
            # Its own default rates: the liquid-handling table scales them per liquid kind.
            self.line(f"default_rates[{literal(pipette.name)}] = ({var}.flow_rate.aspirate, "
                      f"{var}.flow_rate.dispense)")

    def liquids(self) -> None:
        """Name every liquid for the Opentrons App's deck view, with the volume to load."""
        backend = self.backend
        self.line()
        self.line("# What to load, as the Opentrons App shows it.")
        loads = self.plan.simulation.bill_of_materials.reservoirs
        grouped: dict[str, list] = {}  # a reagent in several channels is one liquid
        for load in loads:
            grouped.setdefault(load.liquid, []).append(load)
        for index, (liquid, group) in enumerate(grouped.items()):
            var = f"liquid_{index + 1}"
            value = self.plan.layout.concentration_text_of(liquid)
            numbers = [str(load.position) for load in group]
            where = (f"reservoir position {numbers[0]}" if len(numbers) == 1 else
                     f"reservoir positions {', '.join(numbers[:-1])} and {numbers[-1]}") + (
                f", concentration {value}" if value is not None else "") + (
                ", loaded at the pause before its step" if group[0].loaded_at_pause else "")
            self.line(f"{var} = protocol.define_liquid({literal(liquid)}, description="
                      f"{literal(where)}, display_color="
                      f"{literal(_COLORS[index % len(_COLORS)])})")
            for load in group:
                labware, well = backend.position(load.position)
                self.line(f"{_var(labware)}[{literal(well)}].load_liquid({var}, "
                          f"{number(round(self.levels[(labware, well)], 3))})")
        sequence = self.plan.sequence
        starting: dict[str, str] = {}  # the plate's starting liquids (cells in medium ...)
        for well, volume in sequence.preloaded.items():
            if volume <= 0:
                continue
            liquid = sequence.preloaded_liquid(well)
            if liquid not in starting:
                starting[liquid] = var = f"start_{len(starting) + 1}"
                self.line(f"{var} = protocol.define_liquid({literal(liquid)}, description="
                          "\"in the plate before the run\", display_color="
                          f"{literal(_START_COLORS[(len(starting) - 1) % len(_START_COLORS)])})")
            self.line(f"plate[{literal(well)}].load_liquid({starting[liquid]}, "
                      f"{number(volume)})")

    # --- actions --------------------------------------------------------------------------

    def where(self, labware: str, wells: tuple[str, ...], pipette: str = "") -> str:
        var = "plate" if labware == PLATE else _var(labware)
        # A partial column's primary nozzle is H1, the front one: over the last well.
        full = self.full.get(pipette, 0)
        partial = bool(pipette) and self.nozzles.get(pipette, full) < full
        return f"{var}[{literal(wells[-1] if partial else wells[0])}]"

    def configure(self, pipette: str, nozzles: int) -> None:
        """Set the pipette's nozzle layout for a pickup of ``nozzles`` tips, if it changes."""
        full = self.full[pipette]
        if self.nozzles.get(pipette, full) == nozzles:
            return
        var = self.pipettes[pipette]
        if nozzles == full:
            self.line(f"{var}.configure_nozzle_layout(style=protocol_api.ALL)")
        else:  # from the front nozzle back: tips come from a rack column's back rows first
            end = "ABCDEFGH"[full - nozzles] + "1"
            self.line(f"{var}.configure_nozzle_layout(style=protocol_api.PARTIAL_COLUMN, "
                      f"start={literal('H1')}, end={literal(end)})  # {nozzles} of {full} nozzles")
        self.nozzles[pipette] = nozzles

    def target(self, target: str) -> str:
        if target == "offdeck":
            return "protocol_api.OFF_DECK"
        if target.startswith("module:"):
            name = target[len("module:"):]
            module = self.backend.modules[name]
            return f"{self.modules[name]}_adapter" if module.adapter else self.modules[name]
        return literal(target)

    def latch(self, target: str) -> str:
        """The script variable of the heater-shaker at ``target``, else empty."""
        if not target.startswith("module:"):
            return ""
        name = target[len("module:"):]
        if _module_kind(self.backend.modules[name].load_name) != "heater_shaker":
            return ""
        return self.modules[name]

    def move(self, action: act.MovePlate, current: str) -> None:
        before, after = [], []
        for place, opening in ((current, True), (action.target, False)):
            if not place.startswith("module:"):
                continue
            name = place[len("module:"):]
            var = self.modules[name]
            kind = _module_kind(self.backend.modules[name].load_name)
            if kind == "heater_shaker":
                before.append(f"{var}.open_labware_latch()")
                after.append(f"{var}.close_labware_latch()")
            elif kind == "absorbance_reader":
                if not opening and action.prepare_read is not None:
                    before += self.initialize(var, action.prepare_read)
                before.append(f"{var}.open_lid()")
                after.append(f"{var}.close_lid()")
        if act.THEN in action.message:
            # other requests ride on this move's stop (a lid): the move's own prompt in the
            # Opentrons App shows no text, so a pause says them all; the prompt that follows
            # only confirms the move the user has made meanwhile
            self.line(f"protocol.pause({literal(action.message)})")
        elif action.message:
            self.line(f"protocol.comment({literal(action.message)})")
        for text in before:
            self.line(text)
        self.line(f"protocol.move_labware(plate, {self.target(action.target)}, "
                  f"use_gripper={boolean(action.gripper)})")
        for text in after:
            self.line(text)

    @staticmethod
    def initialize(var: str, spec: act.ReadSpec) -> list[str]:
        wavelengths = [int(round(spec.wavelength_nm or 0))]
        refs = [int(round(r)) for r in spec.reference_nm]
        if len(refs) == 1:
            return [f"{var}.close_lid()",
                    f"{var}.initialize(\"single\", {wavelengths}, reference_wavelength={refs[0]})"]
        if refs:
            return [f"{var}.close_lid()", f"{var}.initialize(\"multi\", {wavelengths + refs})"]
        return [f"{var}.close_lid()", f"{var}.initialize(\"single\", {wavelengths})"]

    def actions(self) -> None:
        current = self.backend.slots.get(self.plan.platform.home.slot, "")
        self.then = dispense_kinds(self.lowered.actions)
        for action in self.lowered.actions:
            if isinstance(action, act.StepHeader):
                self.line()
                self.line(comment(action.text))
                self.line(f"protocol.comment({literal(action.text)})")
                continue
            self.action(action, current)
            if isinstance(action, act.MovePlate):
                current = action.target

    def action(self, a: act.Action, current: str) -> None:  # noqa: C901 - one case per action
        if isinstance(a, act.PickUpTips):
            if self.full[a.pipette] > 1:
                self.configure(a.pipette, len(a.wells))
            spot = a.wells[-1] if len(a.wells) < self.full[a.pipette] else a.wells[0]
            self.line(f"{self.pipettes[a.pipette]}.pick_up_tip({self.racks[a.rack]}"
                      f"[{literal(spot)}])")
        elif isinstance(a, act.DropTips):
            verb = "return_tip" if a.park else "drop_tip"  # park: back to its rack spots
            self.line(f"{self.pipettes[a.pipette]}.{verb}()")
        elif isinstance(a, act.Aspirate):
            self.aspirate(a)
        elif isinstance(a, act.Dispense):
            self.dispense(a)
        elif isinstance(a, act.Mix):
            self.line(f"{self.pipettes[a.pipette]}.mix({integer(a.cycles)}, "
                      f"{number(a.volume_ul)}, {self.where(a.labware, a.wells, a.pipette)})")
        elif isinstance(a, act.MovePlate):
            self.move(a, current)
        elif isinstance(a, act.SetTemperature) and a.preheat:
            var = self.modules[a.module]
            shaker = _module_kind(self.backend.modules[a.module].load_name) == "heater_shaker"
            verb = "set_target_temperature" if shaker else "start_set_temperature"
            self.line(f"{var}.{verb}({number(a.celsius)})  # pre-heated: ready when needed")
        elif isinstance(a, act.SetTemperature):
            var = self.modules[a.module]
            if _module_kind(self.backend.modules[a.module].load_name) == "heater_shaker":
                self.line(f"{var}.set_and_wait_for_temperature({number(a.celsius)})")
            else:
                self.line(f"{var}.set_temperature({number(a.celsius)})")
        elif isinstance(a, act.StopTemperature):
            var = self.modules[a.module]
            if _module_kind(self.backend.modules[a.module].load_name) == "heater_shaker":
                self.line(f"{var}.deactivate_heater()")
            else:
                self.line(f"{var}.deactivate()")
        elif isinstance(a, act.Shake):
            self.line(f"{self.modules[a.module]}.set_and_wait_for_shake_speed({number(a.rpm)})")
        elif isinstance(a, act.StopShaking):
            self.line(f"{self.modules[a.module]}.deactivate_shaker()")
        elif isinstance(a, act.Delay):
            self.line(f"protocol.delay(seconds={number(a.seconds)}, msg={literal(a.message)})")
        elif isinstance(a, act.Pause):
            latch = self.latch(a.unlatch)
            if latch:  # the user lifts the plate off the heater-shaker and puts it back
                self.line(f"{latch}.open_labware_latch()")
            self.line(f"protocol.pause({literal(a.message)})")
            if latch:
                self.line(f"{latch}.close_labware_latch()")
        elif isinstance(a, act.MoveLid):
            spot = literal(self.backend.lids[self.plan.layout.plate.size].location)
            if a.on:
                self.line(f"protocol.move_lid({spot}, plate, use_gripper=True)")
            else:
                self.line(f"protocol.move_lid(plate, {spot}, use_gripper=True)")
        elif isinstance(a, act.Read):
            # The measurement is saved as CSV files on the robot (one per wavelength, in
            # the run's files in the Opentrons App); read() without a name keeps nothing.
            name = read_export_name(self.plan.protocol.kit_title, a.step) + (
                f"_read{a.number}" if a.number else "")
            self.line(f"{self.modules[a.module]}.read(export_filename={literal(name)})  "
                      f"{comment(a.spec.describe())}")
        elif isinstance(a, act.ResetTips):
            for rack in self.lowered.racks[a.pipette]:
                self.line(f"{self.racks[rack]}.reset()")
        elif isinstance(a, act.RefillSource):
            self.line(comment(f"the user has filled {a.labware} {a.well} to "
                                   f"{number(a.volume_ul)} µL"))
        else:  # pragma: no cover - every action type is handled above
            raise PlatformError(f"the Opentrons backend cannot write {type(a).__name__}")


def render(plan: Plan, lowered: Lowered, levels: dict[tuple[str, str], float]) -> str:
    """The Protocol API v2 script for ``plan`` (Python source text)."""
    writer = _Writer(plan, lowered, levels)
    writer.header()
    writer.deck()
    writer.liquids()
    writer.actions()
    return "\n".join(writer.lines) + "\n"


class OpentronsBackend(RobotBackend):
    """Writes Protocol API v2 scripts; replays them with ``opentrons.simulate``."""

    kind = "opentrons"
    suffix = ".py"
    imports = ("opentrons",)

    def render(self, plan: Plan, lowered: Lowered, levels: dict[tuple[str, str], float]
               ) -> str:
        return render(plan, lowered, levels)

    def replay(self, script: str, plan: Plan) -> Replay:
        events = simulate_script(script)
        return Replay(simulator="opentrons.simulate", ledger=ledger_from_events(events, plan),
                      log_lines=len(events))


register(OpentronsBackend())
