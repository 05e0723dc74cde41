"""Source accounting: every quantity of a procedure sentence of the *raw* text is used.

The text the user gave is split into sentences here, independently of the parser, with
hard-wrapped lines joined again (a line ending "... incubate for 60 minutes at" goes on
with the next one), so a line the parser lost cannot hide.  A *procedure* sentence is
one with a plate verb (``plateflow/assays/words.yaml``) that is neither advice ("Do not
...") nor preparation ("Dilute ... in tubes").  Each volume, time, temperature, speed,
wavelength and repeat count of such a sentence must be the value of some instrument
step (or, except for wavelengths, belong to a sentence that became a MANUAL item); the
rest are findings:

* ``source.qualifier_ignored`` (error): a step made from this very sentence lacks the
  value or has another (the 37 °C, the 500 rpm, the "on a shaker" of an incubation);
* ``source.unused_quantity`` (warning): no step uses the value;
* ``source.shaking_ignored`` / ``source.heating_ignored`` (warnings): the sentence says
  the plate is shaken or heated, with no speed or temperature read, and its incubation
  is static or at room temperature (shaking and hand steps' quantities:
  :mod:`plateflow.validate.accounting_steps`);
* ``source.sentence_dropped`` (warning): a procedure sentence with quantities that no
  step comes from (by the steps' source lines) and that is no MANUAL item: its values
  are not matched against other steps, where they could agree by chance.

Quantities of notes and preparation sentences are listed as notes ("not used").
The quantity readers are :mod:`plateflow.parse.quantities` (read-only use).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

from plateflow.assays import mentions, mentions_any
from plateflow.model.protocol import StructuredProtocol
from plateflow.model.quantities import Range, resolve
from plateflow.parse.json_exports import json_export_as_text
from plateflow.parse.questions import is_question
from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.validate.accounting_steps import hand_quantity, shaking_ignored
from plateflow.validate.findings import Finding, Location
from plateflow.yamlio import safe_load

KIND_FIELDS: dict[str, dict[str, tuple[str, ...]]] = {
    "volume": {"dispense": ("volume_ul", "mix_volume_ul"),
               "transfer": ("volume_ul", "mix_volume_ul"), "wash": ("volume_ul",),
               "remove": ("volume_ul",)},
    "duration": {"incubate": ("duration_s",), "shake": ("duration_s",), "wash": ("soak_s",)},
    "temperature": {"incubate": ("temperature_c",), "read": ("temperature_c",)},
    "speed": {"incubate": ("shake_rpm",), "shake": ("speed_rpm",)},
    "wavelength": {"read": ("wavelength_nm", "reference_nm", "excitation_nm", "emission_nm",
                            "extra_emission_nm")},
    "repeats": {"wash": ("repeats",), "dispense": ("mix_cycles",), "transfer": ("mix_cycles",)},
}
UNITS = {"volume": "µL", "duration": "s", "temperature": "°C", "speed": "rpm",
         "wavelength": "nm", "repeats": "x"}


@cache
def _words() -> dict[str, tuple[str, ...]]:
    text = (resources.files("plateflow.assays") / "words.yaml").read_text("utf-8")
    return {k: tuple(str(w).lower() for w in v) for k, v in safe_load(text).items()}


@dataclass
class Sentence:
    """One sentence of the raw text: its text and the 1-based lines it spans."""

    text: str
    first_line: int
    last_line: int

    def covers(self, line: int | None) -> bool:
        return line is not None and self.first_line <= line <= self.last_line


_LIST_MARK = re_compile(r"^\s*(?:[-*•#>]|\d+[.)]\s|\d+\.\d+\s|[a-z][.)]\s|step\s+\d+)", re.I)
_SPLIT = re_compile(r"(?<=[.!?;])\s+(?=[A-Z(\d])")


def sentences(text: str) -> list[Sentence]:
    """The sentences of ``text`` with their line spans (hard-wrapped lines joined)."""
    units: list[tuple[str, int, int]] = []
    continuation = _words()["continuation"]
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            units.append(("", number, number))
            continue
        if units and units[-1][0]:
            previous, first, _ = units[-1]
            last_word = previous.rsplit(None, 1)[-1].lower().strip(",")
            ends = previous.rstrip()[-1:] in ".!?:;"
            # ("... discard the\n100 µL": a wrapped line may start with the quantity)
            joins = not ends and (line[:1].islower() or last_word in continuation
                                  or previous.rstrip().endswith(",") or line[:1].isdigit())
            if joins and not (_LIST_MARK.match(line) and last_word not in continuation):
                units[-1] = (previous + " " + line, first, number)
                continue
        units.append((line, number, number))
    out: list[Sentence] = []
    for unit, first, last in units:
        if not unit:
            continue
        for part in _SPLIT.split(unit):
            if part.strip():
                out.append(Sentence(part.strip(), first, last))
    return out


def is_procedure(sentence: str) -> bool:
    """A sentence that does something to the plate (see the module doc)."""
    words = _words()
    low = sentence.lower().lstrip("-*•#>0123456789.)( \t[]")
    if any(low.startswith(w) for w in words["note_starts"]):
        return False
    if mentions_any(low, words["note_words"]) or mentions_any(low, words["change_reports"]):
        return False
    if is_question(sentence):
        return False  # a FAQ's or a thread's question; its answer or the procedure tells
    if not mentions_any(low, words["plate_verbs"]):
        return False
    first = low.split(None, 1)[0] if low.split() else ""
    if first.startswith(words["prep_verbs"]):
        return mentions_any(low, words["plate_words"])
    return True


MAX_WELL_UL = 3000.0
"""No microplate well holds more: a larger volume is a bottle or a tube (preparation)."""
_VOLUME_AFTER = re_compile(r"\s*(?:ml|µl|μl|ul|l)\b", re.I)
_STRENGTH = re_compile(r"\s*(?:\w+\s+)?(?:buffer|concentrat|solution|pbs|tbs|stock|dilut)")
_STRENGTH_BEFORE = re_compile(r"(?:buffer|pbs|tbs|solution|concentrate|reagent)[\s(]*$")


def _is_strength(sentence: str, found: Any) -> bool:
    """'1X wash buffer', 'Wash Buffer 1X', '(25X)': a concentration, not a count."""
    if not found.text.strip().lower().endswith(("x", "×")):
        return False
    after, before = sentence[found.end:found.end + 20].lower(), \
        sentence[max(0, found.start - 20):found.start].lower()
    return bool(_STRENGTH.match(after) or _STRENGTH_BEFORE.search(before)
                or "(" in before[-2:] or found.value == 1)


def _found(sentence: str) -> list[Any]:
    from plateflow.parse import quantities as q

    hits = (q.find_volumes(sentence) + q.find_durations(sentence)
            + q.find_temperatures(sentence) + q.find_speeds(sentence)
            + q.find_wavelengths(sentence) + q.find_repeats(sentence))
    out = []
    for hit in hits:
        if hit.kind not in KIND_FIELDS:
            continue
        if hit.kind == "volume" and (hit.per == "other" or max(_points(hit.value)) > MAX_WELL_UL):
            continue
        if hit.kind == "repeats" and (_is_strength(sentence, hit) or _VOLUME_AFTER.match(
                sentence[hit.end:hit.end + 6])):
            continue  # "1X buffer", "a total of 5 ml"
        if hit.kind == "duration" and hit.text.rstrip().endswith(("'", "′")) and \
                sentence[hit.end:hit.end + 1] in (",", "-") + tuple("0123456789"):
            continue  # a chemical locant (3,3',5,5'-tetramethylbenzidine), not minutes
        out.append(hit)
    return out


def _points(value: Any) -> list[float]:
    if value is None:
        return []
    if isinstance(value, list):
        return [float(v) for v in value]
    if isinstance(value, Range):
        return [p for p in (value.min, value.max, value.nominal) if p is not None]
    return [float(value)]


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-6 * max(abs(a), abs(b), 1.0)


def _matches(found: Any, stated: Any) -> bool:
    """Whether a step's value is the text's quantity (a hedged range: either end)."""
    if stated is None:
        return False
    wanted = found.value
    if isinstance(wanted, Range):
        if wanted.label == "room temperature":
            return any(18.0 <= p <= 25.0 for p in _points(stated))
        if isinstance(stated, Range):  # "overnight (12-16 h)": the ranges overlap
            return stated.min <= wanted.max + 1e-9 and wanted.min <= stated.max + 1e-9
        return any(wanted.min - 1e-9 <= p <= wanted.max + 1e-9 for p in _points(stated))
    options = [float(wanted), *[float(a) for a in found.alternatives]]
    if found.kind == "repeats" and found.role == "more":  # "3 more times" = 4 in all
        options.append(float(wanted) + 1)
    return any(_close(o, p) for o in options for p in _points(stated))


def _read_times(step: Any) -> list[Any]:
    """The times a read states: "every 2 min for 30 min, the first within 1 min"."""
    interval = resolve(step.interval_s)
    spans = [(step.count - 1) * interval, step.count * interval] if interval else []
    return [step.interval_s, step.within_s, *spans]


def _cycle_spans(protocol: StructuredProtocol) -> list[float]:
    """The time so far of each unrolled read cycle ("every 5 min for 30 min": waits and
    reads in turn), so the cycle's total is a stated time the steps use."""
    spans: list[float] = []
    total, reads = 0.0, 0
    for step in protocol.instrument:
        if step.op == "read":
            reads += 1
            if reads > 1 and total:
                spans.append(total)
        elif step.op == "incubate" and reads and resolve(step.duration_s) is not None:
            total += float(resolve(step.duration_s) or 0)
        else:
            total, reads = 0.0, 0
    return spans


def _values(protocol: StructuredProtocol, kind: str) -> list[Any]:
    """Every value the steps give a kind (consecutive washes' repeats summed too)."""
    out: list[Any] = []
    fields = KIND_FIELDS[kind]
    run = 0
    for step in protocol.instrument:
        for name in fields.get(step.op, ()):
            out.append(getattr(step, name, None))
        if kind == "repeats":
            if step.op == "wash":
                run += step.repeats
                out += [run, step.repeats + 1]  # "wash, then repeat twice" = 3 in all
                # "aspirate and wash, repeating the process three times for a total of
                # four washes": the repeats after the first wash
                out.append(step.repeats - 1)
            else:
                run = 0
    if kind == "duration":  # a kinetic read: its interval, its span, its time limit
        out += [v for s in protocol.instrument if s.op == "read" for v in _read_times(s)]
        out += _cycle_spans(protocol)
    if kind == "temperature":  # an incubation with no temperature runs at room temperature
        out += [22.0 for s in protocol.instrument if s.op == "incubate" and s.temperature_c is None]
    return [v for v in out if v is not None]


def _manual_lines(protocol: StructuredProtocol) -> list[str]:
    return [m.text.lower() for m in protocol.manual]


def _in_manual(sentence: Sentence, manual: Iterable[str]) -> bool:
    low = sentence.text.lower()
    return any(len(m) >= 12 and (m[:40] in low or low[:40] in m) for m in manual)


def _describe(found: Any) -> str:
    return found.text.strip() or f"{resolve(found.value):g} {UNITS[found.kind]}"


def check_accounting(text: str, protocol: StructuredProtocol) -> tuple[list[Finding], list[str]]:
    """Findings for unused quantities of procedure sentences, and notes for the others."""
    findings: list[Finding] = []
    notes: list[str] = []
    # an ELN's JSON export is read as the entry its strings show (the lines the steps'
    # spans count); its braces and escapes are no sentences of the procedure
    text = json_export_as_text(text)
    manual = _manual_lines(protocol)
    values = {kind: _values(protocol, kind) for kind in KIND_FIELDS}
    steps = list(protocol.instrument)
    spans = any(s.span is not None for s in steps)  # an LLM protocol may carry none
    for sentence in sentences(text):
        hits = _found(sentence.text)
        procedure = is_procedure(sentence.text)
        own = [(i, s) for i, s in enumerate(steps)
               if s.span is not None and sentence.covers(s.span.line)]
        if procedure and not any(h.kind == "speed" for h in hits):
            # (a stated speed is checked below)
            findings += shaking_ignored(sentence.text, sentence.first_line, own)
        if procedure and not any(h.kind == "temperature" for h in hits):
            findings += _heating_ignored(sentence, own)
        if not hits:
            continue
        in_manual = _in_manual(sentence, manual)
        if procedure and not own and not in_manual and spans and _must_own(sentence, hits,
                                                                           protocol):
            # Nothing was made of this sentence: its values may match other steps by
            # chance ("100 µL" of another addition), so they cannot vouch for it.
            findings.append(_dropped(sentence, hits))
            continue
        for found in hits:
            if any(_matches(found, v) for v in values[found.kind]):
                continue
            shown = _describe(found)
            if not procedure or (in_manual and found.kind != "wavelength"):
                where = "a MANUAL item" if in_manual else "a note"
                notes.append(f"not used by a step (line {sentence.first_line}, {where}): {shown}")
                continue
            if found.kind == "duration" and own and all(s.op == "read" for _, s in own):
                continue  # a reader's integration time ("1 s per well")
            # A step made from this sentence that lacks the value ignored it (error); one
            # that has another value may have read a different one of several (warning).
            takers = [(i, s) for i, s in own if s.op in KIND_FIELDS[found.kind]
                      and all(getattr(s, f, None) in (None, [])
                              for f in KIND_FIELDS[found.kind][s.op])]
            quote = sentence.text if len(sentence.text) <= 90 else sentence.text[:87] + "..."
            told = hand_quantity(found.text, shown, quote, sentence.first_line, own)
            if told is not None:  # the person reads it in the pause: say so, not "no step"
                findings.append(told)
            elif takers:
                index, step = takers[0]
                findings.append(Finding(
                    criterion="parameter_accuracy", check="source.qualifier_ignored",
                    severity="error", source="accounting",
                    location=Location(step=index, line=sentence.first_line),
                    message=f"'{shown}' in '{quote}' is not what step [{index + 1}] "
                            f"({step.op}) does",
                    fix=(f"join lines {sentence.first_line}-{sentence.last_line}: the "
                         f"sentence is broken over them and '{shown}' was lost"
                         if sentence.last_line > sentence.first_line else
                         f"write '{shown}' right after the {step.op} verb (e.g. 'Incubate 1 h "
                         "at 37 °C at 500 rpm'), or correct the value in the text")))
            else:
                findings.append(Finding(
                    criterion="completeness", check="source.unused_quantity",
                    severity="warning", source="accounting",
                    location=Location(line=sentence.first_line),
                    message=f"'{shown}' in '{quote}' is used by no step",
                    fix="write this as an instruction of its own (one line, e.g. 'Incubate 30 "
                        "min at 37 °C'), or remove it from the procedure if it is not a step"))
    return findings, notes


def _must_own(sentence: Sentence, hits: list[Any], protocol: StructuredProtocol) -> bool:
    """Whether a sentence needs a step of its own to be accounted for.

    Only additions and incubations do (a volume or a time): their values agree with
    other steps by chance too easily.  A wavelength, a temperature or a count alone is
    matched against all steps; "repeat ..." sentences and unrolled washes ("Wash
    (2/3)") are folded into the wash they repeat.
    """
    if mentions(sentence.text, "repeat") or mentions(sentence.text, "again"):
        return False
    unrolled = [h for h in hits if h.kind == "repeats" and h.role == "unrolled"]
    if unrolled:
        most = max((s.repeats for s in protocol.instrument if s.op == "wash"), default=0)
        if most >= max(int(resolve(h.value) or 0) for h in unrolled):
            return False
    return any(h.kind in ("volume", "duration") and not _named_before(sentence.text, h)
               for h in hits)


_BACK_REFERENCE = re.compile(r"\b(?:after|during|for|within|in|of)\s+the\s*$", re.I)


def _named_before(text: str, found: Any) -> bool:
    """``found`` is said as a value named before ("read straight away after the 30 min",
    "during the 2 h"): it refers to an earlier step's value, so needs no step of its own."""
    return found.kind == "duration" and bool(_BACK_REFERENCE.search(text[:found.start]))


def _dropped(sentence: Sentence, hits: list[Any]) -> Finding:
    quote = sentence.text if len(sentence.text) <= 90 else sentence.text[:87] + "..."
    shown = ", ".join(_describe(h) for h in hits)
    return Finding(
        criterion="completeness", check="source.sentence_dropped", severity="warning",
        source="accounting", location=Location(line=sentence.first_line),
        message=f"the procedure sentence '{quote}' ({shown}) became no step",
        fix="write it as one instruction on its own line (e.g. 'Add 100 µL of X to each "
            "well'), or move it out of the procedure if it is a note")


def _heating_ignored(sentence: Sentence, own: list[tuple[int, Any]]) -> list[Finding]:
    if not mentions_any(sentence.text, _words()["heated"]):
        return []
    incubations = [(i, s) for i, s in own if s.op == "incubate"]
    unheated = [(i, s) for i, s in incubations
                if not any(p > 25.0 for p in _points(s.temperature_c))]
    if not incubations or len(unheated) < len(incubations):
        return []
    index, _ = unheated[0]
    return [Finding(
        criterion="parameter_accuracy", check="source.heating_ignored", severity="warning",
        source="accounting", location=Location(step=index, line=sentence.first_line),
        message=f"the text puts the plate on a heater or in an incubator, but step "
                f"[{index + 1}] has no temperature above room temperature",
        fix="write the temperature with its unit in the sentence, e.g. 'incubate 20 min at "
            "37 °C'")]
