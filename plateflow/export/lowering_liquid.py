"""The liquid half of the lowering: aspirations, dispenses and mixes on the robot.

:class:`LiquidLowering` is mixed into the lowering walk (:mod:`plateflow.export.lowering`).
Each aspirate and dispense is tagged with its liquid-handling kind
(``export/liquid_handling.yaml``), decided as the plan's clock decides it
(:mod:`plateflow.simulate.clock`), so that the script does what the plan timed:

* a source liquid by its name; the wells' contents emptied into the waste as ``emptying``
  (``emptying_cells`` over cells);
* a dispense into wells that hold cells as ``onto_cells`` (slow, against the wall),
  whatever the tips hold;
* the aspiration that empties its wells draws the kind's margin more (``air_ul``), within
  the tip's room, and the dispense into the waste after it lets that out again.  Once the
  well is empty the margin is air: the compiled sequence, plateflow's simulator and every
  ledger count only the liquid.
"""

from __future__ import annotations

from plateflow.compile import rules
from plateflow.export import actions as act
from plateflow.export.actions import PLATE
from plateflow.export.handling import DEFAULT_KIND, EMPTYING, EMPTYING_CELLS
from plateflow.model import commands as cmd
from plateflow.model.handling import ONTO_CELLS, PlateLevels, drop_hangs


class LiquidLowering:
    """Aspirate, dispense and mix commands of :class:`plateflow.export.lowering._Lowering`."""

    def _start_liquids(self) -> None:
        self.plate_levels = PlateLevels(self.sequence.preloaded)
        self.air: dict[str, float] = {}
        """Pipette -> µL of air it drew beyond an emptied well (let out at the waste)."""

    def _tip_room(self, name: str) -> float:
        """The µL a tip of pipette ``name`` holds (its own maximum or the set's tips)."""
        spec = next(p for p in self.plan.pipettes.pipettes if p.name == name)
        return min(spec.max_ul, self.plan.pipettes.tip_capacity_ul)

    def _aspirate(self, c: cmd.Aspirate, index: int, channels: int) -> None:
        spec = self.pipette(channels, index)
        step, rule = c.step, c.rule
        self._check_here(c, index)
        air = 0.0
        if isinstance(c.source, cmd.ReservoirPosition):
            labware, wells = self._source(c, index, c.source.position, channels, c.volume_ul)
            kind = self.handling.kind_of(
                self.sequence.reservoirs.get(c.source.position, c.liquid))
        elif isinstance(c.source, cmd.PlateWells):
            labware, wells = PLATE, self._plate_wells(c, index, c.source.wells, channels)
            emptied = self.plate_levels.take(wells, c.volume_ul)
            emptying = rule in (rules.REMOVE, rules.WASH)  # out of the wells, to waste
            kind = (EMPTYING_CELLS if set(c.source.wells) & self.over_cells else EMPTYING) \
                if emptying else DEFAULT_KIND
            if emptying and emptied:  # the last of it: a margin more, air once it is empty
                air = self.handling.air_ul(kind, c.volume_ul, self._tip_room(spec.name))
        else:
            raise self.fail(c, index, "cannot aspirate from the solution waste")
        self.holding[spec.name] = kind
        self.air[spec.name] = air
        self.emit(act.Aspirate(step=step, rule=rule, pipette=spec.name, labware=labware,
                               wells=wells, volume_ul=c.volume_ul, kind=kind, air_ul=air))

    def _dispense(self, c: cmd.Dispense, index: int, channels: int) -> None:
        spec = self.pipette(channels, index)
        self._check_here(c, index)
        held = self.holding.get(spec.name, DEFAULT_KIND)
        air = 0.0
        if isinstance(c.dest, cmd.PlateWells):
            labware, wells = PLATE, self._plate_wells(c, index, c.dest.wells, channels)
            self.plate_levels.add(wells, c.volume_ul)
            kind = self.handling.dispense_kind(held, bool(set(wells) & self.over_cells))
        elif isinstance(c.dest, cmd.SolutionWaste):
            labware, well = self._waste(c, c.volume_ul, channels)
            wells = (well,) * channels
            kind, air = held, self.air.pop(spec.name, 0.0)  # the margin goes out with it
        else:
            raise self.fail(c, index, "dispensing into a reservoir would contaminate it")
        # Into the waste from its top too: emptying tips stay out of what it collects.
        above = c.above or isinstance(c.dest, cmd.SolutionWaste)
        # A drop too small to fall off the tip, dispensed in contact: at the bottom.
        contact = (labware == PLATE and not above and kind != ONTO_CELLS
                   and drop_hangs(c.volume_ul, self._tip_room(spec.name),
                                  self.plan.layout.plate.size))
        self.emit(act.Dispense(step=c.step, rule=c.rule, pipette=spec.name, labware=labware,
                               wells=wells, volume_ul=c.volume_ul, above=above, kind=kind,
                               air_ul=air, touch_off=c.touch_off, contact=contact))

    def _mix(self, c: cmd.Mix, index: int, channels: int) -> None:
        spec = self.pipette(channels, index)
        self._check_here(c, index)
        wells = self._plate_wells(c, index, c.location.wells, channels)
        self.emit(act.Mix(step=c.step, rule=c.rule, pipette=spec.name, labware=PLATE,
                          wells=wells, volume_ul=c.volume_ul, cycles=c.cycles))
