"""What the page shows of a translation: chat turns per attempt and the review before release.

Everything here turns pipeline objects (structured protocol, command sequence,
simulation result, validator verdict) into plain JSON for the page.  No text is
pre-rendered as markup: the page puts every string in with ``textContent``.
"""

from __future__ import annotations

import re
from typing import Any

from pydantic import BaseModel

from plateflow.compile import rule_table
from plateflow.model.command_labels import command_label
from plateflow.model.commands import CommandSequence
from plateflow.model.protocol import ManualStep, Span, StructuredProtocol
from plateflow.model.quantities import Range, format_amount

CONTEXT_CHARS = 160
"""Characters of the source kept on each side of a step's sentence."""

_UNITS = {"volume_ul": "µL", "duration_s": "s", "temperature_c": "°C", "shake_rpm": "rpm",
          "speed_rpm": "rpm", "wavelength_nm": "nm", "excitation_nm": "nm", "emission_nm": "nm"}
_SKIP = {"op", "span", "warnings"}


def _sentence_bounds(line: str, start: int, end: int) -> tuple[int, int]:
    """Widen [start, end) to the sentence around it, at most CONTEXT_CHARS each side."""
    left = max(0, start - CONTEXT_CHARS)
    for stop in (". ", "; ", "\n"):
        cut = line.rfind(stop, left, start)
        if cut != -1:
            left = max(left, cut + len(stop))
    right = min(len(line), end + CONTEXT_CHARS)
    newline = line.find("\n", end, right)
    if newline != -1:
        right = newline
    cut = line.find(". ", end, right)
    if cut != -1:
        right = cut + 1
    return left, right


def source_context(text: str, span: Span | None) -> dict | None:
    """The step's source sentence split as ``before`` / ``match`` / ``after`` for highlighting.

    Accepts offsets into the whole text or into the span's line (whichever
    reproduces ``span.text``); without usable offsets the span's text is searched
    on its line, and failing that shown alone.
    """
    if span is None:
        return None
    lines = text.splitlines()
    line = lines[span.line - 1] if 0 < span.line <= len(lines) else ""
    candidates: list[tuple[str, int, int]] = []
    if 0 <= span.start < span.end <= len(text):
        candidates.append((text, span.start, span.end))
    if 0 <= span.start < span.end <= len(line):
        candidates.append((line, span.start, span.end))
    if span.text:
        found = line.find(span.text)
        if found != -1:
            candidates.append((line, found, found + len(span.text)))
    for source, start, end in candidates:
        if not span.text or source[start:end].strip() == span.text.strip():
            left, right = _sentence_bounds(source, start, end)
            return {"line": span.line, "before": source[left:start], "match": source[start:end],
                    "after": source[end:right]}
    if span.text:
        return {"line": span.line, "before": "", "match": span.text, "after": ""}
    return None


def _value(key: str, value: Any) -> str:
    unit = _UNITS.get(key, "")
    if isinstance(value, (Range, float, int)) and not isinstance(value, bool) and unit:
        return format_amount(value, unit)
    if isinstance(value, Range):
        return format_amount(value, "")
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, list):
        return ", ".join(str(v) for v in value) if value else "–"
    return str(value)


def step_params(step: BaseModel) -> dict[str, str]:
    """The step's parameters as label -> text (hedged values keep their range)."""
    params: dict[str, str] = {}
    fields = type(step).model_fields
    for key, value in step:
        if key in _SKIP or value is None or value == [] or value == "":
            continue
        if isinstance(value, bool) and key in fields and value == fields[key].default:
            continue  # an unset flag (dark: no, from layout: no) says nothing
        label = key.removesuffix("_ul").removesuffix("_s").removesuffix("_c")
        label = label.removesuffix("_rpm").removesuffix("_nm").replace("_", " ")
        params[label] = _value(key, value)
    return params


def step_summary(step: BaseModel) -> str:
    """One line for a step, e.g. ``100 µL TMB substrate → all``."""
    data = dict(step)
    op = data.get("op")
    volume = data.get("volume_ul")
    amount = format_amount(volume, "µL") if volume is not None else ""
    target = data.get("target", "")
    where = target if isinstance(target, str) else f"{len(target)} wells"
    if op == "dispense":
        liquid = "the layout's liquids" if data.get("from_layout") else data.get("reagent", "")
        return f"{amount} {liquid} → {where}".strip()
    if op == "transfer":
        return f"{amount} {data.get('reagent') or ''} between wells".strip()
    if op == "remove":
        return f"empty {where}" + (f" ({amount})" if amount else "")
    if op == "wash":
        return f"{data.get('repeats', 1)}× {amount} {data.get('reagent', '')} → {where}".strip()
    if op in ("incubate", "shake"):
        parts = [format_amount(data.get("duration_s"), "s")]
        if data.get("temperature_c") is not None:
            parts.append(format_amount(data["temperature_c"], "°C"))
        speed = data.get("shake_rpm") or data.get("speed_rpm")
        if speed is not None:
            parts.append(format_amount(speed, "rpm"))
        if data.get("covered"):
            parts.append("covered")
        if data.get("dark"):
            parts.append("in the dark")
        return ", ".join(parts)
    if op == "read":
        wavelength = data.get("wavelength_nm")
        return f"{data.get('mode', '')} " + (format_amount(wavelength, "nm") if wavelength else "")
    if op == "lid":
        return f"lid {data.get('action')}"
    if op == "hand":  # the robot pauses for it
        return f"by hand: {data.get('instruction', '')}"
    return str(op)


def manual_view(steps: list[ManualStep]) -> list[dict]:
    return [{"text": m.text, "section": m.section} for m in steps]


def reservoirs_view(protocol: StructuredProtocol) -> list[dict]:
    """The reservoir loading the user does (a MANUAL task): position, reagent, role."""
    return [{"position": r.reservoir, "reagent": r.reagent, "role": r.role}
            for r in protocol.reservoirs]


def finding_view(finding: Any) -> dict:
    """A validator finding for the page (location as people read it: 1-based)."""
    step = finding.location.step
    return {
        "criterion": finding.criterion, "severity": finding.severity,
        "location": str(finding.location), "message": finding.message,
        "fix": finding.fix, "source": finding.source,
        "check": getattr(finding, "check", ""),
        "step_number": step + 1 if step is not None else None,
        "line": finding.location.line, "wells": list(getattr(finding.location, "wells", [])),
    }


def verification_view(record: Any) -> dict:
    """The run's outcome for the review: VERIFIED / NEEDS REVIEW / REFUSED, the warnings
    an approval must acknowledge, and the assay family the checks used."""
    from plateflow.loop.outcome import record_outcome, releasable, warnings_of

    outcome = record_outcome(record)
    final = record.final
    notes = final.verdict.notes if final is not None and final.verdict is not None else []
    family = next((n.split(": ", 1)[1] for n in notes if n.startswith("assay family")), "")
    return {"outcome": outcome.value, "label": outcome.label, "family": family,
            "to_acknowledge": warnings_of(record), "acknowledged": list(record.acknowledged),
            "releasable": releasable(record)}


def assumptions_view(sequence: CommandSequence | None) -> list[dict]:
    """What the compiler chose where the text is silent or the platform cannot do it as
    written (``sequence.assumptions``), for the review beside the verdict."""
    if sequence is None:
        return []
    return [{"step": a.step, "parameter": a.parameter, "source": a.source,
             "message": a.message} for a in sequence.assumptions]


def simulation_view(simulation: Any, sequence: CommandSequence | None) -> dict | None:
    if simulation is None:
        return None
    rejection = simulation.rejection
    return {
        "ok": simulation.ok,
        "commands": len(sequence.commands) if sequence else simulation.commands_run,
        "rejection": None if rejection is None else {
            "index": rejection.index, "op": rejection.op, "reason": rejection.reason,
            "step": rejection.step,
        },
    }


def commands_by_step(sequence: CommandSequence | None) -> dict[int | None, list[dict]]:
    """The command block of each instrument step (``None``: set-up commands of no step)."""
    blocks: dict[int | None, list[dict]] = {}
    if sequence is None:
        return blocks
    for index, command in enumerate(sequence.commands):
        blocks.setdefault(command.step, []).append(
            {"index": index, "op": command.op, "label": command_label(command),
             "rule": command.rule})
    return blocks


def steps_view(text: str, protocol: StructuredProtocol | None,
               sequence: CommandSequence | None) -> list[dict]:
    """Every instrument step: source sentence, parameters, warnings, command block."""
    if protocol is None:
        return []
    blocks = commands_by_step(sequence)
    rows = {row.step: row for row in rule_table(protocol, sequence)} if sequence else {}
    return [
        {"index": i, "op": step.op, "summary": step_summary(step), "params": step_params(step),
         "warnings": list(step.warnings), "source": source_context(text, step.span),
         "commands": blocks.get(i, []),
         "trigger": rows[i].trigger if i in rows else "",
         "rules": rows[i].rules if i in rows else []}
        for i, step in enumerate(protocol.instrument)
    ]


def instrument_view(protocol: StructuredProtocol) -> list[dict]:
    return [{"index": i, "op": s.op, "summary": step_summary(s)}
            for i, s in enumerate(protocol.instrument)]


BY_HAND_SOURCE = "samples by hand"
"""``Assumption.source`` the compiler gives a dispense a person does (compile/manual.py)."""


def by_hand_view(sequence: CommandSequence | None) -> dict:
    """What a person pipettes in a run the robot cannot do alone: the messages (a banner and
    lines of "Manual steps (yours)") and the liquids with their wells and volumes (for the
    bill of materials), from the preloaded wells and the pauses' additions."""
    if sequence is None:
        return {"steps": [], "liquids": []}
    steps = [{"step": a.step, "message": a.message} for a in sequence.assumptions
             if a.source == BY_HAND_SOURCE]
    totals: dict[str, dict] = {}

    def add(liquid: str, well: str, volume: float) -> None:
        item = totals.setdefault(liquid, {"liquid": liquid, "wells": 0, "volume_ul": 0.0})
        item["wells"] += 1
        item["volume_ul"] += volume

    for well, volume in sequence.preloaded.items():
        liquid = sequence.preloaded_liquids.get(well)
        if liquid:  # a plain preloaded volume (no liquid named) is not a person's pipetting
            add(liquid, well, volume)
    for command in sequence.commands:
        for item in getattr(command, "adds", None) or []:
            add(item.liquid, item.well, item.volume_ul)
    def natural(item: dict) -> list:  # "sample S2" before "sample S10"
        return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", item["liquid"])]

    return {"steps": steps, "liquids": sorted(totals.values(), key=natural)}


def well_history(record: Any, well: str) -> dict:
    """One well of a run for the review's inspector: what the layout puts there and every
    liquid it receives or loses over the run (the simulator's ledger), one line per step,
    kind and liquid, in run order (step None: in the plate before the run).  ``by_hand``
    marks what a person pipettes (a named liquid in the plate before the run, or an
    addition during a pause)."""
    layout = record.layout
    name = layout.plate.normalize(well)  # LayoutError names a well off the plate
    item = layout.get(name)
    final = record.final
    protocol = final.protocol if final else None
    sequence = final.sequence if final else None
    simulation = final.simulation if final else None
    ledger = simulation.wells.get(name) if simulation is not None else None
    lines: dict[tuple, dict] = {}
    for entry in ledger.entries if ledger is not None else []:
        command = sequence.commands[entry.index] if (
            sequence is not None and 0 <= entry.index < len(sequence.commands)) else None
        # A volume in the plate before the run is a person's work only when it is a named
        # liquid (standards, samples by hand); a plain one is what an earlier stage left.
        by_hand = (entry.index < 0 and sequence is not None
                   and name in sequence.preloaded_liquids) or (
                       command is not None and command.op == "PAUSE")
        key = (entry.step, entry.kind, entry.liquid, by_hand)
        line = lines.get(key)
        if line is None:
            op = ""
            if protocol is not None and entry.step is not None \
                    and 0 <= entry.step < len(protocol.instrument):
                op = protocol.instrument[entry.step].op
            line = lines[key] = {
                "step": None if entry.step is None else entry.step + 1, "op": op,
                "kind": entry.kind, "liquid": entry.liquid, "volume_ul": 0.0, "times": 0,
                "by_hand": by_hand, "first_command": entry.index + 1 if entry.index >= 0 else None}
        line["volume_ul"] = round(line["volume_ul"] + entry.volume_ul, 6)
        line["times"] += 1
    return {
        "well": name,
        "role": item.role.value if item is not None else "empty",
        "liquid": item.liquid() if item is not None else "",
        "level": item.level if item is not None else None,
        "concentration": item.concentration if item is not None else None,
        "concentration_text": item.concentration_text() if item is not None else None,
        "dilution": item.dilution if item is not None else None,
        "sample": item.sample if item is not None else None,
        "replicate": item.replicate if item is not None else None,
        "group": item.group if item is not None else None,
        "simulated": simulation is not None,
        "final_volume_ul": ledger.final_volume_ul if ledger is not None else 0.0,
        "contents": dict(ledger.contents) if ledger is not None else {},
        "movements": list(lines.values()),
    }
