"""CLI: plateflow translate: the whole dual-agent loop, from text to verified commands."""

from __future__ import annotations

from pathlib import Path

import typer

from plateflow.cli.common import STORE_HELP, check_out_folder, guarded, read_text_file
from plateflow.cli.main import app, one_run
from plateflow.errors import InputError

SPEC_HELP = (
    "rules (offline), openai:MODEL, anthropic:MODEL, openai-compatible:URL#MODEL, "
    "llamacpp:/path/model.gguf"
)


@app.command()
@guarded
@one_run  # one bounded run (input <= 1 MB) whose objects form no cycles: ~5 % of a CLI
def translate(  # run, ~20 % of a 1536-well one, went to the collector (issue 15)
    protocol: Path = typer.Argument(..., help="Protocol text file (UTF-8), or - for stdin."),
    layout: Path | None = typer.Option(
        None, "--layout", "-l", help="Plate layout (.csv or .json). Default: every well of a "
        "96-well plate is one pooled sample."),
    plate_size: int | None = typer.Option(
        None, "--plate", help="Plate size: 96, 384 or 1536. A layout well off that plate is "
        "an error. Default: 96, or the layout JSON's own plate."),
    parser: str = typer.Option("rules", "--parser", help=f"Parser Agent: {SPEC_HELP}."),
    validator: str = typer.Option(
        "rules", "--validator", help=f"LLM Validation Agent added to the symbolic checks "
        f"(which always run): {SPEC_HELP}."),
    attempts: int = typer.Option(3, "--attempts", "-n", help="Most attempts (1-10)."),
    platform: str = typer.Option("bioforge", "--platform", "-p",
                                 help="Robot: a bundled platform id or a platform YAML file."),
    out: Path = typer.Option(Path("out"), "--out", "-o", help="Output folder."),
    mapping: str = typer.Option(
        "rules", "--mapping", help="rules (the compiler maps the structured protocol) or "
        "direct (the parser model writes the commands itself: the paper's Test 3 baseline)."),
    tip_policy: str = typer.Option("per-liquid", "--tip-policy",
                                   help="per-liquid, per-well or reuse."),
    samples: str = typer.Option(
        "auto", "--samples", help="Who dispenses the layout's standards and samples: robot, "
        "manual (you pipette them at a pause) or auto (robot when they fit the reservoirs)."),
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
    no_store: bool = typer.Option(False, "--no-store", help="Keep no record of this run."),
    config: Path | None = typer.Option(
        None, "--config", help="Model config (TOML). Default: $PLATEFLOW_CONFIG or "
        "~/.plateflow/config.toml. API keys come from the environment or this file."),
    allow_self_validation: bool = typer.Option(
        False, "--allow-self-validation",
        help="Allow the validator to be the same model as the parser."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress lines."),
    assay: str | None = typer.Option(
        None, "--assay", help="Assay family whose checks apply (e.g. sandwich_elisa, "
        "competitive_elisa, bca, bradford, cell_based); default: recognised from the text."),
    settings_given: list[str] = typer.Option(
        [], "--set", help="A value the text leaves out, STEP.PARAMETER=VALUE with the step as "
        "structured.txt numbers it: '3.volume=100 uL', '5.time=30 min', '5.temperature=37 C'. "
        "Recorded as your value, shown beside the step. A value that differs from the one "
        "the text states (a 400 uL wash lowered to 350 uL for 360 uL wells) is a deviation: "
        "a warning the run needs reviewed (--accept-warnings). Repeatable."),
    params: Path | None = typer.Option(
        None, "--params", help="A file of such values, one STEP.PARAMETER = VALUE per line."),
    accept_warnings: bool = typer.Option(
        False, "--accept-warnings", help="Acknowledge every warning of a NEEDS REVIEW run "
        "(after reading them) so that it is released like a VERIFIED one."),
) -> None:
    """Translate a protocol into a verified robot command sequence.

    Each attempt parses, compiles, simulates and validates; findings go back to the parser.

    Outcomes: VERIFIED (exit 0; outputs in OUT), NEEDS REVIEW (only warnings: exit 3,
    outputs in OUT/unverified/ until --accept-warnings acknowledges them), REFUSED (exit 1;
    the last attempt goes to OUT/unverified/ for review only).

    Examples:

      plateflow translate examples/elisa_kit_manual.txt -l examples/elisa_kit_manual_layout.csv

      plateflow translate p.txt --parser openai:gpt-4.1 --validator anthropic:claude-sonnet-4-6

      plateflow translate p.txt --parser openai-compatible:http://127.0.0.1:8080/v1#qwen2.5

      plateflow translate p.txt --parser openai:gpt-4.1 --mapping direct

      plateflow translate p.txt -l full_plate.csv --samples manual

    Files: structured.json, structured.txt, commands.json, commands.txt (rule trace),

    validation.json, bom.json, bom.txt, run.json. Runs are kept: see 'plateflow runs list'.
    """
    from plateflow.agents.config import load_config
    from plateflow.loop import Progress
    from plateflow.loop import translate as run_loop
    from plateflow.loop.outputs import write_outputs
    from plateflow.loop.release import release
    from plateflow.model.layout_io import read_layout
    from plateflow.model.platform import load_platform

    if mapping not in ("rules", "direct"):
        raise InputError(f"--mapping must be rules or direct (got {mapping!r})")
    if plate_size not in (None, 96, 384, 1536):
        raise InputError(f"--plate {plate_size}: use 96, 384 or 1536")
    check_out_folder(out)  # before the run, not after it
    text = read_text_file(protocol)
    plate = None
    if layout is not None:
        plate = read_layout(layout, size=plate_size)  # type: ignore[arg-type]
    elif plate_size not in (None, 96):
        from plateflow.model.layout import default_layout

        plate = default_layout(plate_size)  # type: ignore[arg-type]
    robot = load_platform(platform)
    settings = load_config(config)
    run_store = None
    if not no_store:
        from plateflow.store import RunStore

        run_store = RunStore(store)

    def show(event: Progress) -> None:
        if not quiet:
            typer.echo(f"  [{event.attempt}] {event.stage:<8} {event.message}", err=True)

    name = "stdin" if str(protocol) == "-" else protocol.name
    if not quiet:
        typer.echo(f"translating {name}: parser {parser}, validator {validator} "
                   f"(+ symbolic), platform {robot.id}", err=True)
    from plateflow.loop.overrides import parse_setting, read_params_file

    user_values = read_params_file(params) if params is not None else []
    user_values += [parse_setting(item) for item in settings_given]
    if assay is not None:
        from plateflow.assays import family

        try:
            family(assay)
        except ValueError as exc:
            raise InputError(f"--assay: {exc}") from None
    record = run_loop(
        text, plate, robot, parser=parser, validator=validator, attempts=attempts,
        store=run_store, mapping=mapping, tip_policy=tip_policy, samples=samples,  # type: ignore[arg-type]
        config=settings, allow_self_validation=allow_self_validation, protocol_name=name,
        progress=show, assay=assay, user_values=user_values,
    )
    from plateflow.loop.outcome import record_outcome, warnings_of
    from plateflow.model.outcome import Outcome

    outcome = record_outcome(record)
    if outcome is Outcome.NEEDS_REVIEW and accept_warnings:
        record.acknowledged = warnings_of(record)
        record.notes.append(f"{len(record.acknowledged)} warning(s) acknowledged with "
                            "--accept-warnings")
        if run_store is not None:
            run_store.save_run(record)
    written = write_outputs(record, out, run_store.location if run_store else None)
    # Only a robot with a backend has anything to release; others skip importing the export
    # package (a third of a verified run's start-up).
    released = release(record, out) if robot.backend is not None else []
    _summary(record, written.folder, released, run_store.location if run_store else None)
    if outcome is not Outcome.VERIFIED and not (outcome is Outcome.NEEDS_REVIEW
                                                and accept_warnings):
        raise typer.Exit(code=outcome.exit_code)


def _summary(record, folder: Path, released: list[Path], store: str | None) -> None:
    from plateflow.loop.outcome import record_outcome, releasable
    from plateflow.model.outcome import Outcome

    final = record.final
    lines = []
    outcome = record_outcome(record)
    if outcome is Outcome.VERIFIED:
        lines.append(f"VERIFIED ({record.outcome}) - outputs in {folder}/")
    elif outcome is Outcome.NEEDS_REVIEW:
        state = ("warnings acknowledged, outputs in" if releasable(record)
                 else "read each warning; --accept-warnings releases it. Written to")
        lines.append(f"NEEDS REVIEW ({record.outcome}) - {state} {folder}/")
    else:
        lines.append(f"REFUSED ({record.outcome}) - NOT VERIFIED, last attempt written to "
                     f"{folder}/ for review only")
    if record.error:
        lines.append(f"  stopped: {record.error}")
    for attempt in record.attempts:
        errors = sum(1 for f in attempt.findings if f.severity == "error")
        warned = len(attempt.findings) - errors
        if attempt.passed:
            lines.append(f"  attempt {attempt.number}: passed"
                         + (f" with {warned} warning(s)" if warned else ""))
        elif attempt.findings:  # listed one by one below
            lines.append(f"  attempt {attempt.number}: failed at "
                         f"{attempt.failed_stage or 'validate'} ({errors} error(s), "
                         f"{warned} warning(s)):")
        else:
            lines.append(f"  {attempt.summary()}")
        # every finding at once, errors first (one numbering: steps as structured.txt prints)
        for finding in sorted(attempt.findings, key=lambda f: f.severity != "error"):
            lines.append(f"      {finding.line()}")
            hint = _set_hint(finding)
            if hint:
                lines.append(f"        or, without editing the text: {hint}")
        lat = attempt.latency
        lines.append(f"      time: parse {lat.parse_s:.2f} s, compile {lat.compile_s:.2f} s, "
                     f"simulate {lat.simulate_s:.2f} s, validate {lat.validate_s:.2f} s")
    if final is not None and final.sequence is not None:
        steps = len(final.protocol.instrument) if final.protocol else 0
        lines.append(f"  {steps} instrument steps -> {len(final.sequence.commands)} commands")
    if final is not None and final.simulation is not None:
        sim = final.simulation
        tips = sum(sim.bill_of_materials.tips.values())
        loads = sim.bill_of_materials.reservoirs
        rack = sum(load.sample_well for load in loads)
        kinds = f"{len(loads) - rack} troughs, {rack} tubes or source wells" if rack else \
            f"{len(loads)} reservoir positions"
        lines.append(f"  estimated run time {sim.estimated_time_s / 60:.1f} min, {tips} tips, "
                     f"{kinds} (bom.txt)")
        if sim.longest_empty_well:  # wells that must not dry (washes, cells): how long
            from plateflow.simulate.summary import dry_line
            lines.append(f"  {dry_line(sim, final.sequence)}")
    usage = record.usage()
    if usage.input_tokens or usage.output_tokens:
        cost = record.cost_usd()
        lines.append(f"  tokens: {usage.input_tokens} in, {usage.output_tokens} out"
                     + (f", about ${cost:.4f}" if cost is not None else ""))
    if final is not None and final.verdict is not None:
        for note in final.verdict.notes:
            if note.startswith(("assay family", "assumption")):
                lines.append(f"  {note}")
        if final.protocol is not None:
            for warning in final.protocol.all_warnings():
                lines.append(f"  parse warning: {warning}")
    for given in record.user_values:
        lines.append(f"  your value: {given}")
    for note in record.notes:
        lines.append(f"  note: {note}")
    for path in released:
        lines.append(f"  exported {path}")
    if store is not None:
        lines.append(f"  run {record.id} saved in {store}")
    typer.echo("\n".join(lines))


_MISSING = {"volume": "volume=100 uL", "duration": "time=30 min", "wavelength": "wavelength=450 nm"}


def _set_hint(finding) -> str:  # noqa: ANN001 - a Finding
    """For 'no ... volume/duration/wavelength is given': the --set that supplies it."""
    step = finding.location.step
    if step is None or finding.source != "compiler" or " is given" not in finding.message:
        return ""
    for word, example in _MISSING.items():
        if f"no {word}" in finding.message or f"{word} is given" in finding.message \
                or (word == "duration" and "no incubation duration" in finding.message):
            return f"--set '{step + 1}.{example}' (your value, recorded as yours)"
    return ""
