"""The expected steps of a case as a :class:`StructuredProtocol`, for the command-layer GT.

The command layer's ground truth is "the compiler's output for the expected
steps" (seed section 3.2).  FORMAT.md labels are made for scoring, not for
compiling: values may be lists or ranges, reagents are phrase lists, wells are
not named and unstated parameters are left out.  This module turns a label into
the one protocol a careful reader would hand the compiler, by fixed rules:

* a number is used as is; a list of accepted numbers uses its first one; a range
  becomes a :class:`Range` (the compiler's :func:`resolve` rule picks its value),
  except temperatures, whose range is read at its midpoint ("2-8 °C" -> 5 °C);
  ``"RT"`` is :func:`room_temperature`;
* a reagent is named by its first phrase; a dispense whose phrases name sample-like
  liquids (standard, sample, blank, control ...) draws each well's own liquid from
  the layout, restricted to standards or samples when only those are named (when
  the layout pools every well into one liquid, the label's phrases name it too);
* a transfer is the in-plate serial dilution of the calibrants: level 1 -> 2 -> ...
  by replicate; before it, the sample-like dispense fills the top level only and a
  reagent dispense (the diluent) fills the lower levels and the blanks;
* every other step targets all used wells.

A parameter the label does not state but the compiler needs (a wash without a
volume, a shake without a time) gets the platform's technique default (or
:data:`DEFAULTS` for values the platform does not default, such as a dispense
volume), and the step is marked *defaulted*: its command block is left out of the
score (neither credit nor penalty), as FORMAT.md leaves unstated parameters unscored.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from plateflow.model.layout import SAMPLE_LIKE_ROLES, PlateLayout, WellRole
from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    ReadStep,
    RemoveStep,
    ShakeStep,
    StructuredProtocol,
    TransferStep,
    WashStep,
)
from plateflow.model.quantities import Range, room_temperature

SAMPLE_WORDS = ("standard", "std", "calibra", "sample", "blank", "zero", "control", "ctrl",
                "specimen", "unknown", "serum", "sera", "plasma", "supernatant", "lysate",
                "extract", "patient")
"""Words that make a dispensed liquid one of the layout's own (per-well) liquids."""

STANDARD_WORDS = ("standard", "std", "calibra")
REAGENT_WORDS = ("diluent", "buffer", "conjugate", "reagent", "antibody")
"""A phrase with one of these names a reagent even if it mentions standards or samples."""

DEFAULTS: dict[str, float] = {
    # used only on a platform without technique defaults (Platform.defaults)
    "wash_volume_fraction": 0.8,  # of the well capacity, the usual plate-washer fill
    "shake_duration_s": 10.0,
    "shake_speed_rpm": 300.0,
    "incubate_duration_s": 60.0,
    "dispense_volume_fraction": 0.25,
    "absorbance_nm": 450.0,
    "excitation_nm": 485.0,
    "emission_nm": 535.0,
}
"""Values for parameters the compiler needs and a label leaves out (see module doc)."""


@dataclass
class ExpectedProtocol:
    """The converted protocol plus what the metric needs to know about it."""

    protocol: StructuredProtocol
    defaulted: set[int] = field(default_factory=set)
    """Indexes of steps that needed a :data:`DEFAULTS` value (unscored blocks)."""
    phrases: dict[str, list[str]] = field(default_factory=dict)
    """Reagent liquid name -> the label's accepted phrases (for naming-tolerant matching)."""


def fold(text: str) -> str:
    """FORMAT.md's text folding: lowercase, hyphens and white space to single spaces."""
    return " ".join(text.lower().replace("-", " ").split())


def is_sample_like(phrases: list[str]) -> bool:
    """True when a dispense's phrases name per-well layout liquids, not one reagent."""
    first = fold(phrases[0]) if phrases else ""
    if any(word in first for word in REAGENT_WORDS):
        return False
    return any(word in fold(p) for p in phrases for word in SAMPLE_WORDS)


def _number(value: Any, *, temperature: bool = False) -> float | Range | None:
    if value is None:
        return None
    if value == "RT":
        return room_temperature()
    if isinstance(value, list):
        return float(value[0])
    if isinstance(value, dict):
        low, high = float(value["min"]), float(value["max"])
        if temperature:
            return Range(min=low, max=high, nominal=(low + high) / 2)
        return Range(min=low, max=high)
    return float(value)


def _levels(layout: PlateLayout) -> list[list[str]]:
    """Calibrant wells per level, highest concentration first, each in replicate order."""
    by_level: dict[int, list[tuple[int, int, str]]] = {}
    order = {name: i for i, name in enumerate(layout.plate.wells())}
    for item in layout.wells:
        if item.role is WellRole.CALIBRANT and item.level is not None:
            by_level.setdefault(item.level, []).append(
                (item.replicate or 1, order[item.well], item.well))
    return [[w for _, _, w in sorted(by_level[level])] for level in sorted(by_level)]


def _group(phrases: list[str], layout: PlateLayout) -> str:
    folded = [fold(p) for p in phrases]
    names_standards = any(w in p for p in folded for w in STANDARD_WORDS)
    names_others = any(w in p for p in folded for w in SAMPLE_WORDS if w not in STANDARD_WORDS)
    group = "sample_like"
    if names_standards and not names_others:
        group = "standards"
    elif names_others and not names_standards and not any(
            w in p for p in folded for w in ("blank", "zero", "control", "ctrl")):
        group = "samples"
    # a layout without such wells (the default layout is all samples) takes every
    # sample-like well instead of compiling to an empty target
    return group if layout.select(group) else "sample_like"


def expected_protocol(steps: list[dict[str, Any]], layout: PlateLayout,
                      well_capacity_ul: float = 360.0, title: str = "",
                      technique: Any = None) -> ExpectedProtocol:
    """Convert FORMAT.md expected steps into the protocol the compiler gets for the GT.

    ``technique`` is the platform's handling defaults (``Platform.defaults``): where the
    label is silent about a wash volume or a shake, the GT uses the robot's own technique,
    the values the compiler gives a prediction that is silent too.
    """
    wash_default = round(well_capacity_ul * DEFAULTS["wash_volume_fraction"])
    shake_s, shake_rpm = DEFAULTS["shake_duration_s"], DEFAULTS["shake_speed_rpm"]
    if technique is not None:
        wash_default = technique.wash_volume(layout.plate.size) or wash_default
        shake_s, shake_rpm = technique.shake_duration_s, technique.shake_rpm
    levels = _levels(layout)
    pooled = {w.liquid() for w in layout.wells if w.role in SAMPLE_LIKE_ROLES}
    first_transfer = next((i for i, s in enumerate(steps) if s["op"] == "transfer"), None)
    lower_levels = [w for level in levels[1:] for w in level] + layout.wells_with_role(
        WellRole.BLANK)
    out = ExpectedProtocol(protocol=StructuredProtocol(kit_title=title))
    instrument = out.protocol.instrument

    wash_name = ""  # washes that name no liquid reuse the last one named
    filled = False  # whether an earlier step put liquid in the wells

    def needed(index: int, value: float | Range | None, default: float) -> float | Range:
        if value is None:
            out.defaulted.add(index)
            return default
        return value

    for index, step in enumerate(steps):
        op = step["op"]
        phrases = [str(p) for p in step.get("reagent", [])]
        before_series = first_transfer is not None and index < first_transfer
        filled = filled or op in ("dispense", "transfer")
        if op == "dispense":
            volume = needed(index, _number(step.get("volume_ul")),
                            well_capacity_ul * DEFAULTS["dispense_volume_fraction"])
            if is_sample_like(phrases):
                group = _group(phrases, layout)
                target: Any = group
                if before_series and group == "standards" and levels:
                    target = levels[0]
                instrument.append(DispenseStep(reagent=phrases[0], volume_ul=volume,
                                               from_layout=True, target=target))
                if len(pooled) == 1:
                    # one pooled liquid (the default layout): any accepted phrase names it
                    out.phrases.setdefault(next(iter(pooled)), phrases)
            else:
                name = phrases[0] if phrases else "reagent"
                out.phrases.setdefault(name, phrases or [name])
                target = lower_levels if before_series and lower_levels else "all"
                instrument.append(DispenseStep(reagent=name, volume_ul=volume, target=target))
        elif op == "transfer":
            sources = [w for a, b in zip(levels, levels[1:], strict=False)
                       for w in a[: len(b)]]
            targets = [w for a, b in zip(levels, levels[1:], strict=False)
                       for w in b[: len(a)]]
            volume = needed(index, _number(step.get("volume_ul")),
                            well_capacity_ul * DEFAULTS["dispense_volume_fraction"])
            instrument.append(TransferStep(reagent=phrases[0] if phrases else "",
                                           volume_ul=volume, sources=sources, targets=targets))
        elif op == "remove" and instrument and isinstance(instrument[-1], TransferStep) \
                and instrument[-1].targets:
            # right after the serial transfer: the last level's surplus (the transfer volume)
            series = instrument[-1]
            last = [t for t in series.targets if t not in series.sources]
            instrument.append(RemoveStep(volume_ul=series.volume_ul, target=last))
        elif op == "remove":
            # emptying wells this run never filled (a storage buffer) needs a volume
            volume = None if filled else needed(
                index, None, well_capacity_ul * DEFAULTS["dispense_volume_fraction"])
            instrument.append(RemoveStep(volume_ul=volume))
        elif op == "wash":
            repeats = _number(step.get("repeats"))
            count = 1 if repeats is None else max(1, round(
                repeats.min if isinstance(repeats, Range) else repeats))
            volume = needed(index, _number(step.get("volume_ul")), wash_default)
            name = phrases[0] if phrases else (wash_name or "wash buffer")
            wash_name = name
            out.phrases.setdefault(name, phrases or ["wash"])
            instrument.append(WashStep(repeats=count, volume_ul=volume, reagent=name))
        elif op == "incubate":
            instrument.append(IncubateStep(
                duration_s=needed(index, _number(step.get("duration_s")),
                                  DEFAULTS["incubate_duration_s"]),
                temperature_c=_number(step.get("temperature_c"), temperature=True),
                shake_rpm=_number(step.get("shake_rpm")),
            ))
        elif op == "shake":
            instrument.append(ShakeStep(
                duration_s=needed(index, _number(step.get("duration_s")), shake_s),
                speed_rpm=needed(index, _number(step.get("speed_rpm")), shake_rpm),
            ))
        elif op == "read":
            modes = [fold(m) for m in step.get("mode", [])]
            mode = next((m for m in ("fluorescence", "luminescence", "absorbance")
                         if any(m in text for text in modes)), "absorbance")
            wavelength = _number(step.get("wavelength_nm"))
            if mode == "absorbance":
                wavelength = needed(index, wavelength, DEFAULTS["absorbance_nm"])
            reference = step.get("reference_nm")
            references = [] if reference is None else (
                [float(reference["min"])] if isinstance(reference, dict)
                else [float(reference[0])] if isinstance(reference, list) else [float(reference)])
            excitation = step.get("excitation_nm")
            emission = step.get("emission_nm")
            excitation = None if excitation is None else _first(excitation)
            emission = None if emission is None else _first(emission)
            if mode == "fluorescence":
                excitation = float(needed(index, excitation, DEFAULTS["excitation_nm"]))
                emission = float(needed(index, emission, DEFAULTS["emission_nm"]))
            instrument.append(ReadStep(mode=mode, wavelength_nm=wavelength,
                                       reference_nm=references, excitation_nm=excitation,
                                       emission_nm=emission))
    return out


def _first(value: Any) -> float:
    if isinstance(value, list):
        return float(value[0])
    if isinstance(value, dict):
        return (float(value["min"]) + float(value["max"])) / 2
    return float(value)
