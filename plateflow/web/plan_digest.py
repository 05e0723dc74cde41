"""The plan digest: what a reviewer saw, named so that an approval can be checked against it.

The digest is the sha256 of the run's ``commands.json`` exactly as
:func:`plateflow.loop.outputs.write_outputs` writes it.  It is computed once per run
and kept in the run store as the artifact ``plan_digest``, so a later change of the
serialisation (a new field in a command) cannot make an old approval look stale, and
an approval names the very bytes the page showed.
"""

from __future__ import annotations

import hashlib

from plateflow.loop.record import RunRecord
from plateflow.store import RunStore

ARTIFACT = "plan_digest"
APPROVAL_ARTIFACT = "approval"


def commands_json(record: RunRecord) -> str | None:
    """The run's commands.json text (as the outputs write it), or None when never compiled."""
    final = record.final
    if final is None or final.sequence is None:
        return None
    return final.sequence.model_dump_json(indent=2) + "\n"


def compute_digest(record: RunRecord) -> str | None:
    text = commands_json(record)
    return None if text is None else hashlib.sha256(text.encode("utf-8")).hexdigest()


def plan_digest(store: RunStore, record: RunRecord) -> str | None:
    """The stored digest of the run, computed and stored on first use (None: no commands)."""
    kept = store.artifacts(record.id, ARTIFACT)
    if kept:
        return kept[0].data.get("sha256")
    digest = compute_digest(record)
    if digest is not None and record.outcome is not None:  # a running run has no plan yet
        store.attach(record.id, ARTIFACT, {"sha256": digest, "file": "commands.json"},
                     created_by="web")
    return digest


def approval_records(store: RunStore, run_id: str) -> list[dict]:
    """What each web approval recorded: who, when, outcome, acknowledged warnings, digest."""
    return [a.data for a in store.artifacts(run_id, APPROVAL_ARTIFACT)]
