"""Execution-order rules, checked without a model.

On the structured protocol: no read before the incubation it needs (an incubation
after the last read means the plate was measured before the reaction ran).

On the command sequence (a light fold that tracks only what these rules need):
commands of a step never come before commands of an earlier step; a head is selected
and tips are installed before any aspirate, dispense or mix; the plate stands where a
command needs it (pipetting on a pipettable slot of the liquid handler's deck, shaking
on the shaker, reading in the reader; a move starts where the plate is); and a wash
empties a well before it fills it again.  The simulator checks physics (volumes,
capacities, tips left); these rules name ordering mistakes as such.
"""

from __future__ import annotations

from plateflow.model.commands import CommandSequence, PlateWells, SlotRef
from plateflow.model.platform import Platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.validate.command_index import CommandIndex, command_index
from plateflow.validate.findings import Finding, Location

_LIQUID_OPS = {"ASPIRATE", "DISPENSE", "MIX"}


def check_step_order(protocol: StructuredProtocol) -> list[Finding]:
    """Structured-level order rules."""
    steps = protocol.instrument
    reads = [i for i, s in enumerate(steps) if s.op == "read"]
    if not reads:
        return []
    last_read = reads[-1]
    findings = []
    for j, step in enumerate(steps):
        if step.op == "incubate" and j > last_read:
            findings.append(Finding(
                criterion="execution_order",
                location=Location(step=last_read),
                message=f"the plate is read at step [{last_read + 1}] before the incubation "
                        f"at step [{j + 1}], so it would be measured before the reaction ran",
                fix=f"move the read after step [{j + 1}]",
            ))
            break
    return findings


def _slot(ref: SlotRef) -> str:
    return f"{ref.deck}/{ref.slot}"


def check_command_order(sequence: CommandSequence, platform: Platform,
                        protocol: StructuredProtocol | None = None,
                        index: CommandIndex | None = None) -> list[Finding]:
    """Command-level order rules (see the module doc); one finding per rule at most
    (``index``: the plan's :class:`CommandIndex`, built here when not given)."""
    findings: list[Finding] = []
    seen_rules: set[str] = set()

    def report(rule: str, index: int, step: int | None, message: str, fix: str) -> None:
        if rule in seen_rules:
            return
        seen_rules.add(rule)
        findings.append(Finding(criterion="execution_order",
                                location=Location(command=index, step=step),
                                message=message, fix=fix))

    handler_deck = platform.handlers.liquid_handler.deck
    pipettable = {_slot(SlotRef(deck=handler_deck, slot=s.name))
                  for s in platform.decks[handler_deck].slots if s.pipettable}
    pipettable.add(_slot(platform.home))
    shaker = _slot(platform.modules.shaker.slot)
    reader = _slot(platform.modules.reader.slot)
    wash_steps = {i for i, s in enumerate(protocol.instrument) if s.op == "wash"} \
        if protocol is not None else set()

    plate: str | None = _slot(platform.home)  # None while the transporter holds it
    head_selected = False
    tips = False
    volume: dict[str, float] = dict(sequence.preloaded)
    last_step = -1
    # A removal over cells alternates with the addition right after it (compile/removal.py),
    # and so does a wash's last emptying (compile/wash_handoff.py), so their commands may
    # come back after that addition's: the one interleaving allowed.
    rule_steps = (index or command_index(sequence)).rule_steps
    removals = set().union(*(rule_steps.get(rule, ()) for rule in ("2.2 remove", "2.3 wash")))
    wash_touched: dict[int, set[str]] = {}

    plate_ok = plate in pipettable  # where the plate stands now can be pipetted
    touched: set[str] | None = None  # the wells wash step ``touched_step`` reached so far
    touched_step: int | None = None
    for index, command in enumerate(sequence.commands):
        fields = command.__dict__  # the fields themselves: a model's getattr costs more
        op = fields["op"]
        step = fields["step"]
        if step is not None and step != last_step:  # the same step again changes nothing
            if step < last_step and not (step in removals and last_step == step + 1):
                report("monotonic", index, step,
                       f"command #{index + 1} ({op}) belongs to step [{step + 1}] but comes "
                       f"after commands of step [{last_step + 1}]",
                       "keep each step's commands together, in step order")
            last_step = max(last_step, step)
        if op in _LIQUID_OPS:  # nearly every command of a plan: first
            if not tips:
                report("tips", index, step, f"command #{index + 1} ({op}) handles liquid with "
                       "no tips installed", "INSTALL tips before aspirating or dispensing")
            location = fields["location" if op == "MIX" else (
                "source" if op == "ASPIRATE" else "dest")]
            if isinstance(location, PlateWells):
                if not plate_ok:
                    report("plate", index, step, f"command #{index + 1} ({op}) pipettes into "
                           f"the plate while it is on {plate or 'the transporter'}",
                           f"move the plate back to {_slot(platform.home)} first")
                if step != touched_step:  # the wells the wash step reached so far
                    touched_step = step
                    touched = wash_touched.setdefault(step, set()) \
                        if step in wash_steps else None
                full = _pour(op, fields["volume_ul"], location.wells, volume, touched)
                if full is not None:
                    well, held = full
                    report("wash", index, step,
                           f"wash step [{step + 1}] fills well {well} (command #{index + 1}) "
                           f"while it still holds {held:g} µL",
                           "empty the wells (aspirate to waste) before the first fill of a "
                           "wash")
            continue
        if op in ("SELECT_4_CHANNEL", "SELECT_1_CHANNEL", "SELECT_HEAD"):
            head_selected = True
        elif op == "INSTALL":
            if not head_selected:
                report("head", index, step, f"command #{index + 1} installs tips before any "
                       "head is selected", "select a head (SELECT_4_CHANNEL or SELECT_1_CHANNEL) "
                       "first")
            tips = True
        elif op == "EJECT":
            tips = False
        elif op in ("TRANS", "GET"):
            source = _slot(command.source)  # type: ignore[attr-defined]
            if plate != source:
                where = plate or "the transporter"
                report("move", index, step, f"command #{index + 1} ({op}) takes the plate from "
                       f"{source}, but it is on {where}",
                       f"move it from {where} instead, or bring it to {source} first")
            plate = _slot(command.dest) if op == "TRANS" else None  # type: ignore[attr-defined]
            plate_ok = plate in pipettable
        elif op == "PUT":
            plate = _slot(command.dest)  # type: ignore[attr-defined]
            plate_ok = plate in pipettable
        elif op == "SHAKE_ON" and plate != shaker:
            report("shake", index, step, f"command #{index + 1} starts the shaker while the "
                   f"plate is on {plate or 'the transporter'}",
                   f"move the plate to {shaker} before SHAKE_ON")
        elif op == "ANALYZER_START" and plate != reader:
            report("read", index, step, f"command #{index + 1} starts the reader while the "
                   f"plate is on {plate or 'the transporter'}",
                   f"move the plate into {reader} before ANALYZER_START")
    return findings


def _pour(op: str, amount: float, wells: list[str], volume: dict[str, float],
          touched: set[str] | None) -> tuple[str, float] | None:
    """Follow one liquid command's effect (``op`` of ``amount`` µL a well) on the wells'
    volumes; ``touched`` (the wells a
    wash step reached so far, None outside a wash) gives back the first well a wash's
    first fill finds still holding liquid, with what it holds (one finding per rule: the
    first is the one reported).  One pass per command over its wells, with the per-op
    work decided once (a 1536-well plan runs tens of thousands of these)."""
    full = None
    if op == "DISPENSE":
        added = amount
        if touched is None:
            for well in wells:
                volume[well] = volume.get(well, 0.0) + added
            return None
        for well in wells:
            held = volume.get(well, 0.0)
            if full is None and well not in touched and held > 1e-6:
                full = (well, held)
            touched.add(well)
            volume[well] = held + added
    elif op == "ASPIRATE":
        taken = amount
        if touched is not None:
            touched.update(wells)
        for well in wells:
            left = volume.get(well, 0.0) - taken
            volume[well] = left if left > 0.0 else 0.0
    elif touched is not None:  # MIX in a wash: the wells count as reached
        touched.update(wells)
    return full
