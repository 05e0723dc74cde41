"""Runs :func:`plateflow.loop.translate` for the web app and turns its record into page JSON.

The loop is used as is; two thin hooks connect it to a background job:

* its ``progress`` callback reports each stage and is where a cancel request takes
  effect (raising :class:`~plateflow.web.jobs.JobCancelled` between stages; the
  loop then stores the run as interrupted);
* the store handed to the loop is wrapped so that every attempt, as soon as the
  loop saves it, also becomes a chat turn of the job.
"""

from __future__ import annotations

from typing import Any

from plateflow.loop.record import AttemptRecord, RunRecord
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import load_platform
from plateflow.store import Approval, RunStore
from plateflow.web.jobs import JobContext
from plateflow.web.platform_view import deck_view
from plateflow.web.review import (
    assumptions_view,
    commands_by_step,
    finding_view,
    instrument_view,
    manual_view,
    reservoirs_view,
    simulation_view,
    steps_view,
    verification_view,
)


def tagged_text(attempt: AttemptRecord) -> str:
    """The attempt's structured protocol in the <KIT_TITLE>/<MANUAL>/<INSTRUMENT> form."""
    if attempt.protocol is None:
        return ""
    try:
        from plateflow.model.render import render_tagged
    except ImportError:  # the renderer is optional for the page: the lists carry the same
        return ""
    return render_tagged(attempt.protocol, numbered=True)  # as the review numbers steps


def attempt_event(attempt: AttemptRecord) -> dict:
    """One attempt as a chat turn: MANUAL / INSTRUMENT, the twin's verdict, the findings."""
    protocol = attempt.protocol
    return {
        "type": "attempt",
        "number": attempt.number,
        "passed": attempt.passed,
        "failed_stage": attempt.failed_stage,
        "error": None if not attempt.error else {"kind": f"{attempt.failed_stage or 'run'} "
                                                         "error", "message": attempt.error},
        "feedback": attempt.feedback,
        "kit_title": protocol.kit_title if protocol else "",
        "manual": manual_view(protocol.manual) if protocol else None,
        "reservoirs": reservoirs_view(protocol) if protocol else [],
        "instrument": instrument_view(protocol) if protocol else None,
        "validators": attempt.verdict.validators if attempt.verdict else [],
        "warnings": list(protocol.warnings) if protocol else [],
        "tagged": tagged_text(attempt),
        "simulation": simulation_view(attempt.simulation, attempt.sequence),
        "findings": [finding_view(f) for f in attempt.findings],
        "seconds": round(attempt.latency.total_s, 3),
    }


class ReportingStore:
    """The run store as the loop sees it, also posting each saved attempt to the job."""

    def __init__(self, store: RunStore, context: JobContext) -> None:
        self._store = store
        self._context = context
        self.run_id: str | None = None

    def save_run(self, record: RunRecord) -> None:
        if self.run_id is None:
            self._context.run_started(record.id)
        self.run_id = record.id
        self._store.save_run(record)

    def save_attempt(self, run_id: str, attempt: AttemptRecord) -> None:
        self._store.save_attempt(run_id, attempt)
        self._context.progress(attempt_event(attempt))

    def __getattr__(self, name: str) -> Any:
        return getattr(self._store, name)


ROBOTS = {"opentrons-ot2": "Opentrons OT-2", "opentrons-flex": "Opentrons Flex",
          "pylabrobot-starlet": "PyLabRobot STARlet"}
"""Robot backends of :mod:`plateflow.export` offered as downloads of a verified run."""

DOWNLOADS = (
    ("commands.json", "commands JSON"),
    ("structured.json", "structured protocol"),
    ("report.md", "report"),
    ("commands.txt", "rule trace"),
)


def downloads(record: RunRecord) -> list[dict]:
    """Download links; a file is named and labelled "verified" only for a run that passed.

    Robot scripts (Opentrons, PyLabRobot) are offered for a verified run only: they
    are what a robot would execute.
    """
    from plateflow.loop.outcome import releasable

    final = record.final
    if final is None:
        return []
    released = releasable(record)  # VERIFIED, or NEEDS REVIEW with its warnings acknowledged
    status = "verified" if released else "UNVERIFIED"
    names = []
    for name, label in DOWNLOADS:
        if name.startswith("commands") and final.sequence is None:
            continue
        if name == "structured.json" and final.protocol is None:
            continue
        names.append((name, label))
    if released and final.protocol is not None:
        names += [(f"robot-{pid}.py", f"{label} script") for pid, label in ROBOTS.items()]
    links = []
    for name, label in names:
        stem, _, ext = name.partition(".")
        links.append({
            "name": name, "verified": released,
            "label": label,
            "filename": f"{record.id}-{stem}-{status}" + (f".{ext}" if ext else ""),
            "url": f"/api/runs/{record.id}/download/{name}",
        })
    return links


def verdict_view(final: AttemptRecord | None) -> dict | None:
    """The digital twin's verdict, or the compiler's refusal when it never got that far."""
    if final is None:
        return None
    if final.simulation is not None:
        return simulation_view(final.simulation, final.sequence)
    if final.failed_stage == "compile":
        step = next((f.location.step for f in final.findings if f.source == "compiler"), None)
        return {"ok": False, "commands": 0, "stage": "compile",
                "rejection": {"index": None, "op": "compiler", "reason": final.error or "",
                              "step": step}}
    return None


def run_view(record: RunRecord, approvals: list[Approval]) -> dict:
    """Everything the review and runs views show of one run."""
    final = record.final
    platform = load_platform(record.platform)
    protocol = final.protocol if final else None
    sequence = final.sequence if final else None
    if sequence is not None and sequence.spare_labware:  # spare racks the plan put on the deck
        from plateflow.export.deck_spare import with_spares

        platform = with_spares(platform, sequence.spare_labware)
    simulation = final.simulation if final else None
    bom = None
    reservoirs: dict[int, str] = dict(sequence.reservoirs) if sequence else {}
    loads: dict[int, float] = {}
    if simulation is not None:
        materials = simulation.bill_of_materials
        bom = {
            "reservoirs": [{"position": r.position, "place": r.place, "liquid": r.liquid,
                            "volume_ul": r.load_ul,
                            "drawn_ul": r.drawn_ul, "dead_ul": r.dead_volume_ul}
                           for r in materials.reservoirs],
            "tips": sum(materials.tips.values()),
            "tips_by_type": materials.tips,
            "waste_ul": materials.solution_waste_ul,
        }
        for r in materials.reservoirs:
            reservoirs.setdefault(r.position, r.liquid)
            loads[r.position] = r.load_ul
    approved = [a for a in approvals if a.decision == "approved"]
    return {
        "run_id": record.id,
        "created": record.created_at,
        "finished": record.finished_at,
        "protocol_name": record.protocol_name,
        "kit_title": protocol.kit_title if protocol else "",
        "outcome": record.outcome or "running",
        "passed": record.passed,
        "verification": verification_view(record),
        "error": record.error,
        "notes": record.notes,
        "parser": record.parser,
        "validator": record.validator,
        "platform": record.platform,
        "layout": {"size": record.layout.plate.size, "wells": len(record.layout.used_wells()),
                   "name": record.layout.name},
        "attempts": [attempt_event(a) for a in record.attempts],
        "final_attempt": final.number if final else None,
        "manual": manual_view(protocol.manual) if protocol else [],
        "reservoirs": reservoirs_view(protocol) if protocol else [],
        "compiled": sequence is not None,
        "steps": steps_view(record.protocol_text, protocol, sequence),
        "other_commands": commands_by_step(sequence).get(None, []),
        "verdict": verdict_view(final),
        "assumptions": assumptions_view(sequence),
        "bom": bom,
        "estimated_time_s": simulation.estimated_time_s if simulation else None,
        "command_count": len(sequence.commands) if sequence else None,
        "deck": deck_view(platform, reservoirs, loads),
        "approval": None if not approved else {"by": approved[-1].approver,
                                               "at": approved[-1].approved_at,
                                               "note": approved[-1].note},
        "downloads": downloads(record),
    }


def protocol_name_for(text: str, given: str = "") -> str:
    """A short name for the run list: the file name, else the text's first line."""
    if given.strip():
        return given.strip()[:120]
    for line in text.splitlines():
        if line.strip():
            return line.strip()[:80]
    return ""


def run_translation(context: JobContext, *, text: str, layout: PlateLayout | None,
                    parser: str, validator: str, attempts: int, name: str,
                    store_path: Any, platform: str, config: Any = None,
                    user_values: list | None = None, edited_from: str = "") -> dict:
    """The background job: the real attempt loop with progress, cancel and the run store."""
    from plateflow.loop import translate

    store = RunStore(store_path)
    reporting = ReportingStore(store, context)

    def progress(event: Any) -> None:
        context.progress({"type": "stage", "attempt": event.attempt, "stage": event.stage,
                          "message": event.message})
        context.raise_if_cancelled()

    context.raise_if_cancelled()
    record = translate(text, layout, platform, parser=parser, validator=validator,
                       attempts=attempts, store=reporting, progress=progress,
                       protocol_name=protocol_name_for(text, name), config=config,
                       user_values=user_values)
    if edited_from:  # the new run is linked to the one it was edited from
        store.attach(record.id, "edited_from", {"run_id": edited_from}, created_by="web")
    return run_view(record, store.approvals(record.id))
