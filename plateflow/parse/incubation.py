"""Incubation details stated anywhere in a sentence, not only in the incubation's clause.

"On an orbital shaker (450 rpm), incubate for 2 h", "Incubate 1 h at 37 °C and shake at
700 rpm", "place it on a shaker set to 600 rpm and incubate 45 min": the shaking belongs
to the incubation of the same sentence.  So does darkness: "37 °C 2 h, protect from
light", "Incubate 20 min at RT, foil-wrapped" put that incubation in the dark.  A shake
with no time of its own beside an incubation is that incubation's shaking, not a step of
its own.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import IncubateStep, ShakeStep
from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_speeds
from plateflow.parse.steps import DARK, NOT_DARK, SHAKING
from plateflow.parse.wait_steps import says_shaking

_NO_SHAKING = lazy_re(r"\b(?:no|without|not)\s+(?:\w+\s+)?(?:shak|agitat|mixing)", re.I)


@cache
def _brief() -> re.Pattern[str]:
    """A shake's words that say it is short (``lexicon/brief_shakes.yaml``)."""
    data = lexicon("brief_shakes.yaml")
    words = "|".join(r"\s+".join(map(re.escape, w.split())) for w in data["words"])
    return re.compile(rf"\b(?:{words})\b", re.I)


def shaking_of_the_sentence(ctx: ParseContext, text: str, start: int) -> None:
    """Give the incubation read from the sentence at ``start`` the shaking the sentence states."""
    drafts = ctx.drafts_at(start)
    incubations = [d for d in drafts if isinstance(d.step, IncubateStep)]
    if not incubations or not SHAKING.search(text) or _NO_SHAKING.search(text):
        return
    if not says_shaking(text):
        return  # "holds the plate on the Heater-Shaker at 25 °C for 5 min": a place, no shaking
    if any(isinstance(d.step, ShakeStep) and d.step.duration_s is not None for d in drafts):
        # "mixed on a shaker at 400 rpm for 2 min and left 3 min at RT": the shaking words
        # are that timed shake's; the wait after it stands still
        return
    loose = [d for d in drafts if isinstance(d.step, ShakeStep) and d.step.duration_s is None]
    if loose and all(_brief().search(d.clause) and not SHAKING.search(i.clause)
                     for d in loose for i in incubations):
        return  # "shake briefly, incubate 15 min": a short mix, then a wait standing still
    if len(incubations) > 1:
        _shake_all(incubations, text)
        return
    step = incubations[0].step
    speeds = find_speeds(text)
    if step.shake_rpm is None:
        speed = speeds[0].value if speeds else next(
            (d.step.speed_rpm for d in loose if d.step.speed_rpm is not None), None)
        step.shake_rpm = speed
        if speed is None and not any(w.startswith("shaking speed") for w in step.warnings):
            step.warnings.append("shaking speed not stated; the robot will need one (rpm)")
        elif speed is not None:
            step.warnings = [w for w in step.warnings if not w.startswith("shaking speed")]
    for draft in loose:
        ctx.remove_draft(draft)


_EACH = lazy_re(r"\b(?:both|each|all|every)\b[^.;]{0,30}?(?:shak|agitat|orbital|rock)", re.I)
"""" ..., both on a plate shaker": the shaking of every wait of the sentence."""


def _shake_all(incubations: list, text: str) -> None:
    """ "On a shaker, incubate 1 h, add X and incubate 30 min": no wait's own clause names
    the shaking, so the sentence's shaking is each one's (each warns when no speed is given)."""
    if any(SHAKING.search(d.clause) for d in incubations) and not _EACH.search(text):
        return  # "incubate 1 h, then ... incubate 30 min on a shaker": that wait's only
    speeds = find_speeds(text)
    for draft in incubations:
        step = draft.step
        if step.shake_rpm is not None:
            continue
        step.shake_rpm = speeds[0].value if speeds else None
        if not speeds and not any(w.startswith("shaking speed") for w in step.warnings):
            step.warnings.append("shaking speed not stated; the robot will need one (rpm)")


_DARK_FILLER = lazy_re(r"\b(?:and|then|keep|kept|keeping|store|the|plate|it|always|please|"
                          r"wells?|in|be|must|should|while|incubating|incubation|during)\b", re.I)


def is_darkness_note(clause: str) -> bool:
    """True for a clause that only says to keep the plate dark ("protect from light",
    "keep dark", "foil-wrapped"): a detail of an incubation, not preparation."""
    if not DARK.search(clause):
        return False
    rest = _DARK_FILLER.sub(" ", DARK.sub(" ", clause))
    return not re.search(r"[A-Za-z]{2,}", rest)


def darkness_of_the_sentence(ctx: ParseContext, text: str, start: int,
                             notes: list[str]) -> list[str]:
    """Put the incubation read from the sentence at ``start`` in the dark when the sentence
    says so anywhere; returns ``notes`` less the clauses that only said that."""
    incubations = [d.step for d in ctx.drafts_at(start) if isinstance(d.step, IncubateStep)]
    if not incubations or not DARK.search(text) or NOT_DARK.search(text):
        return notes
    incubations[-1].dark = True
    return [note for note in notes if not is_darkness_note(note)]


def merge_split_waits(drafts: list) -> list:
    """One wait told in two clauses of a sentence: "Put the plate back in the 37 °C
    incubator, culture 24 h", "Place at 4 °C; leave overnight".  An incubation with no time
    right before a timed one of the same sentence (and no other temperature) is its place:
    one incubation with the time, the temperature and the conditions of both."""
    out: list = []
    for draft in drafts:
        step = draft.step
        last = out[-1] if out else None
        if last is not None and isinstance(step, IncubateStep) and isinstance(
                last.step, IncubateStep) and last.span.start == draft.span.start and \
                last.step.duration_s is None and step.duration_s is not None and (
                last.step.temperature_c is None or step.temperature_c is None
                or last.step.temperature_c == step.temperature_c):
            first = last.step
            step.temperature_c = step.temperature_c if step.temperature_c is not None \
                else first.temperature_c
            step.shake_rpm = step.shake_rpm if step.shake_rpm is not None else first.shake_rpm
            step.covered = step.covered if step.covered is not None else first.covered
            step.dark = step.dark or first.dark
            step.atmosphere = step.atmosphere or first.atmosphere
            step.warnings += [w for w in first.warnings if "no incubation time" not in w]
            out[-1] = draft
            continue
        out.append(draft)
    return out


_DARKNESS_ONLY = lazy_re(r"^[\W\d]*(?:(?:and|then|please)\s+)?(?:protect|keep|shield|store|leave|"
                         r"incubate|place|cover|wrap)\w*\b[^.;\d]{0,50}[.!]*\s*$", re.I)
"""A short sentence of its own that only asks for darkness: "Protect from light.", "Keep in
the dark.", "Shield the plate from light", "Cover with foil" (no quantity, no other step)."""


def darkness_after_incubation(ctx: ParseContext, text: str, block: int) -> bool:
    """"Incubate for 20 minutes at room temperature. Protect from light.": a darkness
    sentence right after an incubation of the same step is that incubation's; True when
    it was one (it was listed as MANUAL preparation and the plate developed in the light)."""
    last = ctx.drafts[-1] if ctx.drafts else None
    if last is None or not isinstance(last.step, IncubateStep) or last.block != block:
        return False
    if not DARK.search(text) or NOT_DARK.search(text) or not _DARKNESS_ONLY.match(text):
        return False
    last.step.dark = True
    return True
