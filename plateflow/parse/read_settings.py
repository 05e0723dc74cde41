"""Reader settings beside a read ("bottom read", "gain 60", "25 flashes", "focal height 7 mm").

The settings a :class:`~plateflow.model.protocol.ReadStep` holds (the side the optics read
from, the gain, the flashes, the integration time: ``held`` in ``lexicon/read_settings.yaml``)
are set on the step (:func:`apply_settings`); the other settings of the reader become one
warning on the read so that the person sets them on the instrument: they are never dropped
without a word.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import ReadStep
from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon

_GAP = r"[\s-]+"  # words of a phrase stand apart by spaces or hyphens
_NUMBER = r"\d+(?:[.,]\d+)?"
_UNIT = r"(?:%|ms|msec|milliseconds?|µs|us|mm|nm|s|secs?|seconds?)"
_SECONDS = {"s": 1.0, "sec": 1.0, "secs": 1.0, "second": 1.0, "seconds": 1.0, "ms": 1e-3,
            "msec": 1e-3, "millisecond": 1e-3, "milliseconds": 1e-3, "µs": 1e-6, "us": 1e-6}
_NOT_OPTICS = r"(?!\s+of\s+(?:the\s+|each\s+)?(?:wells?|tubes?|reservoirs?|troughs?|vials?)\b)"
""""from the bottom of the wells" is where a tip aspirates, not the side the reader reads."""
_PLAIN = ("bottom", "top", "auto_gain")
_NUMBERED = ("gain", "flashes", "integration_s")


@cache
def _data() -> dict:
    return lexicon("read_settings.yaml")


def _numbered(words: str, name: str) -> str:
    """"gain 80", "gain: 100", "a gain of 120"; and, but for a gain, the number first ("25
    flashes", "1 s integration"): "Em 450/40 Gain 55" is gain 55, not the band's 40."""
    value = rf"(?P<{name}_v>{_NUMBER})\s*(?P<{name}_u>{_UNIT})?"
    stated = rf"(?:{words})\s*[:=]?\s*(?:of\s+|at\s+)?{value}"
    if name == "gain":
        return stated
    after = rf"(?<![/\d.,])(?P<{name}_a>{_NUMBER})[\s-]*(?P<{name}_b>{_UNIT})?[\s-]*"
    return rf"{stated}|{after}(?:{words})"


@cache
def _settings_re() -> re.Pattern[str]:
    data, held = _data(), _data()["held"]
    branches = [rf"(?P<{k}>(?:{phrase_alternation(held[k], gap=_GAP)}){_NOT_OPTICS})"
                for k in _PLAIN]
    branches += [rf"(?P<{k}>{_numbered(phrase_alternation(held[k], gap=_GAP), k)})"
                 for k in _NUMBERED]
    plain, numbered, micro = (phrase_alternation(data[key], gap=_GAP)
                              for key in ("phrases", "numbered", "microseconds"))
    us = rf"{_NUMBER}\s*(?:µs|us)"
    branches.append(rf"(?P<other>{plain}|(?:{numbered})\s*[:=]?\s*(?:of\s+|at\s+)?"
                    rf"{_NUMBER}\s*{_UNIT}?|{_NUMBER}\s*{_UNIT}?\s*(?:{numbered})|"
                    rf"(?:{micro})\s*[:=]?\s*(?:of\s+)?{us}|{us}[\s-]*(?:{micro}))")
    return re_compile(rf"(?<!\w)(?:{'|'.join(branches)})(?!\w)", re.I)


def _value(match: re.Match[str], name: str) -> tuple[float, str]:
    groups = match.groupdict()
    number = groups[f"{name}_v"] or groups.get(f"{name}_a")
    unit = groups[f"{name}_u"] or groups.get(f"{name}_b") or ""
    return float(number.replace(",", ".")), unit.lower()


def _held(match: re.Match[str]) -> tuple[str, object] | None:
    """The field and value a setting gives the read, or None when no field holds it as
    written (a gain in %, a fraction of a flash, an integration time without its unit)."""
    kind = match.lastgroup
    if kind in ("bottom", "top"):
        return "read_from", kind
    if kind == "auto_gain":
        return "gain", "auto"
    if kind not in _NUMBERED:
        return None
    value, unit = _value(match, kind)
    if kind == "gain":
        return ("gain", value) if not unit else None
    if kind == "flashes":
        return ("flashes", int(value)) if not unit and value == int(value) and value else None
    scale = _SECONDS.get(unit)
    return ("integration_s", round(value * scale, 9)) if scale and value else None


def _found(text: str) -> tuple[list[tuple[str, object, str]], list[str]]:
    held: list[tuple[str, object, str]] = []
    others: list[str] = []
    for match in _settings_re().finditer(text):
        setting = re.sub(r"\s+", " ", match.group(0).strip())
        field = _held(match)
        if field is not None:
            held.append((*field, setting))
        elif setting.lower() not in (f.lower() for f in others):
            others.append(setting)
    return held, others


def read_settings(text: str) -> list[str]:
    """The reader settings ``text`` states, in order, as written."""
    held, others = _found(text)
    return [said for _, _, said in held] + others


def apply_settings(step: ReadStep, text: str) -> str | None:
    """Set the settings of ``text`` a read holds on ``step`` (one it already has is kept);
    return one warning naming the rest ("focal height 7 mm", a second, different gain, "top
    and bottom"), or None when there are none."""
    held, others = _found(text)
    values: dict[str, list[tuple[object, str]]] = {}
    for name, value, said in held:
        values.setdefault(name, []).append((value, said))
    for name, stated in values.items():
        distinct = list(dict.fromkeys(v for v, _ in stated))
        if len(distinct) > 1 or getattr(step, name) not in (None, distinct[0]):
            others += [said for _, said in stated]  # two sides, two gains: the person picks
            continue
        setattr(step, name, distinct[0])
    if not others:
        return None
    return f"reader settings kept as a note, set them on the reader: {', '.join(others)}"


def merge_settings(into: ReadStep, other: ReadStep) -> None:
    """A restated read merged into ``into`` gives it the settings it lacks."""
    for name in ("read_from", "gain", "flashes", "integration_s"):
        if getattr(into, name) is None:
            setattr(into, name, getattr(other, name))
    for value in other.extra_emission_nm:
        if value not in into.extra_emission_nm and value != into.emission_nm:
            into.extra_emission_nm.append(value)


@cache
def _label_re() -> re.Pattern[str]:
    labels = phrase_alternation(_data()["labels"], gap=_GAP)
    return re_compile(rf"^\s*(?:{labels})\b[^:.;]{{0,30}}:", re.I)


def is_settings_label(text: str) -> bool:
    """``text`` opens with a label of the reader's settings ("Reader settings requested: ..."):
    the settings of a read stated elsewhere, no read of its own."""
    return "settings" in text[:60].lower() and bool(_label_re().match(text))
