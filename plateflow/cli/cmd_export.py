"""CLI: ``plateflow export``: a structured protocol as an Opentrons or PyLabRobot script."""

from __future__ import annotations

from pathlib import Path

import typer

from plateflow.cli.common import guarded
from plateflow.cli.main import app
from plateflow.errors import InputError


@app.command("export")
@guarded
def export_command(
    structured: Path | None = typer.Argument(
        None, help="Structured protocol JSON (from 'parse'); not with --run."),
    layout: Path | None = typer.Option(
        None, "--layout", "-l", help="Plate layout (.csv or .json). Without it every well of "
        "the plate is one pooled sample (see --plate)."),
    plate: int | None = typer.Option(
        None, "--plate", help="Plate size: 96 or 384. By default the structured file's own "
        "(its translate run's commands.json beside it, or the wells its steps name), else the "
        "layout's '# plate:' line, else 96; without a layout every well of it is one sample."),
    platform: str | None = typer.Option(
        None, "--platform", "-p", help="Robot: opentrons-ot2 (default), opentrons-flex, "
        "pylabrobot-starlet, or a platform YAML file with a backend section; with --run the "
        "run's own platform."),
    out: Path = typer.Option(..., "--out", "-o", help="Script to write, e.g. protocol.py."),
    tip_policy: str = typer.Option(
        "per-liquid", "--tip-policy", help="per-liquid, per-well or reuse (as for compile)."),
    samples: str = typer.Option(
        "auto", "--samples", help="Who dispenses the layout's standards and samples: robot, "
        "manual (a pause where the person pipettes them; each takes no tip of the robot's) "
        "or auto (as for translate)."),
    verify: bool = typer.Option(
        True, "--verify/--no-verify", help="Run the script on the robot software's own "
        "simulator (opentrons.simulate, PyLabRobot) and compare its per-well ledger with "
        "plateflow's before writing. Needs pip install 'plateflow[robots]'."),
    run: str | None = typer.Option(
        None, "--run", help="Export a stored run's reviewed plan (its command list as "
        "stored, same digest), if it is VERIFIED or an approved NEEDS REVIEW run."),
    store: Path | None = typer.Option(
        None, "--store", help="Run store for --run (default: as for 'plateflow runs')."),
) -> None:
    """Write a robot script for a structured protocol: Opentrons or PyLabRobot.

    The protocol is compiled with plateflow's rules for that robot and checked
    on plateflow's simulator first: an impossible run (an overfilled well, a
    temperature a module cannot hold) is refused with the reason, and nothing
    is written. With --verify (the default) the script must also run on the
    robot software's own simulator, with the same per-well liquid ledger.

    The script header lists the deck (Opentrons' or PyLabRobot's own labware),
    what to load where, and the pauses where the user steps in (a read on the
    OT-2, a refill).

    Examples:

      plateflow export examples/fig5_structured.json -l examples/fig5_layout.csv -o ot2.py

      plateflow export structured.json -l layout.csv -p opentrons-flex -o flex.py

      plateflow export structured.json -p pylabrobot-starlet -o starlet.py

      plateflow export --run 20261213-214512 -o ot2.py

    Then run opentrons_simulate ot2.py, or python starlet.py (a simulation).
    """
    from plateflow.cli.cmd_compile import load_structured
    from plateflow.compile import TIP_POLICIES
    from plateflow.export import build_export
    from plateflow.export.report import comment_block, pause_line
    from plateflow.model.layout import default_layout
    from plateflow.model.layout_io import read_layout

    if tip_policy not in TIP_POLICIES:
        raise InputError(f"unknown tip policy {tip_policy!r}: use {', '.join(TIP_POLICIES)}")
    if samples not in ("auto", "robot", "manual"):
        raise InputError(f"unknown --samples {samples!r}: use robot, manual or auto")
    if plate not in (None, 96, 384):
        raise InputError(f"--plate {plate}: robot scripts are written for 96 or 384 wells")
    if out.exists() and out.is_dir():
        raise InputError(f"--out {out} is a folder: give the script's file name, e.g. "
                         f"{out / 'protocol.py'}")
    if run is not None:
        if structured is not None or layout is not None:
            raise InputError("--run exports the stored run's own protocol and layout: give "
                             "no structured file or --layout with it")
        from plateflow.cli.export_run import stored_plan

        protocol, plate_layout, sequence, platform, outcome = stored_plan(run, store, platform)
        result = build_export(protocol, plate_layout, platform, verify=verify,
                              sequence=sequence, outcome=outcome)
    else:
        if structured is None:
            raise InputError("give a structured protocol JSON (from 'plateflow parse') or "
                             "--run ID")
        from plateflow.cli.export_run import judged, structured_plate

        protocol = load_structured(structured)
        if plate is None:  # a 384-well run's file needs no --plate (review23 F10)
            plate, why = structured_plate(structured, protocol)
            if plate is not None:
                typer.echo(f"plate: {plate} wells, from {why}", err=True)
        if layout is None:
            plate_layout = default_layout(plate or 96)  # type: ignore[arg-type]
            typer.echo(f"no --layout given: every well of a {plate or 96}-well plate is one "
                       "pooled sample", err=True)
        else:
            plate_layout = read_layout(layout, size=plate)  # type: ignore[arg-type]
        result = build_export(protocol, plate_layout, platform or "opentrons-ot2",
                              tip_policy=tip_policy, verify=verify,
                              outcome=lambda plan: judged(plan, structured),
                              samples=samples)
    replay = result.replay
    if replay is not None and not replay.agrees:
        from plateflow.errors import SimulationError

        raise SimulationError(f"{replay.simulator} and plateflow disagree, so nothing is "
                              "written: " + "; ".join(replay.differences[:3]))
    from plateflow.cli.common import write_atomic

    try:
        write_atomic(out, result.script)
    except OSError as exc:
        raise InputError(f"cannot write {out}: {exc.strerror}") from None
    plan = result.plan
    typer.echo(f"wrote {out}: {plan.backend.robot} script ({result.backend}), "
               f"{len(plan.sequence.commands)} plateflow commands, pipettes: "
               f"{plan.pipettes.label}")
    typer.echo("deck:\n" + comment_block(result.deck(), "  "))
    typer.echo("load before the run:\n" + comment_block(result.loads(), "  "))
    typer.echo(f"plan digest {plan.sequence.digest()}, outcome {plan.outcome}")
    typer.echo(pause_line(result.lowered.pauses, result.lowered.hand_moves))
    for warning in result.warnings:
        typer.echo(f"warning: {warning}", err=True)
    if replay is not None:
        typer.echo(f"{replay.simulator}: ran ({replay.log_lines} events); its per-well ledger "
                   f"agrees with plateflow's on {len(replay.ledger)} wells")
    else:
        typer.echo("not checked on the robot's simulator (--no-verify)")
