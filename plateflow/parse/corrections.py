"""A correction later in the text: "the incubation is 45 min, not 30" changes that wait;
"the wash after the anti-dig step is 4x not 3x" changes that wash's count.

A forwarded e-mail or a revised note puts the correction above (or below) the method it
corrects ("Sorry, one correction: the incubation is 45 min, not 30 - we changed it").  The
method still says 30 min; the writer's last word is 45.  :func:`apply_corrections` finds such
a sentence (a wait named, its new time, "not" and the old number) and gives every wait of the
old time the new one.  A wait of another time is left alone: "incubate 30 min, not 60" said
as emphasis finds no 60-minute wait to change.

A wash count is corrected the same way, on the washes of the old count; "the wash after the
X step" (or "the last wash") picks one of them: the first such wash after the addition of
X.  When none fits, nothing changes.  A wash volume too: "our washer only does 300 ul per
cycle, so it's 6 x 300 uL, not 350" gives the washes of 350 µL 300 µL.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import DispenseStep, IncubateStep, WashStep
from plateflow.model.quantities import resolve
from plateflow.parse.durations import find_durations
from plateflow.parse.lazy import lazy_re

_CORRECTION = lazy_re(
    r"\b(?:the\s+)?(?:(?:first|second|last|final|main)\s+)?(?:incubation|wait|soak)"
    r"(?:\s+time)?\s+(?:is|was|should\s+be|must\s+be|has\s+to\s+be)\s+(?P<new>[^,;.]{1,30}?)"
    r",?\s+not\s+(?P<old>\d+(?:[.,]\d+)?)(?P<unit>\s*[a-zµ]+)?", re.I)
"""The wait named, "is" and the new time, "not" and the old number (its unit may be left
out: it is the new time's)."""


def corrected_waits(text: str) -> list[tuple[float, float]]:
    """(old seconds, new seconds) of each wait correction the text states."""
    pairs = []
    for match in _CORRECTION.finditer(text):
        new = find_durations(match.group("new"))
        if len(new) != 1:
            continue
        unit = (match.group("unit") or new[0].unit or "").strip()
        old = find_durations(f"{match.group('old')} {unit}")
        seconds_new, seconds_old = resolve(new[0].value), resolve(old[0].value) if old else None
        if seconds_new and seconds_old and seconds_new != seconds_old:
            pairs.append((float(seconds_old), float(seconds_new)))
    return pairs


_WASH_CORRECTION = lazy_re(
    r"\b(?:the\s+)?(?:(?P<which>first|last|final)\s+)?wash(?:es|ing)?(?:\s+steps?)?"
    r"(?:\s+(?:after|following)\s+(?:the\s+)?(?P<after>[^,;.()]{1,40}?)"
    r"(?:\s+(?:step|incubation|addition))?)?\s+(?:is|are|was|should\s+be|must\s+be)\s+"
    r"(?P<new>\d{1,2})\s*(?:x|×|times)\b,?\s+not\s+(?P<old>\d{1,2})\s*(?:x|×|times)?", re.I)
"""The wash named (perhaps by the step before it or its place), "is" and the new count,
"not" and the old one."""


_WASH_VOLUME_CORRECTION = lazy_re(
    r"\b(?P<new>\d{2,4}(?:[.,]\d+)?)\s*(?:µl|μl|ul|microlit(?:er|re)s?)\b(?:\s*(?:per|/|a|each)\s*"
    r"(?:well|cycle|wash))?,?\s+not\s+(?P<old>\d{2,4}(?:[.,]\d+)?)(?:\s*(?:µl|μl|ul)\b)?", re.I)
"""A volume, "not" and the old one ("it's 6 x 300 uL, not 350"): in a sentence about the wash
(:data:`_WASH_WORDS`), the washes' new volume."""
_WASH_WORDS = lazy_re(r"\bwash(?:es|ing|er)?\b|\bcycles?\b", re.I)


def corrected_wash_volumes(text: str) -> list[tuple[float, float]]:
    """(old µL, new µL) of each wash volume correction the text states: a sentence that
    names the wash (or its washer, its cycles) and says "<new> µL, not <old>"."""
    pairs = []
    for match in _WASH_VOLUME_CORRECTION.finditer(text):
        start = max(text.rfind(".", 0, match.start()), text.rfind("\n\n", 0, match.start()))
        if not _WASH_WORDS.search(text, start + 1, match.end()):
            continue  # "add 50 µL, not 100" alone: emphasis of an addition, not a wash's
        new, old = (float(match.group(g).replace(",", ".")) for g in ("new", "old"))
        if new != old:
            pairs.append((old, new))
    return pairs


def _fold(text: str) -> str:
    return " ".join(re.sub(r"[-\s]+", " ", text.lower()).split())


def _corrected_washes(drafts, match: re.Match[str]) -> list:
    """The washes of the old count that ``match`` names (all of them when it names none)."""
    old = int(match.group("old"))
    washes = [(i, d.step) for i, d in enumerate(drafts)
              if isinstance(d.step, WashStep) and d.step.repeats == old]
    if match.group("which"):
        return [washes[0 if match.group("which").lower() == "first" else -1][1]] \
            if washes else []
    after = match.group("after")
    if not after:
        return [step for _, step in washes]
    key = _fold(after)
    for index, step in washes:
        previous = next((d.step for d in reversed(drafts[:index])
                         if isinstance(d.step, DispenseStep)), None)
        if previous is not None and key in _fold(previous.reagent):
            return [step]
    return []


def apply_corrections(drafts, text: str) -> None:
    """Give each wait of a corrected time (``drafts``: the steps read) its new time, and each
    corrected wash its new count."""
    if "not" not in text:
        return
    for match in _WASH_CORRECTION.finditer(text):
        for step in _corrected_washes(drafts, match):
            step.repeats = int(match.group("new"))
            step.warnings.append(f"the text corrects this wash to {step.repeats} cycles")
    for old, new in corrected_wash_volumes(text):
        for draft in drafts:
            if isinstance(draft.step, WashStep) and draft.step.volume_ul == old:
                draft.step.volume_ul = new
                draft.step.warnings.append(f"the text corrects this wash to {new:g} µL")
    for old, new in corrected_waits(text):
        for draft in drafts:
            step = draft.step
            if isinstance(step, IncubateStep) and isinstance(step.duration_s, float | int) \
                    and float(step.duration_s) == old:
                step.duration_s = new
                step.warnings.append(f"the text corrects this wait to {new:g} s")


__all__ = ["apply_corrections", "corrected_wash_volumes", "corrected_waits"]
