"""``plateflow export``'s two sources of a plan: a stored run, or a structured protocol.

* ``--run ID``: the run's reviewed plan as the store holds it (protocol, layout and the
  command list, so the script carries the reviewed digest), only for a VERIFIED run or a
  NEEDS REVIEW run whose warnings were acknowledged at approval;
* a structured protocol: planned for the robot, then judged by plateflow's checks that
  need no source text; a REFUSED plan is not written, the outcome is in the header.
"""

from __future__ import annotations

from pathlib import Path

from plateflow.errors import InputError
from plateflow.export.plan import Plan
from plateflow.model.commands import CommandSequence
from plateflow.model.layout import PlateLayout
from plateflow.model.protocol import StructuredProtocol


def stored_plan(run_id: str, store: Path | None, platform: str | None
                ) -> tuple[StructuredProtocol, PlateLayout, CommandSequence, str, str]:
    """(protocol, layout, sequence, platform id, outcome line) of a releasable stored run."""
    from plateflow.cli.cmd_runs import _open
    from plateflow.loop.outcome import record_outcome, releasable

    record = _open(store).get_run(run_id)
    outcome = record_outcome(record)
    final = record.final
    if not releasable(record):
        raise InputError(
            f"run {record.id} is {outcome.label}: only a VERIFIED run, or a NEEDS REVIEW run "
            "whose warnings were acknowledged ('plateflow runs approve ID --by NAME "
            "--acknowledge-warnings'), is exported to a robot")
    if final is None or final.protocol is None or final.sequence is None:
        raise InputError(f"run {record.id} has no stored structured protocol and command "
                         "list (a direct-mapping run): translate it with the rule mapping")
    if platform is not None and platform != record.platform:
        raise InputError(f"run {record.id} was planned and reviewed for {record.platform}, "
                         f"not {platform}: leave out --platform, or translate it again for "
                         f"{platform}")
    line = outcome.label + (" (warnings acknowledged at approval)" if record.acknowledged
                            else "") + f", run {record.id}"
    return final.protocol, record.layout, final.sequence, record.platform, line


def source_run(structured: Path) -> tuple[bool | None, str, str]:
    """Whether the translate run that wrote ``structured`` was released (VERIFIED, or its
    warnings acknowledged), from the ``run.json`` beside it, how to name that run and its id
    ("ID" when unknown).

    (None, ...) when no run's manifest lists the file: the file says nothing of a run.  A
    file in a run's ``unverified/`` folder (or beside a NOT_VERIFIED.txt) is not released
    whatever else is known: that folder only holds runs that are not."""
    import json

    from plateflow.loop.outputs import UNVERIFIED_DIR
    from plateflow.model.outcome import Outcome

    folder = structured.parent
    flagged = folder.name == UNVERIFIED_DIR or (folder / "NOT_VERIFIED.txt").exists()
    try:
        manifest = json.loads((folder / "run.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        manifest = None
    if not isinstance(manifest, dict) or structured.name not in (manifest.get("files") or ()):
        return (False, f"the run that wrote {folder.name}/ (NOT_VERIFIED.txt beside it)",
                "ID") if flagged else (None, "", "ID")
    label = getattr(Outcome.parse(str(manifest.get("verification"))), "label", "of unknown "
                    "outcome")
    released = manifest.get("verified") is True and not flagged
    run_id = str(manifest.get("run_id") or "ID")
    return released, f"run {run_id} ({label}, run.json beside the file)", run_id


def judged(plan: Plan, structured: Path | None = None) -> str:
    """The outcome line of a plan from a structured protocol; refuses a REFUSED plan.

    The checks here are the ones that need no source text: the line says so, and names
    the source run's own outcome where ``structured`` sits in a run's folder (a file from
    ``unverified/`` is NOT VERIFIED whatever these checks find), else that it is unknown."""
    from plateflow.errors import SimulationError
    from plateflow.export.verdict import judge, outcome_line
    from plateflow.model.outcome import Outcome

    outcome, line = outcome_line(judge(plan))
    if outcome is Outcome.REFUSED:
        raise SimulationError(f"plateflow's checks refuse this plan, so no script is written: "
                              f"{line}")
    released, source, run_id = source_run(structured) if structured is not None else \
        (None, "", "ID")
    found = "no error or warning" if outcome is Outcome.VERIFIED else line
    if released is False:
        return (f"NOT VERIFIED: the source is {source}, which was not released; plateflow's "
                f"checks without the source text find {found}, which does not verify it: "
                f"a NEEDS REVIEW run is released by acknowledging its warnings ('plateflow runs "
                f"approve {run_id} --by NAME --acknowledge-warnings') and exported with --run "
                f"{run_id}; a REFUSED one needs its text corrected and translated again")
    if released is True:
        checked = line if outcome is not Outcome.VERIFIED else \
            f"{outcome.label} (plateflow's checks without the source text)"
        return f"{checked}; the source is {source}"
    if outcome is Outcome.VERIFIED:
        return ("source run unknown, so NOT known to be verified: plateflow's checks without "
                "the source text find no error or warning (a structured file carries no run's "
                "outcome or its warnings to acknowledge: 'plateflow export --run ID' states a "
                "run's own)")
    return line


_WELL_LISTS = ("target", "sources", "targets")
"""The fields of a step or plate start that may list wells by name."""


def structured_plate(structured: Path, protocol: StructuredProtocol) -> tuple[int | None, str]:
    """The plate a structured file is for when it says more than 96 wells, and how it says
    so: the ``commands.json`` its translate run wrote beside it (``plate_size``), else the
    smallest plate holding the wells its steps name ("P24": 384).  (None, "") when neither
    does: the layout's own ``# plate:`` line, else 96 wells."""
    import json

    from plateflow.errors import LayoutError
    from plateflow.model.layout import PlateFormat

    try:
        beside = json.loads((structured.parent / "commands.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        beside = None
    size = beside.get("plate_size") if isinstance(beside, dict) else None
    if size in (384, 1536):
        return size, f"the plate of the run that wrote {structured.name} (commands.json beside it)"
    named = {w for item in (*protocol.instrument, *protocol.plate_start) for key in _WELL_LISTS
             for w in (getattr(item, key, None) if isinstance(getattr(item, key, None), list)
                       else ())}
    for size in (96, 384, 1536):
        try:
            for well in named:
                PlateFormat(size=size).position(well)  # type: ignore[arg-type]
        except LayoutError:
            continue
        return (None, "") if size == 96 else (size, f"the wells {structured.name} names")
    return None, ""
