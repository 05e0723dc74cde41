"""A wash defined once in a section of its own and referred to by the steps.

Kit manuals and lab methods often describe the wash once, under a heading such as
"Washing" or "Plate wash procedure" ("every wash: aspirate, fill with 400 µL of Wash
Buffer, three times in all"), and the numbered steps then say only "wash as described
under 'Washing'", "perform the wash procedure (section 4)" or "wash (see Washing)".

The section is then a definition, not plate work: its sentences make no step, and each
wash of the procedure that does not give its own count, volume or liquid takes the
definition's.  A section under such a heading that no step refers to stays plate work
(a protocol whose steps are headed "Coating", "Washing", "Blocking" ...).
"""

from __future__ import annotations

import re
from functools import lru_cache

from plateflow.model.protocol import WashStep
from plateflow.parse.clauses import split_clauses
from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_repeats, find_volumes
from plateflow.parse.reagents import clean_phrase, is_reagent_phrase
from plateflow.parse.soak import find_soak
from plateflow.parse.steps import build_wash, wash_reagent

_WASH_HEADING = lazy_re(
    r"^\s*(?:[\d.]{1,5}\s*|[A-Z][.)]\s*)?(?:the\s+)?(?:general\s+|standard\s+|plate\s+|"
    r"microplate\s+)?(?:wash(?:ing|es)?|rins(?:e|ing))(?:\s+(?:of\s+)?(?:the\s+)?"
    r"(?:plates?|wells|strips))?(?:\s+(?:procedure|protocol|steps?|instructions|method|"
    r"technique|cycles?|directions))?\s*:?\s*$", re.I)
"""A heading that names only the wash: "Washing", "4. Wash procedure", "Plate washing"."""

_REFERS = gated(
    r"\b(?:under|in|see|at|per|to)\s+(?:the\s+)?(?:section\s+)?['\"‘’“”«„]?\s*(?:general\s+|"
    r"standard\s+|plate\s+)?wash|\bwash(?:ing)?\s+(?:procedure|protocol|instructions|section|"
    r"method|technique|directions)\b|\bsection\s*[\dA-Z]\b|§\s*\d|\bsee\s+(?:above|below)\b|"
    r"\b(?:described|detailed|given|explained|outlined)\s+below\b|\(\s*see\b",
    ("under", "in", "see", "at", "per", "to", "procedure", "protocol", "instructions",
     "section", "method", "technique", "directions", "§", "below"), re.I)
"""A wash that names the section which defines it."""
_AS_DESCRIBED = gated(
    r"\bas\s+(?:described|detailed|explained|outlined|specified|defined|above)\b(?!\s+in\s+step)|"
    r"\b(?:usual|standard|same)\s+(?:way|manner|wash)", ("as", "usual", "standard", "same"), re.I)
"""A wash that refers to one described elsewhere without naming where ("wash as described")."""
_DEFINES = lazy_re(
    r"\b(?:every|each|all|any)\s+(?:\w+\s+)?wash(?:es|ing)?\b|\bwash(?:es|ing)?\s+(?:steps?\s+)?"
    r"(?:is|are)\s+(?:done|performed|carried\s+out|made)\b", re.I)
"""Words of a section that describes how every wash is done, not one wash of the run."""


@lru_cache(maxsize=256)
def is_wash_heading(heading: str) -> bool:
    """True for a heading that names only the wash ("Washing", "Plate wash procedure")."""
    head = heading.rsplit(":", 1)[-1] if heading.startswith(("MANUAL", "INSTRUMENT")) \
        else heading
    return bool(head) and len(head) <= 60 and bool(_WASH_HEADING.match(head))


_WASH_LABEL = lazy_re(
    r"^\s*(?:general\s+|standard\s+|plate\s+|microplate\s+)?wash(?:ing|es)?(?:\s+(?:procedure|"
    r"protocol|steps?|instructions|method|technique|cycles?))?\s*[:=]\s*\S", re.I)
"""A line that labels the wash it describes: "Plate washing: every wash is 3 x 300 µL", or
defines it, as a bench card does ("wash = 3x PBST, 300 µL, blot dry"): every wash of the
text is that one."""


def note_wash_section(ctx: ParseContext, heading: str, start: int, text: str,
                      kind: str = "para", line: int = 0) -> None:
    """Remember a sentence read under a wash heading, or one labelled as the wash ("Washing:
    ..." outside a numbered list): it may turn out to be a definition."""
    if heading and is_wash_heading(heading):
        ctx.wash_section.append((start, text, line))
    elif kind != "list" and text[:40].lower().lstrip().startswith(_LABEL_STARTS) and \
            (label := _WASH_LABEL.match(text)):
        ctx.wash_section.append((start, text[label.end() - 1:], line))
        # "wash = ...": a definition, which every wash of the text takes
        ctx.wash_defined = ctx.wash_defined or "=" in label.group(0)
    elif "wash" in text.lower() and (every := _EVERY_WASH.search(text)):
        # "DETAILED PROCEDURE (all washes: 100 uL Wash Buffer per well, aspirate completely)":
        # said once for every wash of the text, in a heading's aside or a remark
        ctx.wash_section.append((start, every.group("how"), line))
        ctx.wash_defined = True


_EVERY_WASH = lazy_re(
    r"\b(?:all|every|each)\s+(?:the\s+)?(?:plate\s+)?wash(?:es|ing|\s+steps?)?\s*[:=]\s*"
    r"(?P<how>[^()\n]*\d[^()\n]*)", re.I)
"""How every wash is done, said in passing: "(all washes: 100 µL wash buffer per well)"."""
_LABEL_STARTS = ("wash", "general", "standard", "plate", "microplate")
_X_COUNT = lazy_re(r"(?<![\w.])\d{1,2}\s*[x×](?![a-z])(?!\s*(?:wash|buffer|solution|conc))|"
                   r"(?<![a-z])[x×]\s*\d{1,2}\b", re.I)
"""A count of cycles written with an x ("3x PBST", "x4"), which find_repeats leaves to the
wash builder; "1x Wash Solution" is the buffer's strength, no count."""
_WASH_START = lazy_re(r"\s*(?:wash|rins)", re.I)


def section_wash(texts: list[str]) -> WashStep | None:
    """The wash the section's sentences describe, field by field (the count, the volume,
    the liquid and the soak each from the clause that gives it), or None when they give
    neither a count nor a volume."""
    repeats = volume = soak = None
    reagent = other = ""
    for text in texts:
        text = re.sub(r"\([^()]*\)", " ", text)  # "Wash Buffer (0.05 % Tween in PBS)"
        for clause in (c for part in re.split(r"[:;]\s", text) for c in split_clauses(part)):
            if repeats is None and find_repeats(clause):
                repeats = build_wash(clause)[0].repeats
            elif repeats is None and _X_COUNT.search(clause):
                # ("3x PBST, 300 µL": the wash verb the label stood for reads the count)
                repeats = build_wash(clause if _WASH_START.match(clause)
                                     else f"Wash {clause}")[0].repeats
            found = find_volumes(clause)
            if volume is None and found and isinstance(found[0].value, float):
                volume = found[0].value
                # "fill each well with 400 µL of X", "add 300 µL PBST to every well"
                after = clean_phrase(re.split(r"\s+(?:with|using|on|in|by|via)\s+(?:the|a|an)\b",
                                              clause[found[0].end:], maxsplit=1)[0])
                reagent = after if after and is_reagent_phrase(after) else wash_reagent(clause)
            elif not other and re.search(r"\b(?:with|of)\b", clause, re.I):
                other = wash_reagent(clause)  # "... using PBS with 0.05 % Tween"
            if soak is None:
                hit = find_soak(clause)
                soak = hit[0] if hit else None
    reagent = reagent or other
    if repeats is None and volume is None:
        return None
    return WashStep(repeats=repeats or 1, volume_ul=volume, reagent=reagent or "wash buffer",
                    soak_s=soak)


def apply_wash_definition(drafts: list[Draft], ctx: ParseContext) -> list[Draft]:
    """Drop the drafts of a wash section that the procedure refers to, and give each wash
    of the procedure what it leaves unsaid from the section's wash."""
    if not ctx.wash_section:
        return drafts
    inside = {start for start, _, _ in ctx.wash_section}
    washes = [d for d in drafts if isinstance(d.step, WashStep) and d.span.start not in inside]
    if not ctx.wash_defined and not any(_REFERS.search(d.clause) for d in washes):
        # "wash as described": the section only when it tells how every wash is done, or
        # stands before any plate step (a wash section between the steps is one of them)
        first = min(inside)
        before = any(d.span.start < first for d in drafts if d.span.start not in inside)
        texts = " ".join(text for _, text, _ in ctx.wash_section)
        if not any(_AS_DESCRIBED.search(d.clause) for d in washes) or (
                before and not _DEFINES.search(texts)):
            return drafts
    definition = section_wash([text for _, text, _ in ctx.wash_section])
    if definition is None:
        return drafts
    lines = tuple(f"line {line}:" for _, _, line in ctx.wash_section)
    ctx.warnings[:] = [w for w in ctx.warnings if not w.startswith(lines)]  # read as the wash
    for draft in washes:
        step = draft.step
        if not find_repeats(draft.clause) and not _X_COUNT.search(draft.clause) and not (
                draft.more or draft.total or draft.extra_repeats):
            step.repeats = definition.repeats
            draft.inherit = False  # the section's count, not the previous wash's
        if step.volume_ul is None:
            step.volume_ul = definition.volume_ul
        if not draft.named:
            step.reagent, draft.named = definition.reagent, True
        if step.soak_s is None:
            step.soak_s = definition.soak_s
    return [d for d in drafts if d.span.start not in inside]
