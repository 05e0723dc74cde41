"""The module and plate-move half of the lowering: heating, shaking, reads, lids, moves.

:class:`ModuleLowering` is mixed into the lowering walk (:mod:`plateflow.export.lowering`):
what a module command becomes on the robot (the module the plate stands on, a
pre-heat, a read on the deck's reader or by hand at a pause) and how the plate gets
where a command needs it (the gripper, or the user at a pause).
"""

from __future__ import annotations

import re

from plateflow.export import actions as act
from plateflow.export.actions import ReadSpec
from plateflow.model import commands as cmd
from plateflow.model.backend import ModulePlacement
from plateflow.model.quantities import ROOM_TEMPERATURE_RANGE, resolve
from plateflow.model.reader_settings import settings_text

OFFDECK = "offdeck"


class ModuleLowering:
    """Module commands and plate moves of :class:`plateflow.export.lowering._Lowering`."""

    def _preheat(self) -> None:
        """Start every module's first temperature at the start of the run, without waiting.

        A module then is at temperature when the plate first comes to it instead of the
        run standing still while it heats; the later set-and-wait returns at once.  Not the
        module the plate stands on from the start: heating it early would warm the wells
        while the samples go in, ahead of the incubation the text times.
        """
        first: dict[str, act.SetTemperature] = {}
        for action in self.out.actions:
            if isinstance(action, act.SetTemperature) and action.module not in first \
                    and self.home_target != f"module:{action.module}":
                first[action.module] = action
        at = next((i for i, a in enumerate(self.out.actions)
                   if not isinstance(a, act.StepHeader)), 0)
        for module, action in first.items():
            self.out.actions.insert(at, act.SetTemperature(
                step=action.step, rule=action.rule, module=module, celsius=action.celsius,
                preheat=True))
        self._preheat_again()

    def _preheat_again(self) -> None:
        """A module used again later is not switched off in between: its stop becomes the
        start of the next temperature, so that it is ready for the second incubation too.
        Not for the module the plate stands on (it would warm the wells meanwhile)."""
        actions = self.out.actions
        for index, action in enumerate(actions):
            if not isinstance(action, act.StopTemperature) or \
                    self.home_target == f"module:{action.module}":
                continue
            later = next((a for a in actions[index + 1:] if isinstance(a, act.SetTemperature)
                          and a.module == action.module and not a.preheat), None)
            if later is not None:
                actions[index] = act.SetTemperature(
                    step=action.step, rule=action.rule, module=action.module,
                    celsius=later.celsius, preheat=True)

    def _plan_reads(self) -> None:
        """Which moves into an on-deck reader lead to a read that reader can do."""
        commands = self.sequence.commands
        for index, command in enumerate(commands):
            if not isinstance(command, cmd.Trans):
                continue
            target = self._target(command.dest)
            module = self._module(target)
            if module is None or module[0] != "reader":
                continue
            start = next((c for c in commands[index + 1:] if isinstance(c, cmd.AnalyzerStart)),
                         None)
            if start is None:
                continue
            spec = ReadSpec.of(start)
            reason = self._reader_cannot(module[1], spec, self.plan.layout.plate.size)
            if reason:
                self.out.warnings.append(f"step {(command.step or 0) + 1}: {reason}; the plate "
                                         "is read by hand at a pause")
            else:
                self.read_on_deck[index] = spec

    @staticmethod
    def _reader_cannot(module: ModulePlacement, spec: ReadSpec, plate_size: int) -> str:
        if module.plate_sizes and plate_size not in module.plate_sizes:
            return (f"the on-deck reader takes "
                    f"{' or '.join(str(n) for n in module.plate_sizes)}-well plates only, not "
                    f"this {plate_size}-well plate")
        if spec.mode != "absorbance":
            return f"the on-deck reader measures absorbance only, not {spec.mode}"
        # "gain 80", "25 flashes per well": it has no such setting (the side a read comes
        # from means nothing to absorbance, which goes through the plate)
        settings = [s for s in settings_text(spec) if not s.startswith("from the ")]
        if settings:
            return f"the on-deck reader cannot be set to {', '.join(settings)}"
        if spec.temperature_c is not None and spec.temperature_c > 25:
            return f"the on-deck reader holds no temperature ({spec.temperature_c:g} °C)"
        filters = module.wavelengths_nm
        wanted = [w for w in (spec.wavelength_nm, *spec.reference_nm) if w is not None]
        missing = [w for w in wanted if filters and all(abs(w - f) > 0.5 for f in filters)]
        if missing:
            return ("the on-deck reader has no " + ", ".join(f"{w:g}" for w in missing)
                    + " nm filter (it has " + ", ".join(f"{f:g}" for f in filters) + " nm)")
        return ""

    def _place_names(self, message: str) -> str:
        """"reservoir position 3" in a pause: "reagent reservoir A2 (position 3: 3 mL)";
        "reservoir positions 3 and 6" (a reagent in two channels): both named so."""
        def place(position: int, fallback: str) -> str:
            try:
                labware, well = self.backend.position(position)
            except (IndexError, KeyError, ValueError):
                return fallback
            label = self.backend.labware[labware].label or labware
            level = self.levels.get((labware, well), 0.0)  # before its first draw: the load
            amount = f"{level / 1000:.3g} mL" if level >= 1000 else f"{level:.4g} µL"
            return f"{label} {well} (position {position}: {amount})"

        def several(match: re.Match[str]) -> str:
            places = [place(int(n), f"reservoir position {n}")
                      for n in re.findall(r"\d+", match.group(1))]
            return ", ".join(places[:-1]) + f" and {places[-1]}"

        message = re.sub(r"\breservoir positions (\d+(?:, \d+)* and \d+)\b", several, message)
        return re.sub(r"\breservoir position (\d+)\b",
                      lambda m: place(int(m.group(1)), m.group(0)), message)

    def _dark(self, step: int | None) -> bool:
        """Whether ``step`` is an incubation in the dark."""
        steps = self.plan.protocol.instrument
        return step is not None and step < len(steps) and bool(getattr(steps[step], "dark",
                                                                        False))

    @staticmethod
    def _dark_cover() -> str:
        return ("Cover the plate against light with an opaque lid or aluminium foil (the next "
                "incubation is in the dark).")

    def _gripper_lid(self) -> bool:
        """Whether the gripper handles the lid: a lid on the deck, the plate on the robot."""
        return (self.backend.gripper and self.plan.layout.plate.size in self.backend.lids
                and self.plate_at != OFFDECK)

    def _check_here(self, c: cmd.BaseModel, index: int) -> None:
        # plateflow's simulator already refuses pipetting off the pipetting slot; the
        # lowering re-checks so that a mapping error in a platform file is caught here.
        on_module = self._module(self.plate_at) is not None
        # A pipettable module home (the heater-shaker, latched): only while it stands still.
        at_home = self.plate_at == self.home_target and self.shaking is None and (
            self.plan.platform.require_slot(self.plan.platform.home).pipettable)
        if self.plate_at == OFFDECK or (on_module and not at_home):
            raise self.fail(c, index, f"the plate is at {self.plate_at}, not where the "
                            "pipettes reach it")

    def _move(self, c: cmd.BaseModel, index: int, target: str, ref: cmd.SlotRef) -> None:
        if target == self.plate_at:
            return
        step, rule = c.step, c.rule  # type: ignore[attr-defined]
        by_hand_read = isinstance(c, cmd.Trans) and target.startswith("module:reader") and (
            index not in self.read_on_deck)
        if by_hand_read:
            target = OFFDECK  # this read is done by hand: the plate goes to a bench reader
        manual = not self.backend.gripper or OFFDECK in (target, self.plate_at)
        if isinstance(c, cmd.Get):
            message = "Take the plate off the robot."
        elif by_hand_read:
            message = "Take the plate off the robot to a plate reader."
        elif target == OFFDECK:
            message = f"Take the plate off the robot to: {self._fixture(ref)}."
        elif self.plate_at == OFFDECK:
            message = (f"Put the plate back on the robot: {self._fixture(ref)} "
                       f"({self._place(target)}).")
        else:
            message = f"Move the plate to: {self._fixture(ref)} ({self._place(target)})."
        self.emit(act.MovePlate(step=step, rule=rule, target=target, gripper=not manual,
                                message=message if manual else "",
                                prepare_read=self.read_on_deck.get(index)))
        module = self._module(target)
        if module is not None:
            self.out.modules_used.add(module[0])
        self.plate_at = target

    def _place(self, target: str) -> str:
        """A target as the user finds it: a module by its deck slot (``slot 10``)."""
        module = self._module(target)
        return f"slot {module[1].location}" if module is not None else target

    def _heat(self, c: cmd.TempPlateOn, index: int, celsius: float) -> None:
        module = self._module(self.plate_at)
        if module is None and "heating_plate" in self.backend.modules:
            module = ("heating_plate", self.backend.modules["heating_plate"])
        if module is None or not module[1].heats:
            self.pause(c, f"Keep the plate at {celsius:g} °C (an incubator) for the time "
                       "that follows.")
            return
        name, placement = module
        low, high = placement.min_c, placement.max_c
        if (low is not None and celsius < low) or (high is not None and celsius > high):
            room_low, room_high = ROOM_TEMPERATURE_RANGE
            if room_low <= celsius <= room_high and low is not None and celsius < low:
                # A heater that cannot cool stays off: its plate sits at room temperature.
                self.out.warnings.append(
                    f"step {(c.step or 0) + 1}: {celsius:g} °C (room temperature) is below the "
                    f"{placement.load_name}'s {low:g} °C minimum; its heater stays off")
                return
            raise self.fail(c, index, f"{celsius:g} °C is outside the {placement.load_name}'s "
                            f"{low:g} to {high:g} °C")
        self.out.modules_used.add(name)
        self.emit(act.SetTemperature(step=c.step, rule=c.rule, module=name, celsius=celsius))
        self.heating = name

    def _shake_temperature(self, c: cmd.ShakeOn) -> float | None:
        """The temperature of a shaken incubation, read from the structured step.

        SHAKE_ON carries it (``temperature_c``) when the compiler put the plate on a heated
        shaker.  Sequences without it (written elsewhere) fall back to the structured
        step's own temperature; room temperature needs no heating.
        """
        if c.temperature_c is not None:
            return c.temperature_c
        steps = self.plan.protocol.instrument
        if c.step is None or c.step >= len(steps):
            return None
        step = steps[c.step]
        celsius = resolve(getattr(step, "temperature_c", None))
        low, high = ROOM_TEMPERATURE_RANGE
        if celsius is None or low <= celsius <= high:
            return None
        return celsius

    def _shake(self, c: cmd.ShakeOn, index: int, rpm: float) -> None:
        module = self._module(self.plate_at)
        celsius = self._shake_temperature(c)
        if module is None:
            at = f" at {celsius:g} °C" if celsius is not None else ""
            self.pause(c, f"Shake the plate at {rpm:g} rpm{at} for the time that follows.")
            return
        name, placement = module
        if name != "shaker":
            raise self.fail(c, index, f"the plate is on the {placement.load_name}, which "
                            "does not shake")
        if celsius is not None:
            low, high = placement.min_c, placement.max_c
            if not placement.heats or (low is not None and celsius < low) or (
                    high is not None and celsius > high):
                raise self.fail(c, index, f"the {placement.load_name} cannot hold {celsius:g} "
                                "°C while shaking")
            self.emit(act.SetTemperature(step=c.step, rule=c.rule, module=name,
                                         celsius=celsius))
            self.heating = name
        self.out.modules_used.add(name)
        self.emit(act.Shake(step=c.step, rule=c.rule, module=name, rpm=rpm))
        self.shaking = name
