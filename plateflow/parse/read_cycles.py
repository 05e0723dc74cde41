"""Repeated reads: "read at 15, 30, 45 and 60 min", "measure every 10 min for 1 h".

A read stated at several time points is a cycle of waits and reads on the plate: the
plate waits until the first time point, is read, waits until the next one, and so on.
:func:`read_cycle` turns such a statement into the waits before each read (seconds; a
wait of 0 is a read at once).  "Every N min for T" is the reads at N, 2N, ..., T (T/N
reads), or at 0, N, ..., T (T/N + 1 reads) where the text starts reading at once
("immediately", "kinetic", "read at once and then every ...", "the first read within 1
min": ``lexicon/read_cycles.yaml``) or where the cycle is the reader's own program, which
reads at its start (:meth:`ReadCycle.run`).

A cycle the reader runs by itself ("kinetic mode", "a reader program"), one of more
than :data:`MAX_READS` reads, or one whose reads are too close together for the plate
to leave the reader between them (``reader_interval_s`` of the table), is one kinetic
read (``ReadStep.count`` reads ``interval_s`` apart, the plate staying in the reader),
never a single read: see :func:`cycle_steps`.

The sentence that states read cycles can say what they are in the passive ("readings
are taken at ...", "the absorbance is recorded after ..."): :func:`is_passive_read`
recognizes a reading noun as the subject of such a verb.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

MAX_READS = 12
"""More time points than this is a kinetic run for the reader, not steps of the protocol."""

_UNIT_SECONDS = {"s": 1, "sec": 1, "secs": 1, "second": 1, "seconds": 1,
                 "min": 60, "mins": 60, "minute": 60, "minutes": 60,
                 "h": 3600, "hr": 3600, "hrs": 3600, "hour": 3600, "hours": 3600}
_UNIT = r"(?:seconds?|secs?|minutes?|mins?|hours?|hrs?|min|s|h)\b"
_NUMBER = r"\d+(?:\.\d+)?"
_SEP = r"\s*(?:,\s*and|,|and|&)\s*"
_AT_TIMES = lazy_re(
    rf"\b(?:at|after)\s+(?:time\s+points?\s+(?:of\s+)?)?(?P<list>{_NUMBER}"
    rf"(?:\s*{_UNIT})?(?:{_SEP}{_NUMBER}(?:\s*{_UNIT})?)*{_SEP}{_NUMBER})"
    rf"\s*(?P<unit>{_UNIT})", re.I)
_EVERY = lazy_re(
    rf"\b(?:every|each)\s+(?P<n>{_NUMBER})?\s*(?P<unit>{_UNIT})\s+"
    rf"(?:for|over|during|up\s+to|until)\s+(?:a\s+total\s+of\s+|the\s+next\s+)?"
    rf"(?P<total>{_NUMBER})\s*(?P<tunit>{_UNIT})\b", re.I)
_INTERVALS = lazy_re(
    rf"\bat\s+(?P<n>{_NUMBER})\s*[- ]?\s*(?P<unit>{_UNIT})\s+intervals?\s+"
    rf"(?:for|over|during|up\s+to)\s+(?:a\s+total\s+of\s+)?(?P<total>{_NUMBER})\s*"
    rf"(?P<tunit>{_UNIT})\b", re.I)
_READING_SUBJECT = lazy_re(
    r"\b(?:readings?|reads?|measurements?|absorbances?|fluorescences?|luminescences?|"
    r"OD\s*\d*|optical\s+densit(?:y|ies)|signals?|emissions?|light(?:\s+output)?|"
    r"(?:photon\s+)?counts)\s*$", re.I)
_SIGNAL_VERBS = frozenset({"integrate", "count"})
"""Verbs a reader does to a signal: "integrate the luminescence for 1 s", "the light output is
integrated over 5 s", "count the luminescence 0.5 s per well" (with another object they are
the person's work: "count the cells", "integrate the peaks")."""
_PASSIVE_READ_VERBS = frozenset({"take", "record", "make", "perform", "do", "collect",
                                 "acquire", "obtain", "read", "measure", "detect",
                                 *_SIGNAL_VERBS})
_TAKE_VERBS = frozenset({"take", "make", "perform", "collect", "acquire", "obtain",
                         *_SIGNAL_VERBS})
"""Verbs whose object can be the read itself: "take readings", "perform the measurements"."""


def _seconds(value: str, unit: str) -> float:
    key = unit.lower()
    return float(value) * _UNIT_SECONDS.get(key, _UNIT_SECONDS.get(key.rstrip("s"), 60))


@cache
def _table() -> dict:
    return lexicon("read_cycles.yaml")


@cache
def _cues() -> dict[str, re.Pattern[str]]:
    data = _table()
    return {key: re_compile(r"(?<!\w)(?:" + "|".join(
        r"[\s-]+".join(map(re.escape, p.split()))
        for p in sorted(data[key], key=len, reverse=True)) + r")(?!\w)", re.I)
        for key in ("starts_now", "program")}


def reader_interval_s() -> float:
    """Reads at most this far apart are the reader's own program (``read_cycles.yaml``)."""
    return float(_table()["reader_interval_s"])


@dataclass(frozen=True)
class ReadCycle:
    """The reads of one read statement: ``waits[i]`` seconds before read ``i``."""

    waits: tuple[float, ...]
    program: bool = False
    """The text says the reader runs the cycle itself ("kinetic mode", "reader program")."""
    every: bool = False
    """Stated as "every N for T" (not as time points): a reader's program of it reads at its
    start too, as reader software counts a kinetic run (T/N + 1 reads, see :meth:`run`)."""

    @property
    def count(self) -> int:
        return len(self.waits)

    @property
    def interval_s(self) -> float | None:
        """The time between reads when it is the same throughout, else None."""
        gaps = set(self.waits[1:])
        return gaps.pop() if len(gaps) == 1 else None

    @property
    def kinetic(self) -> bool:
        """One reader program: the text says so, too many reads for steps of their own, or
        reads too close together for the plate to leave the reader (evenly spaced: a
        reader program repeats one interval)."""
        interval = self.interval_s
        return interval is not None and (self.program or self.count > MAX_READS
                                         or 0 < interval <= reader_interval_s())

    def run(self) -> ReadCycle:
        """The reads as they are run: a kinetic "every N for T" reads at 0, N, ..., T (a
        reader's kinetic run starts with a read); other cycles as stated."""
        if self.kinetic and self.every and self.waits[0] > 0:
            return ReadCycle((0.0, *self.waits), self.program, self.every)
        return self


def read_cycle(clause: str, sentence: str = "") -> ReadCycle | None:
    """The reads of a read stated at several time points; None for one read.

    "at 15, 30, 45 and 60 min" -> waits (900, 900, 900, 900); "at 0, 10 and 20 min" ->
    (0, 600, 600); "every 15 min for 1 h" -> four waits of 900 s; "immediately, then every
    15 min for 1 h" -> (0, 900, 900, 900, 900).  The cues may stand anywhere in the
    ``sentence`` of the clause ("Immediately, read ...").
    """
    cues = _cues()
    cued = f"{clause} {sentence}"
    program = bool(cues["program"].search(cued))
    match = _AT_TIMES.search(clause)
    if match:
        unit = match.group("unit")
        points = [_seconds(v, unit) for v in re.findall(_NUMBER, match.group("list"))]
        if len(points) < 2 or any(b <= a for a, b in zip(points, points[1:], strict=False)):
            return None  # "at 450 and 630 nm" never gets here (a unit of time is required)
        waits = [points[0]] + [b - a for a, b in zip(points, points[1:], strict=False)]
        return ReadCycle(tuple(waits), program)
    # "Start reading at once, every 15 min for 1 h": the cycle may be a clause of its own
    match = _EVERY.search(clause) or _INTERVALS.search(clause) or _EVERY.search(sentence) \
        or _INTERVALS.search(sentence)
    if match:
        step = _seconds(match.group("n") or "1", match.group("unit"))
        total = _seconds(match.group("total"), match.group("tunit"))
        count = int(total / step + 1e-6) if step else 0
        now = bool(cues["starts_now"].search(cued))
        waits = ([0.0] if now else []) + [step] * count
        if len(waits) >= 2:
            return ReadCycle(tuple(waits), program, every=True)
    return None


_READ_CLAUSE = lazy_re(
    r"^\W*(?:(?:and|then|immediately|now)\W+)*(?:take|read|measure|record|monitor|perform|"
    r"start|begin|repeat)\b", re.I)


def cycle_context(clause: str, clauses: list[str]) -> str:
    """The other clauses of the sentence that can say when ``clause``'s reads are
    ("Immediately, read ...", "..., every 15 min for 1 h"): not those that are reads of their
    own ("take the first reading at once, then read every 15 min")."""
    return " ".join(c for c in clauses if c != clause and not _READ_CLAUSE.match(c))


def read_times(clause: str) -> list[float]:
    """The waits (s) before each read of a cycle unrolled into steps; [] for one read or a
    kinetic read (:attr:`ReadCycle.kinetic`)."""
    cycle = read_cycle(clause)
    if cycle is None or cycle.kinetic:
        return []
    return list(cycle.waits)


def is_passive_read(subject: str, verb: str) -> bool:
    """ "The fluorescence readings are taken ...", "Absorbance was recorded ...": a read."""
    return verb in _PASSIVE_READ_VERBS and bool(_READING_SUBJECT.search(subject.strip(" ,")))


_HEAD_END = lazy_re(r"\s+(?:at|after|every|each|in|on|with|from|of|using|for|over|per|during)\b")


def is_reading_object(obj: str, verb: str) -> bool:
    """ "Take OD 600 readings ...", "make fluorescence measurements ...": the object is a read."""
    head = _HEAD_END.split(obj.strip(), maxsplit=1)[0]
    if verb not in _TAKE_VERBS or re.match(r"(?:not|no|never)\b", head, re.I):
        return False  # "Do not read at 405 nm" is no read at all
    return bool(_READING_SUBJECT.search(head.strip(" ,.")))


def cycle_steps(read_text: str, cycle: ReadCycle,
                temperature: float | None) -> list[tuple[object, bool]]:
    """The incubate/read steps of a read at several time points.

    An unrolled cycle is a wait before each read (none for a read at once); a kinetic
    one is its first wait, if any, and one read of ``cycle.count`` reads.  Each step comes
    with whether it names its mode (a read's ``mode_named`` flag).
    """
    from plateflow.model.protocol import IncubateStep
    from plateflow.parse.steps import build_read

    steps: list[tuple[object, bool]] = []
    cycle = cycle.run()
    if cycle.kinetic:
        if cycle.waits[0] > 0:
            steps.append((IncubateStep(duration_s=cycle.waits[0], temperature_c=temperature),
                          True))
        read, named = build_read(read_text)
        read.count, read.interval_s = cycle.count, cycle.interval_s
        steps.append((read, named))
        return steps
    for wait in cycle.waits:
        if wait > 0:
            steps.append((IncubateStep(duration_s=wait, temperature_c=temperature), True))
        steps.append(build_read(read_text))
    return steps
