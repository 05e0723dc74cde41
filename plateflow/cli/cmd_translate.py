"""CLI: plateflow translate: the whole dual-agent loop, from text to verified commands."""

from __future__ import annotations

from pathlib import Path

import typer

from plateflow.cli.common import STORE_HELP, check_out_folder, guarded, read_text_file
from plateflow.cli.main import app
from plateflow.errors import InputError

SPEC_HELP = (
    "rules (offline), openai:MODEL, anthropic:MODEL, openai-compatible:URL#MODEL, "
    "llamacpp:/path/model.gguf"
)


@app.command()
@guarded
def translate(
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
    store: Path | None = typer.Option(None, "--store", help=STORE_HELP),
    no_store: bool = typer.Option(False, "--no-store", help="Keep no record of this run."),
    config: Path | None = typer.Option(
        None, "--config", help="Model config (TOML). Default: $PLATEFLOW_CONFIG or "
        "~/.plateflow/config.toml. API keys come from the environment or this file."),
    allow_self_validation: bool = typer.Option(
        False, "--allow-self-validation",
        help="Allow the validator to be the same model as the parser."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress lines."),
) -> None:
    """Translate a protocol into a verified robot command sequence.

    Each attempt parses, compiles, simulates and validates; findings go back to the parser.

    Exit status 0 only when the result passed validation; outputs then go to OUT.

    A failing run writes its last attempt to OUT/unverified/, marked NOT VERIFIED.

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
    record = run_loop(
        text, plate, robot, parser=parser, validator=validator, attempts=attempts,
        store=run_store, mapping=mapping, tip_policy=tip_policy, samples=samples,  # type: ignore[arg-type]
        config=settings, allow_self_validation=allow_self_validation, protocol_name=name,
        progress=show,
    )
    written = write_outputs(record, out, run_store.path if run_store else None)
    # Only a robot with a backend has anything to release; others skip importing the export
    # package (a third of a verified run's start-up).
    released = release(record, out) if record.passed and robot.backend is not None else []
    _summary(record, written.folder, released, run_store.path if run_store else None)
    if not record.passed:
        raise typer.Exit(code=1)


def _summary(record, folder: Path, released: list[Path], store: Path | None) -> None:
    final = record.final
    lines = []
    if record.passed:
        lines.append(f"PASSED ({record.outcome}) - verified outputs in {folder}/")
    else:
        lines.append(f"NOT VERIFIED ({record.outcome}) - last attempt written to {folder}/ "
                     "for review only")
    if record.error:
        lines.append(f"  stopped: {record.error}")
    for attempt in record.attempts:
        lines.append(f"  {attempt.summary()}")
        for finding in [f for f in attempt.findings if f.severity == "error"][:5]:
            lines.append(f"      {finding.line()}")
        lat = attempt.latency
        lines.append(f"      time: parse {lat.parse_s:.2f} s, compile {lat.compile_s:.2f} s, "
                     f"simulate {lat.simulate_s:.2f} s, validate {lat.validate_s:.2f} s")
    if final is not None and final.sequence is not None:
        steps = len(final.protocol.instrument) if final.protocol else 0
        lines.append(f"  {steps} instrument steps -> {len(final.sequence.commands)} commands")
    if final is not None and final.simulation is not None:
        sim = final.simulation
        tips = sum(sim.bill_of_materials.tips.values())
        lines.append(f"  estimated run time {sim.estimated_time_s / 60:.1f} min, {tips} tips, "
                     f"{len(sim.bill_of_materials.reservoirs)} reservoir positions (bom.txt)")
    usage = record.usage()
    if usage.input_tokens or usage.output_tokens:
        cost = record.cost_usd()
        lines.append(f"  tokens: {usage.input_tokens} in, {usage.output_tokens} out"
                     + (f", about ${cost:.4f}" if cost is not None else ""))
    for note in record.notes:
        lines.append(f"  note: {note}")
    for path in released:
        lines.append(f"  exported {path}")
    if store is not None:
        lines.append(f"  run {record.id} saved in {store}")
    typer.echo("\n".join(lines))
