"""A note that corrects the volumes of earlier additions gives them their new volumes.

A spreadsheet or a notebook keeps its first plan and adds the fix below it: "CORRECTION (EK
12/11): use 20 uL std/sample + 180 uL FRAP reagent; all else same".  Read as written, the
note was one more addition after the read, and the additions kept their old volumes (310 µL
in a well that holds 250).  :func:`apply_volume_corrections` finds a line that opens with a
marker of ``lexicon/volume_corrections.yaml``, gives each earlier addition
whose liquid the note names (a word of four letters or more in common, "std" and "sample"
too) the volume the note gives it, and drops a step read from the note; a warning says each
change.
A note that names no earlier addition changes nothing; a note read as bench work stays
listed there.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import DispenseStep
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_volumes

_NAME_END = lazy_re(r"\s*(?:[+,;(]|\band\b|\bthen\b|\binstead\b|\bper\b|\bin\b|\binto\b|$)",
                    re.I)
_SHORT_WORDS = frozenset({"std", "stds", "wr", "cal", "tmb"})
"""Short names a lab writes for a liquid, kept as words to match."""


@cache
def _marker() -> re.Pattern[str]:
    words = "|".join(sorted(map(re.escape, map(str, lexicon("volume_corrections.yaml")
                                              ["markers"])), key=len, reverse=True))
    return re_compile(rf"^\W*(?:\d+\W+)?(?:{words})\b", re.I)


def _words(name: str) -> set[str]:
    return {w for w in re.findall(r"[a-z0-9]+", name.lower())
            if len(w) >= 4 or w in _SHORT_WORDS} | (
        {"standard"} if re.search(r"\bstds?\b", name, re.I) else set())


def _pairs(text: str) -> list[tuple[float, str]]:
    """(volume, liquid) for each "<volume> <liquid>" of the note."""
    found = []
    for volume in find_volumes(text):
        rest = text[volume.end:]
        rest = re.sub(r"^\s*(?:of\s+)?", "", rest)
        end = _NAME_END.search(rest)
        name = rest[:end.start()].strip() if end else rest.strip()
        if name and isinstance(volume.value, int | float):
            found.append((float(volume.value), name))
    return found


def apply_volume_corrections(drafts: list, warnings: list[str], text: str) -> list:
    """``drafts`` with each volume correction of ``text`` applied and the steps read from
    its note dropped (and ``warnings``' line that counted them as steps after the read)."""
    if not any(w in text.lower() for w in ("correct", "errat", "amend", "updat", "revis",
                                            "chang")):
        return drafts
    kept = list(drafts)
    for number, line in enumerate(text.split("\n"), 1):
        if not _marker().match(line.strip()):
            continue
        before = [d for d in kept if d.span.line < number and isinstance(d.step, DispenseStep)]
        changed = False
        for volume, name in _pairs(line):
            wanted = _words(name)
            best = max(before, key=lambda d: len(wanted & _words(d.step.reagent)), default=None)
            if best is None or not wanted & _words(best.step.reagent):
                continue
            old, best.step.volume_ul = best.step.volume_ul, volume
            best.step.warnings.append(
                f"line {number} corrects this addition to {volume:g} µL"
                + (f" (was {old:g} µL)" if isinstance(old, int | float) else ""))
            changed = True
        if changed:  # the note is no addition of its own
            kept = [d for d in kept if d.span.line != number]
            late = f"1 plate step(s) come after the final read (line(s) {number})"
            warnings[:] = [w for w in warnings if not w.startswith(late)]
    return kept


__all__ = ["apply_volume_corrections"]
