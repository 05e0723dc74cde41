"""Writing a run's results to a folder, verified or plainly marked as not verified.

A passing run writes into ``DIR``; a failing one writes into ``DIR/unverified/`` with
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

from plateflow.fileio import write_atomic
from plateflow.loop.record import AttemptRecord, RunRecord
from plateflow.model.commands import CommandSequence, command_label
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate.result import SimulationResult

OUTPUT_FILES = ("structured.json", "structured.txt", "commands.json", "commands.txt",
                "validation.json", "bom.json", "bom.txt", "run.json", "NOT_VERIFIED.txt")
UNVERIFIED_DIR = "unverified"


@dataclass
class WrittenOutputs:
    folder: Path
    verified: bool
    files: list[Path] = field(default_factory=list)


def _banner(record: RunRecord) -> str:
    if record.passed:
        return f"# plateflow run {record.id}: VERIFIED ({record.outcome})\n"
    return (f"# plateflow run {record.id}: NOT VERIFIED ({record.outcome}) - do not run this "
            "on a robot\n")


def _tagged(protocol: StructuredProtocol) -> str | None:
    try:
        from plateflow.model.render import render_tagged
    except ImportError:
        return None
    return render_tagged(protocol)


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
    parts.append(f"Commands ({len(sequence.commands)}; #, step, rule, command)")
    for index, command in enumerate(sequence.commands):
        step = f"[{command.step + 1}]" if command.step is not None else "[-]"
        parts.append(f"{index + 1:>5}  {step:>5}  {command.rule or '-':<14} "
                     f"{command_label(command)}")
    return "\n".join(parts) + "\n"


def bom_text(simulation: SimulationResult) -> str:
    bom = simulation.bill_of_materials
    lines = ["Bill of materials", "", "Reservoir  Liquid                         Load (µL)  "
             "Drawn (µL)  Dead (µL)"]
    for load in bom.reservoirs:
        lines.append(f"{load.position:>9}  {load.liquid:<30} {load.load_ul:>9.0f}  "
                     f"{load.drawn_ul:>10.0f}  {load.dead_volume_ul:>9.0f}")
    lines.append("")
    for tip, count in bom.tips.items():
        lines.append(f"Tips: {count} x {tip}")
    lines.append(f"Solution waste: {bom.solution_waste_ul:.0f} µL")
    lines.append(f"Estimated run time: {simulation.estimated_time_s / 60:.1f} min")
    return "\n".join(lines) + "\n"


def validation_report(record: RunRecord) -> dict:
    def one(attempt: AttemptRecord) -> dict:
        return {
            "attempt": attempt.number, "passed": attempt.passed,
            "failed_stage": attempt.failed_stage, "error": attempt.error,
            "schema_failures": attempt.schema_failures,
            "findings": [f.model_dump(mode="json") for f in attempt.findings],
            "validators": attempt.verdict.validators if attempt.verdict else [],
            "notes": attempt.verdict.notes if attempt.verdict else [],
            "latency_s": attempt.latency.model_dump(),
            "feedback_given": attempt.feedback,
        }

    return {"run_id": record.id, "passed": record.passed, "outcome": record.outcome,
            "parser": record.parser, "validator": record.validator, "error": record.error,
            "notes": record.notes, "attempts": [one(a) for a in record.attempts]}


def _clear(folder: Path) -> None:
    for name in OUTPUT_FILES:
        (folder / name).unlink(missing_ok=True)


def write_outputs(record: RunRecord, out_dir: Path, store_path: Path | None = None
                  ) -> WrittenOutputs:
    """Write the final attempt's results (see the module doc); returns what was written."""
    out_dir = Path(out_dir)
    target = out_dir if record.passed else out_dir / UNVERIFIED_DIR
    if record.passed:
        stale = out_dir / UNVERIFIED_DIR
        if stale.is_dir():
            _clear(stale)
            if not any(stale.iterdir()):
                stale.rmdir()
    elif out_dir.is_dir():
        _clear(out_dir)
    if target.is_dir():
        _clear(target)
    written = WrittenOutputs(folder=target, verified=record.passed)
    banner = _banner(record)

    def put(name: str, text: str) -> None:
        path = target / name
        write_atomic(path, text)
        written.files.append(path)

    final = record.final
    if not record.passed:
        put("NOT_VERIFIED.txt", banner + "\nThis run did not pass validation"
            + (f" ({record.error})" if record.error else "") + ".\nThe files here show the "
            "last attempt for review only. See validation.json for the findings.\n")
    if final is not None and final.protocol is not None:
        put("structured.json", final.protocol.model_dump_json(indent=2) + "\n")
        tagged = _tagged(final.protocol)
        if tagged is not None:
            put("structured.txt", banner + "\n" + tagged.rstrip() + "\n")
    if final is not None and final.sequence is not None:
        put("commands.json", final.sequence.model_dump_json(indent=2) + "\n")
        put("commands.txt", banner + "\n" + rule_trace(final.protocol, final.sequence))
    if final is not None and final.simulation is not None:
        sim = final.simulation
        put("bom.json", json.dumps({
            "verified": record.passed,
            "bill_of_materials": sim.bill_of_materials.model_dump(mode="json"),
            "estimated_time_s": sim.estimated_time_s,
        }, indent=2, ensure_ascii=False) + "\n")
        put("bom.txt", banner + "\n" + bom_text(sim))
    put("validation.json", json.dumps(validation_report(record), indent=2,
                                      ensure_ascii=False) + "\n")
    manifest = {
        "run_id": record.id, "verified": record.passed, "outcome": record.outcome,
        "created_at": record.created_at, "finished_at": record.finished_at,
        "protocol_name": record.protocol_name, "protocol_sha256": record.protocol_sha256,
        "parser": record.parser, "validator": record.validator, "mapping": record.mapping,
        "platform": record.platform, "store": str(store_path) if store_path else None,
        "files": [p.name for p in written.files] + ["run.json"],
    }
    put("run.json", json.dumps(manifest, indent=2, ensure_ascii=False) + "\n")
    return written
