"""CLI: plateflow runs list/show/export/approve: the run store, after the fact."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from plateflow.cli.common import STORE_HELP, guarded, write_atomic
from plateflow.cli.main import app

runs_app = typer.Typer(
    name="runs",
    help=(
        "Look at past translation runs kept in the run store (SQLite or PostgreSQL).\n\n"
        "Examples:\n\n"
        "  plateflow runs list\n\n"
        "  plateflow runs show 20261213-214512 --calls\n\n"
        "  plateflow runs export 20261213-214512 -o again/\n\n"
        "The store is --store PATH or URL (postgresql://USER@HOST/DB), else "
        "$PLATEFLOW_STORE, else [store] url in the config file, else "
        "$PLATEFLOW_HOME/runs.sqlite, else ~/.plateflow/runs.sqlite. A run id may be "
        "shortened to any unique prefix."
    ),
    no_args_is_help=True,
)
app.add_typer(runs_app, name="runs")



def _open(store: str | None):
    from plateflow.store import RunStore
    from plateflow.store.backend import parse_store_url

    target = parse_store_url(store) if store is not None else None
    if target is not None and target.path is not None and not target.path.exists():
        from plateflow.errors import InputError

        raise InputError(f"run store {store} does not exist (runs are saved by 'plateflow "
                         "translate')")
    return RunStore(store)


@runs_app.command("list")
@guarded
def list_runs(
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
    limit: int = typer.Option(20, "--limit", "-n", help="How many (newest first)."),
    outcome: str | None = typer.Option(None, "--outcome",
                                       help='Only this outcome, e.g. "final fail".'),
    passed: bool | None = typer.Option(None, "--passed/--failed", help="Only passed/failed."),
    as_json: bool = typer.Option(False, "--json", help="JSON lines instead of a table."),
) -> None:
    """List runs, newest first.

    Example: plateflow runs list --failed -n 50
    """
    rows = _open(store).list_runs(limit=limit, outcome=outcome, passed=passed)
    if as_json:
        for row in rows:
            typer.echo(row.model_dump_json())
        return
    if not rows:
        typer.echo("no runs yet (plateflow translate saves every run)")
        return
    typer.echo(f"{'id':<22} {'created':<19} {'outcome':<10} {'att':>3}  {'parser':<28} "
               f"{'validator':<22} protocol")
    for row in rows:
        mark = " approved" if row.approved else ""
        typer.echo(f"{row.id:<22} {row.created_at[:19]:<19} {row.outcome or 'running':<10} "
                   f"{row.attempts_used:>3}  {row.parser[:28]:<28} {row.validator[:22]:<22} "
                   f"{row.protocol_name}{mark}")


@runs_app.command("show")
@guarded
def show_run(
    run_id: str = typer.Argument(..., help="Run id or a unique prefix."),
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
    calls: bool = typer.Option(False, "--calls", help="Also print every model call."),
    as_json: bool = typer.Option(False, "--json", help="The full record as JSON."),
) -> None:
    """Show one run: provenance, attempts, findings, latency, tokens.

    Example: plateflow runs show 20261213 --calls
    """
    runs = _open(store)
    record = runs.get_run(run_id)
    if as_json:
        typer.echo(record.model_dump_json(indent=2))
        return
    lines = [f"run {record.id}: {record.outcome or 'running'}"
             + (f" - {record.error}" if record.error else ""),
             f"  protocol   {record.protocol_name} (sha256 {record.protocol_sha256[:16]}...)",
             f"  created    {record.created_at}   finished {record.finished_at or '-'}",
             f"  platform   {record.platform}, mapping {record.mapping}, tips {record.tip_policy}",
             f"  parser     {record.parser}", f"  validator  {record.validator} (+ symbolic)"]
    for role, info in record.providers.items():
        details = ", ".join(f"{k}={v}" for k, v in info.items() if v)
        lines.append(f"  {role:<10} {details}")
    call = record.call_params.get("call", {})
    lines.append("  params     " + ", ".join(f"{k}={v}" for k, v in call.items()))
    usage = record.usage()
    cost = record.cost_usd()
    lines.append(f"  tokens     {usage.input_tokens} in, {usage.output_tokens} out"
                 + (f", about ${cost:.4f}" if cost is not None else ""))
    for note in record.notes:
        lines.append(f"  note       {note}")
    for attempt in record.attempts:
        lat = attempt.latency
        lines.append(f"  {attempt.summary()}")
        lines.append(f"      started {attempt.started_at}; parse {lat.parse_s:.2f} s, compile "
                     f"{lat.compile_s:.2f} s, simulate {lat.simulate_s:.2f} s, validate "
                     f"{lat.validate_s:.2f} s; schema failures {attempt.schema_failures}")
        for finding in attempt.findings:
            lines.append(f"      {finding.line()}")
        if calls:
            for c in attempt.calls:
                status = c.error or c.problem or "ok"
                lines.append(f"      call {c.purpose} {c.spec} model={c.model or '-'} "
                             f"tries={c.tries} {c.latency_s:.2f} s: {status}")
                lines.append(f"        reply: {c.reply[:300]!r}")
    for approval in runs.approvals(record.id):
        lines.append(f"  {approval.decision} by {approval.approver} at {approval.approved_at}"
                     + (f": {approval.note}" if approval.note else ""))
    lines += _audit_lines(runs, record.id)
    typer.echo("\n".join(lines))


def _audit_lines(runs, run_id: str) -> list[str]:
    """The run's sign-offs and audit events (who made, approved, exported it, and when)."""
    from plateflow.store import audit

    lines = []
    for item in audit.signoffs(runs, run_id):
        signed = "signed in" if item.authenticated else "typed name"
        what = f"revokes {item.revokes}" if item.decision == "revoked" else \
            f"{item.outcome}, plan {item.digest[:12] or '-'}"
        lines.append(f"  sign-off {item.id} {item.decision} by {item.account} ({signed}) at "
                     f"{item.at}: {what}" + (f"; {item.reason}" if item.reason else "")
                     + (f"; acknowledged {len(item.acknowledged)} warning(s)"
                        if item.acknowledged else ""))
    events = audit.events(runs, obj=run_id)
    if events:
        lines.append("  audit trail:")
    for event in events:
        lines.append(f"    {event.at}  {event.actor:<16} {event.kind:<9} {event.detail}")
    return lines


@runs_app.command("export")
@guarded
def export_run(
    run_id: str = typer.Argument(..., help="Run id or a unique prefix."),
    out: Path = typer.Option(..., "--out", "-o", help="Output folder."),
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
) -> None:
    """Write a stored run's outputs again (as translate wrote them) plus record.json.

    Example: plateflow runs export 20261213-214512 -o again/
    """
    from plateflow.loop.outputs import write_outputs

    runs = _open(store)
    record = runs.get_run(run_id)
    written = write_outputs(record, out, runs.path)
    write_atomic(written.folder / "record.json", record.model_dump_json(indent=2) + "\n")
    artifacts = runs.artifacts(record.id)
    if artifacts:
        write_atomic(written.folder / "artifacts.json", json.dumps(
            [a.model_dump(mode="json") for a in artifacts], indent=2, ensure_ascii=False) + "\n")
    status = "verified" if record.passed else "NOT VERIFIED"
    typer.echo(f"run {record.id} ({status}) written to {written.folder}/")


@runs_app.command("approve")
@guarded
def approve_run(
    run_id: str = typer.Argument(..., help="Run id or a unique prefix."),
    by: str = typer.Option(..., "--by", help="Who approves."),
    note: str = typer.Option("", "--note"),
    reject: bool = typer.Option(False, "--reject", help="Record a rejection instead."),
    acknowledge_warnings: bool = typer.Option(
        False, "--acknowledge-warnings", help="Needed to approve a NEEDS REVIEW run: you read "
        "each of its warnings ('plateflow runs show ID')."),
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
) -> None:
    """Record that a person approved a verified run for execution (or rejected it).

    Example: plateflow runs approve 20261213-214512 --by "J. Doe"
    """
    from plateflow.errors import InputError
    from plateflow.store import audit
    from plateflow.store.accounts import has_admin

    runs = _open(store)
    if has_admin(runs):  # a lab's shared store: an approval is signed by an account
        raise InputError(f"{runs.location} has accounts: a typed name cannot sign here; approve "
                         "in the web app as a reviewer, or with a reviewer's API token: "
                         "POST /api/runs/ID/approve (see docs/deploy.md)")
    decision = "rejected" if reject else "approved"
    approval = runs.approve(run_id, by, note=note, decision=decision,
                            acknowledge_warnings=acknowledge_warnings)
    # The sign-off names a typed name (not an account): a shared server signs with accounts.
    record = runs.get_run(approval.run_id)
    signed = audit.sign(runs, approval.run_id, decision, approval.approver,
                        outcome=record.verification.value if record.verification else "",
                        reason=note or ("rejected on the command line" if reject else ""))
    audit.record(runs, "reject" if reject else "approve", approval.approver, approval.run_id,
                 f"signoff {signed.id} (command line)")
    typer.echo(f"run {approval.run_id} {approval.decision} by {approval.approver} at "
               f"{approval.approved_at}")
