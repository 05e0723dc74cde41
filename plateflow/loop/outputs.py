"""Writing a run's results to a folder, verified or plainly marked as not verified.

A releasable run (VERIFIED, or NEEDS REVIEW with every warning acknowledged) writes
into ``DIR``; any other run writes into ``DIR/unverified/`` with
a ``NOT_VERIFIED.txt`` notice and every file headed "NOT VERIFIED", so nothing
unverified can be mistaken for a releasable result.  Results of an earlier run with
the other status are removed from the folder first (only files of ours, by name),
so a folder never holds a verified result next to a newer failure.  Every file is
written atomically; ``run.json`` (the manifest) is written last.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from pydantic import BaseModel

from plateflow.fileio import write_atomic
from plateflow.gcpause import gc_paused
from plateflow.loop.outcome import record_outcome, releasable, warnings_of
from plateflow.loop.record import AttemptRecord, RunRecord
from plateflow.model.command_labels import command_labels
from plateflow.model.commands import CommandSequence
from plateflow.model.layout import PlateLayout
from plateflow.model.loading_order import fill_note
from plateflow.model.outcome import Outcome
from plateflow.model.protocol import StructuredProtocol
from plateflow.model.shared_json import sequence_json
from plateflow.simulate.result import SimulationResult
from plateflow.simulate.summary import dry_line

OUTPUT_FILES = ("structured.json", "structured.txt", "commands.json", "commands.txt",
                "validation.json", "bom.json", "bom.txt", "run.json", "NOT_VERIFIED.txt")
UNVERIFIED_DIR = "unverified"


@dataclass
class WrittenOutputs:
    folder: Path
    verified: bool
    files: list[Path] = field(default_factory=list)


def _banner(record: RunRecord) -> str:
    outcome = record_outcome(record)
    if outcome is Outcome.VERIFIED:
        return f"# plateflow run {record.id}: VERIFIED ({record.outcome})\n"
    if outcome is Outcome.NEEDS_REVIEW:
        count = len(warnings_of(record))
        state = "acknowledged" if releasable(record) else "not acknowledged"
        verified = "" if releasable(record) else " (NOT VERIFIED)"
        return (f"# plateflow run {record.id}: NEEDS REVIEW{verified} - {count} warning(s), "
                f"{state}; "
                "read the Review section of structured.txt before running it\n")
    return (f"# plateflow run {record.id}: REFUSED - NOT VERIFIED ({record.outcome}) - do not "
            "run this "
            "on a robot\n")


def review_text(record: RunRecord) -> str:
    """The findings and assumptions of the final attempt, for people (1-based steps)."""
    final = record.final
    if final is None:
        return ""
    lines = [f"Review: {record_outcome(record).label}"]
    notes = final.verdict.notes if final.verdict else []
    lines += [f"  {n}" for n in notes if n.startswith("assay family")]
    for severity, title in (("error", "Errors"), ("warning", "Warnings (acknowledge each)")):
        items = [f for f in final.findings if f.severity == severity]
        if items:
            lines.append(f"{title}:")
            lines += [f"  - {f.line()}" for f in items]
    if record.user_values:
        lines.append("Values you gave (not in the text):")
        lines += [f"  - {v}" for v in record.user_values]
    assumed = [n for n in notes if n.startswith("assumption")]
    if assumed:
        lines.append("Assumptions (values the text leaves out):")
        lines += [f"  - {n}" for n in assumed]
    said = final.protocol.all_warnings() if final.protocol is not None else []
    if said:  # the steps' own too ("volume not stated: using the previous wash's volume")
        lines.append("Parse warnings:")
        lines += [f"  - {w}" for w in said]
    unused = [n for n in notes if n.startswith("not used")]
    if unused:
        lines.append("Quantities of notes and MANUAL items no step uses:")
        lines += [f"  - {n}" for n in unused]
    lines += _reservoir_places(final)
    return "\n".join(lines) + "\n"


def _reservoir_places(final: AttemptRecord) -> list[str]:
    """Where each reservoir of the mapping stands on this platform's deck: "Reservoir 2" is a
    position number, which an OT-2 script fills as "reagent reservoir A1" (bom.txt, the script
    and the App say the place; a person who reads only this file must find it too)."""
    sim, protocol = final.simulation, final.protocol
    if sim is None or protocol is None or not protocol.reservoirs:
        return []
    places = [(r.reservoir, load.place, r.reagent) for r in protocol.reservoirs
              if (load := sim.bill_of_materials.load_for(r.reservoir)) is not None
              and load.place and not load.sample_well]
    if not places:
        return []
    platform = final.sequence.platform if final.sequence is not None else "this platform"
    return [f"Where the reservoirs stand on the deck ({platform}; volumes in bom.txt):"] + [
        f"  - Reservoir {n}: {place} ({reagent})" for n, place, reagent in places]


def _tagged(protocol: StructuredProtocol) -> str | None:
    try:
        from plateflow.model.render import render_tagged
    except ImportError:
        return None
    return render_tagged(protocol, numbered=True)  # the numbers messages name steps by


def rule_trace(protocol: StructuredProtocol | None, sequence: CommandSequence) -> str:
    """The assumptions, the rule-assignment table (when there is a protocol) and the
    numbered commands.

    The assumptions come first, so nobody reads (or runs) the commands without seeing
    what the compiler chose where the text is silent or the platform cannot do it as
    written.
    """
    from plateflow.compile import format_assumptions

    parts: list[str] = []
    assumptions = format_assumptions(sequence)
    if assumptions:
        parts += [assumptions, ""]
    if protocol is not None:
        try:
            from plateflow.compile import format_rule_table, rule_table

            parts += ["Rule assignment", format_rule_table(rule_table(protocol, sequence)), ""]
        except (ImportError, NotImplementedError):
            pass
    commands = sequence.commands
    parts.append(f"Commands ({len(commands)}; #, step, rule, command)")
    # A command the compiler emitted again is one object (compile/context.py): each
    # distinct one has its line after the number made once (the list holds them alive),
    # and the step and rule columns, repeated over thousands of lines, once per pair.
    distinct = {id(command): command for command in commands}
    middle: dict[tuple[int | None, str], str] = {}
    lines: dict[int, str] = {}
    for key_id, command, label in zip(distinct, distinct.values(),
                                      command_labels(distinct.values()), strict=True):
        fields = command.__dict__  # the fields themselves: a model's getattr costs more
        key = (fields["step"], fields["rule"])
        columns = middle.get(key)
        if columns is None:
            step = f"[{key[0] + 1}]" if key[0] is not None else "[-]"
            columns = middle[key] = f"  {step:>5}  {key[1] or '-':<14} "
        lines[key_id] = columns + label
    parts += [f"{index:>5}{lines[id(command)]}" for index, command in enumerate(commands, 1)]
    return "\n".join(parts) + "\n"


def _wells(wells: list[str]) -> str:
    """``B2, B3`` or, past six wells, ``B2 ... G11 (60 wells)``."""
    if len(wells) <= 6:
        return ", ".join(wells)
    return f"{wells[0]} ... {wells[-1]} ({len(wells)} wells)"


def bom_text(simulation: SimulationResult, digest: str = "",
             layout: PlateLayout | None = None,
             protocol: StructuredProtocol | None = None,
             sequence: CommandSequence | None = None) -> str:
    """The bill of materials as a table: what to load where, calibrants with their
    concentrations from ``layout`` (highest first, as the compiler placed them), reagents
    with the strength the text makes them to (``protocol``'s reservoir map); ``sequence``
    names the pauses the empty-well time does not count."""
    bom = simulation.bill_of_materials
    lines = ["Bill of materials", ""]
    if digest:  # the same digest as the review and every robot script of this plan
        lines += [f"Plan digest: {digest}", ""]
    strengths = {r.reagent.lower(): r.strength for r in (protocol.reservoirs if protocol
                                                         else []) if r.strength}
    names = [(layout.described(load.liquid) if layout is not None else load.liquid)
             + (f" ({strengths[load.liquid.lower()]})" if load.liquid.lower() in strengths
                else "") for load in bom.reservoirs]
    width = max([len("Liquid"), *map(len, names)])
    place = max([len("Where"), *(len(load.place) for load in bom.reservoirs)])
    lines.append(f"Position  {'Where':<{place}}  {'Liquid':<{width}}  Load (µL)  Drawn (µL)"
                 "  Dead (µL)")
    for load, liquid in zip(bom.reservoirs, names, strict=True):
        late = (f"  load at the pause before its step ({load.loaded_at_pause})"
                if load.loaded_at_pause else "")
        lines.append(f"{load.position:>8}  {load.place:<{place}}  {liquid:<{width}}  "
                     f"{load.load_ul:>9.0f}  {load.drawn_ul:>10.0f}  "
                     f"{load.dead_volume_ul:>9.0f}{late}")
    note = fill_note([load.place for load in bom.reservoirs if load.sample_well])
    if note:  # the order of the tubes, said once (issue 15: a rack loads 1, 2, 3 ...)
        lines += ["", note]
    if bom.plate_start:  # the plate as it must go onto the deck
        lines += ["", "Plate at the start (prepared before the run):"]
        lines += [f"  {load.volume_ul:g} µL/well {load.liquid}: {_wells(load.wells)}"
                  for load in bom.plate_start]
    lines.append("")
    for tip, count in bom.tips.items():  # each type with the racks a robot script loads
        racks = bom.tip_racks.get(tip)
        lines.append(f"Tips: {count} x {tip}" + (f" ({racks})" if racks else ""))
    lines.append(f"Solution waste: {bom.solution_waste_ul:.0f} µL")
    lines.append(f"Estimated run time: {simulation.estimated_time_s / 60:.1f} min")
    if simulation.longest_empty_well:  # what the scientist checks for washes and cells
        lines.append(dry_line(simulation, sequence))
    return "\n".join(lines) + "\n"


def validation_report(record: RunRecord) -> dict:
    def one(attempt: AttemptRecord) -> dict:
        return {
            "attempt": attempt.number, "passed": attempt.passed,
            "failed_stage": attempt.failed_stage, "error": attempt.error,
            "schema_failures": attempt.schema_failures,
            "findings": [_finding_json(f) for f in attempt.findings],
            "validators": attempt.verdict.validators if attempt.verdict else [],
            "notes": attempt.verdict.notes if attempt.verdict else [],
            "latency_s": attempt.latency.model_dump(),
            "feedback_given": attempt.feedback,
        }

    return {"run_id": record.id, "passed": record.passed, "outcome": record.outcome,
            "verification": record_outcome(record).value,
            "acknowledged": record.acknowledged,
            "parser": record.parser, "validator": record.validator, "error": record.error,
            "notes": record.notes, "attempts": [one(a) for a in record.attempts]}


def _finding_json(finding) -> dict:  # noqa: ANN001 - a Finding
    """A finding with its step and command also counted from 1, as the listings print."""
    data = finding.model_dump(mode="json")
    where = data["location"]
    where["step_number"] = where["step"] + 1 if where.get("step") is not None else None
    where["command_number"] = (where["command"] + 1 if where.get("command") is not None
                               else None)
    return data


def _json_bytes(model: BaseModel) -> bytes:
    """``model.model_dump_json(indent=2) + "\\n"`` as the UTF-8 bytes pydantic writes: the
    same file without decoding the JSON to a str and encoding it again (commands.json of a
    1536-well plan is 6.5 MB)."""
    return type(model).__pydantic_serializer__.to_json(model, indent=2) + b"\n"


def _clear(folder: Path) -> None:
    for name in OUTPUT_FILES:
        (folder / name).unlink(missing_ok=True)


def write_outputs(record: RunRecord, out_dir: Path, store_path: Path | None = None
                  ) -> WrittenOutputs:
    """Write the final attempt's results (see the module doc); returns what was written."""
    with gc_paused():  # tens of thousands of listing lines, no cycles: plateflow.gcpause
        return _write_outputs(record, out_dir, store_path)


def _write_outputs(record: RunRecord, out_dir: Path, store_path: Path | None
                   ) -> WrittenOutputs:
    out_dir = Path(out_dir)
    released = releasable(record)
    target = out_dir if released else out_dir / UNVERIFIED_DIR
    if released:
        stale = out_dir / UNVERIFIED_DIR
        if stale.is_dir():
            _clear(stale)
            if not any(stale.iterdir()):
                stale.rmdir()
    elif out_dir.is_dir():
        _clear(out_dir)
    if target.is_dir():
        _clear(target)
    written = WrittenOutputs(folder=target, verified=released)
    banner = _banner(record)

    def put(name: str, text: str | bytes) -> None:
        path = target / name
        write_atomic(path, text)
        written.files.append(path)

    final = record.final
    if not released:
        what = ("has warnings nobody acknowledged" if record.passed
                else "did not pass validation")
        put("NOT_VERIFIED.txt", banner + f"\nThis run {what}"
            + (f" ({record.error})" if record.error else "") + ".\nThe files here show the "
            "last attempt for review only. See validation.json for the findings.\n")
    if final is not None and final.protocol is not None:
        put("structured.json", _json_bytes(final.protocol))
        tagged = _tagged(final.protocol)
        if tagged is not None:
            put("structured.txt", banner + "\n" + tagged.rstrip() + "\n\n"
                + review_text(record))
    if final is not None and final.sequence is not None:
        # as _json_bytes writes it, each repeated command object once (model/shared_json)
        put("commands.json", sequence_json(final.sequence, indent=2) + b"\n")
        put("commands.txt", banner + "\n" + rule_trace(final.protocol, final.sequence))
    if final is not None and final.simulation is not None:
        sim = final.simulation
        put("bom.json", json.dumps({
            "verified": released,
            "bill_of_materials": sim.bill_of_materials.model_dump(mode="json"),
            "estimated_time_s": sim.estimated_time_s,
        }, indent=2, ensure_ascii=False) + "\n")
        put("bom.txt", banner + "\n" + bom_text(
            sim, final.sequence.digest() if final.sequence is not None else "", record.layout,
            final.protocol, final.sequence))
    put("validation.json", json.dumps(validation_report(record), indent=2,
                                      ensure_ascii=False) + "\n")
    manifest = {
        "run_id": record.id, "verified": released, "outcome": record.outcome,
        "verification": record_outcome(record).value,
        "created_at": record.created_at, "finished_at": record.finished_at,
        "protocol_name": record.protocol_name, "protocol_sha256": record.protocol_sha256,
        "parser": record.parser, "validator": record.validator, "mapping": record.mapping,
        "platform": record.platform, "store": str(store_path) if store_path else None,
        "files": [p.name for p in written.files] + ["run.json"],
    }
    put("run.json", json.dumps(manifest, indent=2, ensure_ascii=False) + "\n")
    return written
