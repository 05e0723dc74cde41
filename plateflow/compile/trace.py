"""The rule-assignment table of the paper's Fig. 5, built from a compiled sequence."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from plateflow.model.command_labels import command_labels
from plateflow.model.commands import Assumption, CommandSequence
from plateflow.model.protocol import (
    DispenseStep,
    HandStep,
    IncubateStep,
    LidStep,
    ReadStep,
    RemoveStep,
    ShakeStep,
    StructuredProtocol,
    TransferStep,
    WashStep,
)
from plateflow.model.quantities import format_amount, resolve


class RuleRow(BaseModel):
    """One row of the table: a step, what triggered it, the rules applied, the parameters."""

    model_config = ConfigDict(extra="forbid")

    step: int = Field(description="0-based instrument step index.")
    op: str
    trigger: str = Field(description="Keywords of the step that chose the rules.")
    rules: list[str] = Field(description="Rule ids in order of first use.")
    parameters: str = Field(description='Extracted parameters, e.g. "vol=100 µL, reservoir=2".')
    commands: int = Field(description="How many commands the step expanded into.")


def rule_table(protocol: StructuredProtocol, sequence: CommandSequence) -> list[RuleRow]:
    """One :class:`RuleRow` per instrument step, from the rules its commands carry."""
    per_step: dict[int, list] = {}
    for command in sequence.commands:
        step = command.__dict__["step"]  # the field itself: ~24,000 commands at 1536 wells
        if step is not None:
            commands = per_step.get(step)
            if commands is None:
                commands = per_step[step] = []
            commands.append(command)
    assumed: dict[int, dict[str, Assumption]] = {}
    for assumption in sequence.assumptions:
        assumed.setdefault(assumption.step, {})[assumption.parameter] = assumption
    rows = []
    for index, step in enumerate(protocol.instrument):
        commands = per_step.get(index, [])
        used = [rule for rule in dict.fromkeys(c.__dict__["rule"] for c in commands) if rule]
        trigger, parameters = _describe(step, commands, sequence)
        parameters = _with_defaults(parameters, assumed.get(index, {}))
        rows.append(RuleRow(step=index, op=step.op, trigger=trigger, rules=used,
                            parameters=parameters, commands=len(commands)))
    return rows


def _vol(value) -> str:
    return format_amount(value, "µL")


def _positions(commands: list) -> list[int]:
    # From each command's own fields (a model's attribute access costs several times as
    # much), and each shared source location once: a wash draws thousands of times.
    sources: dict[int, object] = {}  # by identity (locations are not hashable), first first
    for command in commands:
        fields = command.__dict__
        if fields["op"] == "ASPIRATE":
            source = fields["source"]
            sources[id(source)] = source
    found = [s.position for s in sources.values() if s.kind == "reservoir"]  # type: ignore
    return list(dict.fromkeys(found))


def _describe(step, commands: list, sequence: CommandSequence) -> tuple[str, str]:
    """Trigger keywords and extracted parameters of one step, as in Fig. 5."""
    positions = ", ".join(str(p) for p in _positions(commands)) or "-"
    if isinstance(step, DispenseStep):
        source = "layout liquids" if step.from_layout else step.reagent
        return (f"dispense, {_vol(step.volume_ul)}, {source}",
                f"vol={_vol(step.volume_ul)}, reservoir={positions}, target={_target(step)}")
    if isinstance(step, RemoveStep):
        volume = _vol(step.volume_ul) if step.volume_ul is not None else "as held"
        return "remove, solution", f"vol={volume}, dest=solution waste"
    if isinstance(step, WashStep):
        return (f"wash, {step.repeats} times, {_vol(step.volume_ul)}",
                f"repeat={step.repeats}, vol={_vol(step.volume_ul)}, reservoir={positions}")
    if isinstance(step, TransferStep):
        return (f"transfer, {_vol(step.volume_ul)}",
                f"vol={_vol(step.volume_ul)}, pairs={len(step.sources)}, mix={step.mix_cycles}")
    if isinstance(step, IncubateStep):
        temp = resolve(step.temperature_c)
        parts = [f"temp={temp:g} °C" if temp is not None else "temp=bench",
                 f"time={resolve(step.duration_s) or 0:g}s"]
        if step.shake_rpm is not None:
            parts.append(f"rpm={resolve(step.shake_rpm):g}")
        words = ["incubate", format_amount(step.temperature_c, "°C")
                 if step.temperature_c is not None else "",
                 format_amount(step.duration_s, "s")]
        return ", ".join(w for w in words if w), ", ".join(parts)
    if isinstance(step, ShakeStep):
        return ("shake", f"rpm={resolve(step.speed_rpm) or 0:g}, "
                         f"time={resolve(step.duration_s) or 0:g}s")
    if isinstance(step, ReadStep):
        wavelength = resolve(step.wavelength_nm)
        handlers = list(dict.fromkeys(
            c.module for c in commands if c.op in {"TRANS", "CAP_OPEN", "CAP_CLOSE", "GET",
                                                   "PUT"}))
        path = "→".join(handlers) or "in place"
        text = f"{wavelength:g}nm" if wavelength is not None else step.mode
        refs = f", ref={'/'.join(f'{r:g}' for r in step.reference_nm)}nm" \
            if step.reference_nm else ""
        return f"read, {step.mode}, {text}", f"wavelength={text}{refs}, path: {path}"
    if isinstance(step, LidStep):
        return f"lid {step.action}", f"action={step.action}"
    if isinstance(step, HandStep):  # the robot pauses; the person does what the text says
        return "by hand (pause)", f"instruction={step.instruction.rstrip('.')}"
    return step.op, ""


_SHOWN_AS = {"volume_ul": ("vol", " µL"), "speed_rpm": ("rpm", ""), "duration_s": ("time", "s"),
             "temperature_c": ("temp", " °C"), "covered": ("lid", ""), "shake_rpm": ("rpm", ""),
             "target": ("target", ""), "samples": ("samples", "")}
"""Name and unit suffix the table uses for each step field an assumption can fill."""


def _with_defaults(parameters: str, assumed: dict[str, Assumption]) -> str:
    """Show assumed values in place of what the step left (platform defaults marked
    ``(default)``, every other assumption ``(assumed)``)."""
    if not assumed:
        return parameters
    parts = [p for p in parameters.split(", ") if p]
    for field, assumption in assumed.items():
        name, suffix = _SHOWN_AS.get(field, (field, ""))
        value = assumption.value
        text = f"{value:g}{suffix}" if isinstance(value, int | float) else str(value)
        marker = "default" if assumption.source == "platform default" else "assumed"
        shown = f"{name}={text} ({marker})"
        for i, part in enumerate(parts):
            if part.startswith(f"{name}="):
                parts[i] = shown
                break
        else:
            parts.append(shown)
    return ", ".join(parts)


def format_assumptions(sequence: CommandSequence) -> str:
    """The choices a sequence relies on that the text does not pin down, one line each
    with its reason ("" when there are none)."""
    if not sequence.assumptions:
        return ""
    count = len(sequence.assumptions)
    lines = [f"Assumptions: {count} value{'s' if count > 1 else ''} the protocol does not "
             "state exactly, chosen by the compiler (platform defaults and limits, layout, "
             "samples by hand; state them in the text or the layout to change them)"]
    lines += [f"  {a.message}" for a in sequence.assumptions]
    return "\n".join(lines)


def _target(step) -> str:
    target = step.target
    if isinstance(target, str):
        return target
    return f"{len(target)} wells" if isinstance(target, list) else target.describe()


def format_rule_table(rows: list[RuleRow]) -> str:
    """The table as aligned text (Step | Trigger | Applied Rules | Extracted Parameters)."""
    header = ("Step", "Trigger", "Applied Rules", "Extracted Parameters")
    cells = [(f"[{r.step + 1}]", r.trigger, ", ".join(x.split()[0] for x in r.rules),
              r.parameters) for r in rows]
    widths = [max(len(h), *(len(c[i]) for c in cells)) if cells else len(h)
              for i, h in enumerate(header)]
    lines = [" | ".join(h.ljust(w) for h, w in zip(header, widths, strict=True)),
             "-+-".join("-" * w for w in widths)]
    lines += [" | ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)) for row in cells]
    return "\n".join(line.rstrip() for line in lines)


_MODULE_SHOWN = {"TRANS", "CAP_OPEN", "CAP_CLOSE"}


def format_listing(protocol: StructuredProtocol, sequence: CommandSequence) -> str:
    """The command listing grouped by step, each command with its index and rule id.

    Commands that two handlers can issue (TRANS, CAP_OPEN, CAP_CLOSE) name the
    handler in brackets.  The platform defaults the sequence assumes come first; the
    rule-assignment table follows the listing.
    """
    lines: list[str] = []
    current: int | None = -2
    labels = command_labels(sequence.commands)
    width = min(64, max((len(x) for x in labels), default=10) + 2)
    counts: dict[int | None, int] = {}
    for command in sequence.commands:
        counts[command.step] = counts.get(command.step, 0) + 1
    for index, (command, label) in enumerate(zip(sequence.commands, labels, strict=True)):
        if command.step != current:
            current = command.step
            if lines:
                lines.append("")
            if current is None or current >= len(protocol.instrument):
                lines.append("[-] (no step)")
            else:
                step = protocol.instrument[current]
                lines.append(f"[{current + 1}] {step.op} ({counts[current]} commands)")
        if command.op in _MODULE_SHOWN:
            label += f" [{command.module}]"
        lines.append(f"  {index:5d}  {label.ljust(width)} {command.rule}")
    lines += ["", "Rule assignment", "", format_rule_table(rule_table(protocol, sequence))]
    assumptions = format_assumptions(sequence)
    if assumptions:  # first, so nobody runs the listing without seeing what was assumed
        lines[:0] = [assumptions, ""]
    return "\n".join(lines) + "\n"
