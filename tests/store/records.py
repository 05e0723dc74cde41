"""Run records for the store tests (and the child processes they start)."""

from __future__ import annotations

from plateflow.loop.record import AttemptRecord, RunRecord, now_iso, sha256_text
from plateflow.model.layout import default_layout
from plateflow.validate.findings import Finding, Location


def make_record(run_id: str, *, passed: bool = True, attempts: int = 1,
                finished: bool = True, text: str | None = None) -> RunRecord:
    """A run with ``attempts`` attempts; the last passes when ``passed``."""
    text = text if text is not None else f"Add 50 uL of buffer to every well for {run_id}."
    record = RunRecord(id=run_id, protocol_name=f"{run_id}.txt", protocol_text=text,
                       protocol_sha256=sha256_text(text), layout=default_layout(),
                       platform="bioforge", parser="rules", validator="rules",
                       providers={"parser": {"provider": "rules", "model": "rules-1"}},
                       call_params={"call": {"temperature": 0.0}})
    for n in range(1, attempts + 1):
        ok = passed and n == attempts
        record.attempts.append(AttemptRecord(number=n, passed=ok, findings=[] if ok else [
            Finding(criterion="parameter_accuracy", location=Location(step=n),
                    message="the volume is 5 uL, the text says 50 uL", fix="set 50 uL")]))
    record.passed = passed
    record.outcome = ("1st pass" if attempts == 1 else f"pass at {attempts}") if passed \
        else "final fail"
    if finished:
        record.finished_at = now_iso()
    else:
        record.outcome = None
    return record


def save(store, record: RunRecord) -> None:
    store.save_run(record)
    for attempt in record.attempts:
        store.save_attempt(record.id, attempt)
