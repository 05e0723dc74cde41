"""Text renderings of a structured protocol: the tagged text and one line per step.

:func:`render_tagged` writes the tagged layout of the design paper's Parser Agent
output: ``<KIT_TITLE>``, ``<MANUAL>`` with the user's sections [1]-[4] (reagent
preparation, plate setup, standards and samples, the reservoir map) and
``<INSTRUMENT>`` with [5] the executable steps and [6] the readout.

:func:`step_text` renders one instrument step as one instruction line.  Its wording
is chosen so that the rule parser reads it back as the same step (quantities,
ranges, reagent, target), which the parser's round-trip tests rely on; the tagged
text as a whole parses back too.
"""

from __future__ import annotations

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
from plateflow.model.quantities import Range, resolve
from plateflow.model.reader_settings import settings_text
from plateflow.model.selection import WellSelection
from plateflow.model.well_ranges import wells_text

_GROUP_WELLS = {
    "all": "all wells", "standards": "the standard wells", "samples": "the sample wells",
    "blanks": "the blank wells", "controls": "the control wells",
    "sample_like": "the standard and sample wells",
}

_SECTIONS = (
    ("reagent preparation", "[1] Reagent and solution preparation (user)"),
    ("plate setup", "[2] Plate setup (user)"),
    ("standard and sample preparation", "[3] Standard and sample preparation (user)"),
)


def number(value: float) -> str:
    """A number as short text that reads back exactly (``100``, ``12.5``)."""
    value = float(value)
    if value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    return repr(value)


def _time(seconds: float) -> tuple[float, str]:
    for unit, size in (("h", 3600.0), ("min", 60.0)):
        if seconds >= size and (seconds / size).is_integer():
            return seconds / size, unit
    return seconds, "s"


def _time_unit_for(*values: float) -> tuple[float, str]:
    for unit, size in (("h", 3600.0), ("min", 60.0)):
        if all(v >= size and (v / size).is_integer() for v in values):
            return size, unit
    return 1.0, "s"


def _is_hedge(value: Range, kind: str) -> bool:
    if value.nominal is None:
        return False
    if kind == "temperature":
        return value.min == value.nominal - 2.0 and value.max == value.nominal + 2.0
    return value.min == 0.75 * value.nominal and value.max == 1.5 * value.nominal


def amount(value: float | Range | None, kind: str) -> str:
    """An amount as protocol text: ``100 µL``, ``2 h``, ``15–30 min``, ``~20 min``, ``RT``.

    ``kind`` is ``volume``, ``duration``, ``temperature``, ``speed`` or ``wavelength``.
    """
    if value is None:
        return ""
    unit = {"volume": "µL", "temperature": "°C", "speed": "rpm", "wavelength": "nm"}.get(kind)
    if isinstance(value, Range):
        if value.label == "room temperature":
            if (value.min, value.max) == (18.0, 25.0):
                return "room temperature"
            return f"room temperature ({number(value.min)}-{number(value.max)} °C)"
        if value.label == "overnight" and (value.min, value.max) == (28800.0, 86400.0):
            return "overnight"
        if _is_hedge(value, kind):
            return "~" + amount(value.nominal, kind)
        if kind == "duration":
            size, name = _time_unit_for(value.min, value.max)
            return f"{number(value.min / size)}-{number(value.max / size)} {name}"
        return f"{number(value.min)}-{number(value.max)} {unit}"
    if kind == "duration":
        count, name = _time(float(value))
        return f"{number(count)} {name}"
    return f"{number(value)} {unit}"


def _target(target) -> str:
    if isinstance(target, WellSelection):
        return target.describe()
    if isinstance(target, list):
        return "wells " + wells_text(target)  # "A1-H2, A3-H12": rectangles, not 96 names
    return _GROUP_WELLS.get(target, "all wells")


def step_text(step) -> str:
    """One instrument step as one instruction line that the rule parser reads back."""
    if isinstance(step, DispenseStep):
        volume = f"{amount(step.volume_ul, 'volume')}/well of " if step.volume_ul is not None \
            else ""
        where = f" (reservoir {step.reservoir})" if step.reservoir and not step.from_layout \
            else ""
        mix = (f", then mix by pipetting {step.mix_cycles} times" if step.mix_cycles else "")
        if mix and step.mix_volume_ul is not None:
            mix += f" with {amount(step.mix_volume_ul, 'volume')}"
        # a reaction's start, as the text asks it (read back by parse/time_limit.py)
        pace = (f", within {amount(step.spread_s, 'duration')} across the plate"
                if step.spread_s is not None else "")
        pace += ", as fast as possible" if step.promptly else ""
        return f"Add {volume}{step.reagent} to {_target(step.target)}{where}{mix}{pace}."
    if isinstance(step, TransferStep):
        volume = f"{amount(step.volume_ul, 'volume')} " if step.volume_ul is not None else ""
        mix = f", mixing {step.mix_cycles} times" if step.mix_cycles else ""
        if mix and step.mix_volume_ul is not None:
            mix += f" with {amount(step.mix_volume_ul, 'volume')}"
        if step.dilution_factor:
            mix += f" ({step.dilution_factor:g}-fold serial dilution)"
        reagent = f"of {step.reagent} " if step.reagent else ""
        return (f"Transfer {volume}{reagent}from wells {', '.join(step.sources)} to wells "
                f"{', '.join(step.targets)}{mix}.")
    if isinstance(step, RemoveStep):
        volume = f" {amount(step.volume_ul, 'volume')}/well" if step.volume_ul is not None \
            else " the liquid"
        return f"Aspirate{volume} from {_target(step.target)}."
    if isinstance(step, WashStep):
        volume = f" {amount(step.volume_ul, 'volume')}/well of" if step.volume_ul is not None \
            else ""
        where = f" (reservoir {step.reservoir})" if step.reservoir else ""
        times = "once" if step.repeats == 1 else f"{step.repeats} times"
        soak = (f", soaking {amount(step.soak_s, 'duration')} each cycle"
                if step.soak_s is not None else "")
        return f"Wash {_target(step.target)} {times} with{volume} {step.reagent}{where}{soak}."
    if isinstance(step, IncubateStep):
        parts = ["Incubate the plate"]
        if step.duration_s is not None:
            text = amount(step.duration_s, "duration")
            parts.append(text if text == "overnight" else f"for {text}")
        if step.temperature_c is not None:
            parts.append(f"at {amount(step.temperature_c, 'temperature')}")
        extras = []
        if step.shake_rpm is not None:
            extras.append(f"shaking at {amount(step.shake_rpm, 'speed')}")
        if step.covered is True:
            extras.append("covered")
        elif step.covered is False:
            extras.append("uncovered")
        if step.dark:
            extras.append("in the dark")
        return " ".join(parts) + "".join(f", {e}" for e in extras) + "."
    if isinstance(step, ShakeStep):
        parts = ["Shake the plate"]
        if step.duration_s is not None:
            parts.append(f"for {amount(step.duration_s, 'duration')}")
        if step.speed_rpm is not None:
            parts.append(f"at {amount(step.speed_rpm, 'speed')}")
        return " ".join(parts) + "."
    if isinstance(step, ReadStep):
        if step.mode == "fluorescence":
            details = []
            if step.excitation_nm is not None:
                details.append(f"excitation {number(step.excitation_nm)} nm")
            if step.emission_nm is not None:
                details.append("emission " + " and ".join(
                    f"{number(v)} nm" for v in (step.emission_nm, *step.extra_emission_nm)))
            details += settings_text(step)
            return ("Read fluorescence" + (f" ({', '.join(details)})" if details else "")
                    + _read_program(step) + ".")
        text = "Read luminescence" if step.mode == "luminescence" else "Read absorbance"
        if step.wavelength_nm is not None:
            text += f" at {amount(step.wavelength_nm, 'wavelength')}"
            # a two-filter luminescence read (BRET): "at 460 nm and 618 nm"
            text += "".join(f" and {number(v)} nm" for v in step.extra_emission_nm)
        settings = settings_text(step)
        if step.wavelength_nm is None and step.emission_nm is not None:
            # a luminescence read through a filter ("em 450 nm"): the filter is its setting
            settings.insert(0, "emission " + " and ".join(
                f"{number(v)} nm" for v in (step.emission_nm, *step.extra_emission_nm)))
        if step.reference_nm:
            settings.insert(0, "reference " + " and ".join(
                f"{number(r)} nm" for r in step.reference_nm))
        text += f" ({', '.join(settings)})" if settings else ""
        return text + _read_program(step) + "."
    if isinstance(step, LidStep):
        return "Put the lid on the plate." if step.action == "on" else "Remove the plate lid."
    if isinstance(step, HandStep):  # the robot pauses for it (compile/hand.py)
        return f"{step.instruction.rstrip('.')} (by hand: the robot pauses)."
    raise TypeError(f"not an instrument step: {step!r}")


def _read_program(step: ReadStep) -> str:
    """The reader temperature, kinetic cycle and time limit of a read, as text that reads
    back the same ("at 37 °C, at once and then every 2 min for 30 min")."""
    text = ""
    if step.temperature_c is not None:
        text += f" at {amount(step.temperature_c, 'temperature')}"
    interval = resolve(step.interval_s)
    if step.count > 1 and interval:
        text += (f", at once and then every {amount(interval, 'duration')} for "
                 f"{amount((step.count - 1) * interval, 'duration')} ({step.count} reads, "
                 "the plate staying in the reader)")
    if step.within_s is not None:
        text += ((", the first read" if step.count > 1 else "")
                 + f" within {amount(step.within_s, 'duration')}"
                 + (f" of {step.within_of}" if step.within_of else ""))
    return text


def render_tagged(protocol: StructuredProtocol, numbered: bool = False) -> str:
    """The tagged text: <KIT_TITLE>, <MANUAL> [1]-[4], <INSTRUMENT> [5]-[6].

    ``numbered`` writes each instrument step as "- 3. Read ..." with the 1-based number that
    warnings, findings and ``--set 3.volume=...`` name it by (structured.txt, the console,
    the web review); without it each is a "- " item (the text a validator reads)."""
    lines = ["<KIT_TITLE>", protocol.kit_title or "(untitled protocol)", "</KIT_TITLE>", "",
             "<MANUAL>"]
    for section, heading in _SECTIONS:
        lines.append(heading)
        chosen = [m for m in protocol.manual if m.section == section
                  or (section == "reagent preparation" and m.section == "other")]
        listed = [f"- {m.text}" for m in chosen]
        if section == "plate setup":  # what the plate holds before the run starts
            listed += [f"- {start.describe()}" for start in protocol.plate_start]
        lines += listed or ["- (none)"]
        lines.append("")
    lines.append("[4] Reagent-reservoir mapping")
    loading = [m for m in protocol.manual if m.section == "reservoir loading"]
    lines += [f"- Reservoir {r.reservoir}: {r.reagent}" + (" (wash)" if r.role == "wash" else "")
              + (f" (as stated: {r.strength})" if r.strength else "")
              for r in protocol.reservoirs] or ["- (no reservoir reagents)"]
    lines += [f"- {m.text}" for m in loading]
    lines += ["</MANUAL>", "", "<INSTRUMENT>", "[5] Executable automation steps"]
    # [6] holds the final readout; reads in the middle of a run stay in place
    split = len(protocol.instrument)
    while split and isinstance(protocol.instrument[split - 1], ReadStep):
        split -= 1
    # ("- 3. Read ...": the bullet kept, the text parses back the same as without numbers)
    items = [(f"- {n}. " if numbered else "- ") + step_text(s)
             for n, s in enumerate(protocol.instrument, start=1)]
    lines += items[:split] or ["- (none)"]
    lines += ["", "[6] Readout and QC"]
    lines += items[split:] or ["- (no read)"]
    lines.append("</INSTRUMENT>")
    return "\n".join(lines) + "\n"
