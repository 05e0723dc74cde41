"""CLI: ``plateflow compile`` (structured protocol -> commands) and ``plateflow simulate``."""

from __future__ import annotations

from pathlib import Path

import typer
from pydantic import ValidationError

from plateflow.cli.common import (
    check_out_folder,
    guarded,
    load_json_text,
    read_text_file,
    write_atomic,
)
from plateflow.cli.main import app
from plateflow.errors import InputError, problem_message

COMMANDS_LIMIT = 50_000_000
"""A compiled 1536-well run is a few MB; refuse command files far beyond that."""


def _where(loc: tuple, items: list | None, label: str) -> str:
    """Readable place of a validation error: ``step 3 (dispense): volume_ul``."""
    parts = [str(p) for p in loc]
    if len(loc) >= 2 and isinstance(loc[1], int):
        kind = ""
        if items is not None and 0 <= loc[1] < len(items) and isinstance(items[loc[1]], dict):
            kind = str(items[loc[1]].get("op", ""))
        rest = [str(p) for p in loc[2:] if str(p) != kind]
        head = f"{label} {loc[1] + (1 if label == 'step' else 0)}"
        head += f" ({kind})" if kind else ""
        return head + (": " + ".".join(rest) if rest else "")
    return ".".join(parts)


def _validation_message(exc: ValidationError, what: str, path: Path, data: object) -> str:
    problem = exc.errors()[0]
    if problem["type"] == "json_invalid":
        return f"{what} {path} is not valid JSON: {problem_message(problem)}"
    loc = tuple(problem["loc"])
    items = None
    if isinstance(data, dict) and loc and isinstance(data.get(loc[0]), list):
        items = data[loc[0]]
    label = "step" if loc[:1] == ("instrument",) else "command"
    more = f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
    return f"{what} {path}: {_where(loc, items, label)}: {problem_message(problem)}{more}"


def load_structured(path: Path):
    """Read a structured-protocol JSON file, with errors that name the step and field."""
    from plateflow.model.protocol import StructuredProtocol

    text = read_text_file(path, what="structured protocol")
    # Strict JSON first: NaN, Infinity, 1e400 and absurd nesting are one clear line.
    data = load_json_text(text, "structured protocol", path)
    try:
        return StructuredProtocol.model_validate(data)
    except ValidationError as exc:
        raise InputError(_validation_message(exc, "structured protocol", path, data)) from None


def load_commands(path: Path):
    """Read a CommandSequence JSON file, with errors that name the command and field."""
    from plateflow.model.commands import CommandSequence

    text = read_text_file(path, what="command sequence", limit=COMMANDS_LIMIT)
    data = load_json_text(text, "command sequence", path)
    try:
        return CommandSequence.model_validate(data)
    except ValidationError as exc:
        raise InputError(_validation_message(exc, "command sequence", path, data)) from None


def sequence_json(sequence) -> str:
    """The sequence as JSON with one command per line: diffable and still easy to read."""
    import json

    data = sequence.model_dump(mode="json")
    commands = data.pop("commands")
    head = ",\n".join(f" {json.dumps(k)}: {json.dumps(v, ensure_ascii=False)}"
                      for k, v in data.items())
    body = ",\n".join("  " + json.dumps(c, ensure_ascii=False) for c in commands)
    return f'{{\n{head},\n "commands": [\n{body}\n ]\n}}\n'


@app.command("compile")
@guarded
def compile_command(
    structured: Path = typer.Argument(..., help="Structured protocol JSON (from 'parse')."),
    layout: Path | None = typer.Option(
        None, "--layout", "-l", help="Plate layout (.csv or .json). Without it every well of "
        "the plate is one pooled sample (see --plate)."),
    plate: int | None = typer.Option(
        None, "--plate", help="Plate size: 96, 384 or 1536. Default: the plate the layout "
        "declares ('# plate: 384' line, or its JSON), else 96; a well off it is an error."),
    platform: str = typer.Option("bioforge", "--platform", "-p",
                                 help="Robot: a bundled platform id or a platform YAML file."),
    tip_policy: str = typer.Option(
        "per-liquid", "--tip-policy", help="per-liquid (one set of tips per head, liquid and "
        "step), per-well (fresh tips every group) or reuse (keep clean tips across steps)."),
    wash_policy: str = typer.Option(
        "", "--wash-policy", help="hygienic (every platform's default: each cycle fills all "
        "target wells from above with clean tips, then empties them with separate tips) or "
        "seed (the design paper's Fig. 5 wash: one tip set per head block, back to the wash "
        "trough; reported as a hygiene warning)."),
    samples: str = typer.Option(
        "auto", "--samples", help="Who dispenses the layout's standards, samples, blanks and "
        "controls: robot (each from its own reservoir position), manual (you pipette them; "
        "the robot pauses where the step is) or auto (robot when they fit the reservoir "
        "grid, else manual)."),
    out: Path = typer.Option(Path("."), "--out", "-o", help="Folder for commands.json and "
                             "commands.txt."),
) -> None:
    """Compile a structured protocol into the robot's command sequence.

    Writes OUT/commands.json: one object per command (module, op, parameters, step, rule).

    Writes OUT/commands.txt: the listing grouped by step with rule ids, then the rule table.

    Wash volume, shake speed/time, incubation temperature and lid: if unstated, platform defaults.

    Each default used is printed as an assumption; a missing assay volume, time or wavelength fails.

    Also listed: a range narrowed to a module's limits, samples pipetted by hand, shaking dropped.

    Examples:

      plateflow compile examples/fig5_structured.json --layout examples/fig5_layout.csv -o out/

      plateflow compile examples/fig5_structured.json -l examples/fig5_layout.csv --wash-policy seed

      plateflow compile structured.json --plate 384 --tip-policy per-well -o out/

      plateflow compile structured.json -l layout.csv --platform my_robot.yaml

      plateflow compile structured.json -l full_plate.csv --samples manual -o out/

    Then check it on the digital twin: plateflow simulate out/commands.json
    """
    from plateflow.compile import (
        SAMPLE_MODES,
        TIP_POLICIES,
        compile_protocol,
        format_assumptions,
        format_listing,
    )
    from plateflow.model.layout import default_layout
    from plateflow.model.layout_io import read_layout
    from plateflow.model.platform import load_platform

    if tip_policy not in TIP_POLICIES:
        raise InputError(f"unknown tip policy {tip_policy!r}: use {', '.join(TIP_POLICIES)}")
    if samples not in SAMPLE_MODES:
        raise InputError(f"--samples {samples!r}: use {', '.join(SAMPLE_MODES)}")
    if plate not in (None, 96, 384, 1536):
        raise InputError(f"--plate {plate}: use 96, 384 or 1536")
    check_out_folder(out)  # before any work
    protocol = load_structured(structured)
    robot = load_platform(platform)
    if layout is None:
        plate_layout = default_layout(plate or 96)  # type: ignore[arg-type]
        typer.echo(f"no --layout given: using the default layout (every well of a "
                   f"{plate or 96}-well plate is one pooled sample)", err=True)
    else:
        plate_layout = read_layout(layout, size=plate)  # type: ignore[arg-type]
    sequence = compile_protocol(protocol, plate_layout, robot, tip_policy=tip_policy,  # type: ignore[arg-type]
                                samples=samples, wash_policy=wash_policy or None)  # type: ignore[arg-type]
    listing = format_listing(protocol, sequence)
    try:
        write_atomic(out / "commands.json", sequence_json(sequence))
        write_atomic(out / "commands.txt", listing)
    except OSError as exc:
        raise InputError(f"cannot write to {out}: {exc.strerror}") from None
    tips = sum(len(c.tips) for c in sequence.commands if c.op == "INSTALL")
    reservoirs = ", ".join(f"{p}: {name}" for p, name in sequence.reservoirs.items())
    typer.echo(
        f"compiled {len(protocol.instrument)} steps into {len(sequence.commands)} commands for "
        f"{robot.id} ({sequence.plate_size}-well plate, {len(sequence.wells)} wells, {tips} tips)")
    if reservoirs:
        typer.echo(f"reservoirs: {reservoirs}")
    if sequence.preloaded:
        typer.echo(f"assumed already in the wells (from manual steps): "
                   f"{len(sequence.preloaded)} wells")
    by_hand = sum(1 for c in sequence.commands if c.op == "PAUSE" and c.adds)
    if by_hand:
        typer.echo(f"pipetted by hand at {by_hand} pause{'s' if by_hand > 1 else ''} in the run")
    assumptions = format_assumptions(sequence)
    if assumptions:
        typer.echo(assumptions)
    typer.echo(f"wrote {out / 'commands.json'} and {out / 'commands.txt'}")


@app.command("simulate")
@guarded
def simulate_command(
    commands: Path = typer.Argument(..., help="Command sequence JSON (from 'compile')."),
    platform: str | None = typer.Option(
        None, "--platform", "-p", help="Robot to simulate on (default: the one the sequence "
        "was compiled for): a bundled id or a platform YAML file."),
    as_json: bool = typer.Option(False, "--json", help="Print the full result as JSON "
                                 "(per-well ledger included) instead of the summary."),
) -> None:
    """Run a command sequence on the digital twin and report what would happen.

    Prints the run summary: wells touched, bill of materials (with dead volume), tips, time.

    A rejected sequence prints the first impossible command, its index and why (exit 1).

    Examples:

      plateflow simulate out/commands.json

      plateflow simulate out/commands.json --json > simulation.json
    """
    from plateflow.model.platform import bundled_platforms, load_platform
    from plateflow.simulate import simulate
    from plateflow.simulate.summary import format_summary

    sequence = load_commands(commands)
    # The file's platform field is data, not a path: only a bundled id is looked up.
    if not platform and sequence.platform not in bundled_platforms():
        raise InputError(f"{commands}: the sequence was compiled for platform "
                         f"{sequence.platform!r}, which is not bundled ("
                         f"{', '.join(bundled_platforms())}): pass --platform with its YAML file")
    from plateflow.compile.home import home_of

    # Where the plate lived when it was compiled (on the OT-2's heater-shaker for a shaken run).
    robot = home_of(sequence, load_platform(platform or sequence.platform))
    if sequence.spare_labware:  # the spare tube racks or source plates the plan added
        from plateflow.export.deck_spare import with_spares

        robot = with_spares(robot, sequence.spare_labware)
    result = simulate(sequence, robot)
    if as_json:
        typer.echo(result.model_dump_json(indent=1))
    elif result.ok:
        typer.echo(format_summary(result, sequence))
    if not result.ok:
        assert result.rejection is not None
        typer.echo(f"rejected: {result.rejection.message()}", err=True)
        raise typer.Exit(code=1)


__all__ = ["compile_command", "load_commands", "load_structured", "sequence_json",
           "simulate_command"]
