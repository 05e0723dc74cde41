"""The run report offered for download: one Markdown file a person can read or print.

Built from the same pieces the CLI writes (:mod:`plateflow.loop.outputs`: the rule
trace, the bill of materials, the validation report), headed by whether the run is
verified, so a printed report of a failed run cannot pass for a releasable one.
"""

from __future__ import annotations

from plateflow.loop.outcome import record_outcome, releasable
from plateflow.loop.outputs import bom_text, rule_trace, validation_report
from plateflow.loop.record import RunRecord
from plateflow.store import Approval


def _place(key: str, value: object) -> str:
    """A finding's location part as people read it: steps and commands 1-based, wells listed."""
    if isinstance(value, list):
        return f"{key} {', '.join(map(str, value))}"
    if key in ("step", "command") and isinstance(value, int):
        return f"{key} {value + 1}"
    return f"{key} {value}"


def report_markdown(record: RunRecord, approvals: list[Approval],
                    details: list[dict] | None = None) -> str:
    """The report: status, provenance, attempts with findings, materials, commands, approvals."""
    final = record.final
    outcome = record_outcome(record)
    status = (outcome.label if releasable(record)
              else f"NOT VERIFIED ({outcome.label}) - do not run this on a robot")
    lines = [f"# plateflow run {record.id}: {status}", ""]
    protocol = final.protocol if final else None
    lines += [
        f"- Outcome: **{record.outcome}** ({len(record.attempts)} of {record.attempts_max} "
        "attempts used)",
        f"- Protocol: {protocol.kit_title if protocol and protocol.kit_title else '(untitled)'}"
        f" — {record.protocol_name or 'pasted text'} (sha256 {record.protocol_sha256[:12]})",
        f"- Parser: `{record.parser}`; validator: `{record.validator}`; platform: "
        f"`{record.platform}`",
        f"- Layout: {record.layout.plate.size}-well plate, {len(record.layout.used_wells())} "
        "wells used",
        f"- Created {record.created_at}, finished {record.finished_at or '-'}",
    ]
    if record.error:
        lines.append(f"- Stopped: {record.error}")
    lines += [f"- Note: {note}" for note in record.notes]
    approved = [a for a in approvals if a.decision == "approved"]
    lines += ["", "## Approval", ""]
    lines += [f"- Approved by {a.approver} at {a.approved_at}" + (f": {a.note}" if a.note else "")
              for a in approved] or ["- Not approved."]
    for detail in details or []:  # what a web approval named: outcome, digest, warnings read
        lines.append(f"- {detail['by']} approved outcome {detail['outcome']} of plan sha256 "
                     f"{detail['digest']}" + (f", acknowledging {len(detail['acknowledged'])} "
                                              "warning(s):" if detail["acknowledged"] else ""))
        lines += [f"  - {w}" for w in detail["acknowledged"]]
    lines += ["", "## Attempts", ""]
    for attempt in validation_report(record)["attempts"]:
        head = "passed" if attempt["passed"] else f"failed at {attempt['failed_stage']}"
        lines.append(f"### Attempt {attempt['attempt']}: {head}")
        if attempt["error"]:
            lines.append(f"\n{attempt['error']}")
        for finding in attempt["findings"]:
            where = finding.get("location") or {}
            spot = ", ".join(_place(k, v) for k, v in where.items()
                             if v not in (None, [])) or "protocol"
            fix = f" Fix: {finding['fix']}" if finding.get("fix") else ""
            lines.append(f"- {finding['severity']} [{finding['criterion']}] {spot}: "
                         f"{finding['message']}.{fix}")
        lines.append("")
    if final is not None and final.simulation is not None:
        digest = final.sequence.digest() if final.sequence is not None else ""
        lines += ["## Bill of materials", "", "```",
                  bom_text(final.simulation, digest, record.layout, final.protocol,
                           final.sequence).rstrip(),
                  "```", ""]
    if final is not None and final.sequence is not None:
        lines += ["## Commands", "", "```", rule_trace(final.protocol, final.sequence).rstrip(),
                  "```", ""]
    return "\n".join(lines)
