"""Human-readable text for a simulation result: the run summary and the bill of materials."""

from __future__ import annotations

from plateflow.model.commands import CommandSequence
from plateflow.simulate.result import SimulationResult


def format_duration(seconds: float) -> str:
    """``7702`` -> ``2 h 8 min 22 s``; short runs in seconds."""
    whole = round(seconds)
    hours, rest = divmod(whole, 3600)
    minutes, secs = divmod(rest, 60)
    parts = [f"{hours} h"] if hours else []
    if minutes or hours:
        parts.append(f"{minutes} min")
    parts.append(f"{secs} s")
    return " ".join(parts)


def _ul(volume: float) -> str:
    return f"{volume / 1000:.2f} mL" if volume >= 1000 else f"{volume:.4g} µL"


def format_bill_of_materials(result: SimulationResult) -> str:
    """What to load before the run: liquid per reservoir position (with dead volume), tips."""
    bom = result.bill_of_materials
    lines = ["Reservoir  Liquid                         Load (drawn + dead volume)"]
    for load in bom.reservoirs:
        late = (f"  at the pause before its step ({load.loaded_at_pause})"
                if load.loaded_at_pause else "")
        lines.append(f"{load.position:>9}  {load.liquid[:30]:<30} {_ul(load.load_ul):>10} "
                     f"({_ul(load.drawn_ul)} + {_ul(load.dead_volume_ul)}){late}")
    if not bom.reservoirs:
        lines.append("        -  (nothing is drawn from the reservoir)")
    for kind, count in bom.tips.items():
        lines.append(f"Tips: {count} × {kind}")
    lines.append(f"Solution waste collected: {_ul(bom.solution_waste_ul)}")
    return "\n".join(lines)


def dry_line(result: SimulationResult, sequence: CommandSequence | None = None) -> str:
    """``Longest empty-well time: 2 min 34 s (A1, until step 4)`` or that no well dried.

    The plan's clock counts the robot's commands only: where ``sequence`` pauses for a
    person while the wells are empty (a blot after a wash: compile/hand.py's EMPTY_NOTE),
    the line says that those pauses are not counted."""
    if not result.longest_empty_well:
        return "Longest empty-well time: 0 s (no well stands empty between additions)"
    until = (f", until step {result.longest_empty_step + 1}"
             if result.longest_empty_step is not None else "")
    line = (f"Longest empty-well time: {format_duration(result.longest_empty_s)} "
            f"({result.longest_empty_well}{until})")
    steps = _empty_hand_steps(sequence) if sequence is not None else []
    if steps:
        line += (f"; not counted: the person's time at the hand step(s) {_listed(steps)}, "
                 "with the wells empty")
    return line


def _empty_hand_steps(sequence: CommandSequence) -> list[int]:
    """The 1-based steps whose pause for a person stands while the wells are empty."""
    from plateflow.compile.hand import EMPTY_NOTE

    return sorted({c.step + 1 for c in sequence.commands if c.op == "PAUSE"
                   and c.step is not None and EMPTY_NOTE in (getattr(c, "message", "") or "")})


def _listed(steps: list[int]) -> str:
    return ", ".join(map(str, steps[:6])) + (f" (+{len(steps) - 6})" if len(steps) > 6 else "")


def format_summary(result: SimulationResult, sequence: CommandSequence) -> str:
    """The run summary: verdict, wells, time, bill of materials and the defaults assumed."""
    if not result.ok and result.rejection is not None:
        return f"REJECTED {result.rejection.message()}"
    volumes = [w.final_volume_ul for w in result.wells.values()]
    span = (f"final volumes {min(volumes):.4g} to {max(volumes):.4g} µL" if volumes
            else "no well touched")
    lines = [
        f"OK: all {result.commands_run} commands are possible on platform {sequence.platform}",
        f"Wells touched: {len(result.wells)} of a {sequence.plate_size}-well plate ({span})",
        f"Estimated run time: {format_duration(result.estimated_time_s)}",
        dry_line(result, sequence),
        f"Plate ends at {result.plate_location}, lid {'on' if result.lid_on else 'off'}",
        f"Plan digest: {sequence.digest()}",
        "",
        format_bill_of_materials(result),
    ]
    if result.warnings:
        lines += ["", f"Warnings ({len(result.warnings)}):"]
        lines += [f"  {w}" for w in result.warnings]
    if sequence.assumptions:
        count = len(sequence.assumptions)
        defaults_only = all(a.source == "platform default" for a in sequence.assumptions)
        title = (f"Assumed platform defaults ({count}):" if defaults_only else
                 f"Assumptions ({count}: platform defaults and limits, layout, samples by "
                 "hand):")
        lines += ["", title]
        lines += [f"  {a.message}" for a in sequence.assumptions]
    return "\n".join(lines)
