"""Reagent names as short noun phrases, and which of them come from the plate layout.

``Add 100 µl of biotinylated detection antibody (see 4.2) to each well`` names the
reagent "biotinylated detection antibody"; ``Pipette 5 or 25 µL of each standard,
control, and sample into respective wells`` names layout liquids (standards,
controls, samples), which each well takes from its own tube rather than one
reservoir.  :func:`reagent_key` gives the identity under which different spellings
of one liquid ("1X Wash Buffer", "diluted wash buffer") share a reservoir.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.selection import WellSelection
from plateflow.parse.cell_counts import without_cell_count
from plateflow.parse.gate import gated
from plateflow.parse.group_targets import each_sample_container, sample_matrices
from plateflow.parse.labware import is_source_remark
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.memo import short_text_cache
from plateflow.parse.name_conditions import strip_conditions
from plateflow.parse.no_step_clauses import MANNER
from plateflow.parse.quantities import find_volumes
from plateflow.parse.reagent_keys import reagent_key
from plateflow.parse.reagent_lists import list_or_cut
from plateflow.parse.reagent_names import (  # re-exported: the names' own tests
    GENERIC_HEADS,
    is_generic,
    is_reagent_phrase,
    resolve_generic,
)
from plateflow.parse.wait_steps import DARK, SHAKING

__all__ = ["GENERIC_HEADS", "SAMPLE_WORDS", "clean_phrase", "is_assay_reagent", "is_generic",
           "is_reagent_phrase", "reagent_key", "resolve_generic", "sample_like_target"]

_PAREN = lazy_re(r"\([^()]*\)|\[[^\[\]]*\]")
_LEAD_NOISE = lazy_re(
    r"^(?:\s*(?:in\s+(?:duplicate|triplicate|quadruplicate|replicates?)|sequentially|"
    r"immediately|gently|carefully|slowly|quickly|then|also|again|instead|each\s+of|one\s+of|"
    r"(?:straight|right)\s+away|at\s+once|without\s+delay|directly|straight|approximately|about|exactly|an?\s+equal\s+volume\s+of|(?:an?\s+|the\s+)?(?:total|final)\s+volumes?\s+of|(?:the\s+)?(?:appropriate\s+|required\s+|"
    r"corresponding\s+|respective\s+|same\s+|indicated\s+)?(?:amounts?|volumes?)\s+of)\b[\s,]*)+",
    re.I,
)
_DETERMINERS = lazy_re(
    r"^(?:(?:the|a|an|another|each|all|of|some|your|this|these|those|any|previously|freshly|"
    r"appropriate|respective|required|remaining)\s+)+",
    re.I,
)
_PER_WELL_TAIL = lazy_re(r"^\s*(?:/\s*well|per\s+well|each)\b\s*(?:of\s+)?", re.I)
_CONCENTRATION = lazy_re(
    r"^\s*(?:\d[\d.,]*\s*(?:[-–]\s*\d[\d.,]*\s*)?(?:[munpfµμ]?g|[munpµμ]?M|U|IU|EU|mg|µg|ng)"
    r"\s*/\s*(?:[munpµμ]?[lL]|well)\b|1\s*:\s*[\d,]+|1\s*/\s*[\d,]+|\d+\s*x\b|\d+-fold)\s*",
    re.I,
)
_CUT = lazy_re(
    r"\s+(?:to|into|onto|per|at|for|in|until|using|within|before|after|from|so|then|"
    r"immediately|again|instead|prior|which|that|as|freshly|followed|while|by|"
    r"if|over|across|on|via|according|with\s+(?:gentle|a|the\s+multichannel|multichannel|either|"
    # ("CaCl2 with 8-ch pipette": the tool, no part of the liquid)
    r"(?:the\s+)?\d{1,2}-?ch(?:annel)?|repeat|repeated|vigorous|thorough))\b"
    r"|(?<!,)(?<!\bthe)(?<!\band)(?<!\bor)(?<!\beach)(?<!\bevery)(?<!\ball)"
    r"\s+(?:diluted|prepared|made)\b"
    # ("lysate corresponding to 20 µg protein", "serum equivalent to 5 µL": the amount's words)
    r"|\s+(?:corresponding|equivalent|equal|adjusted|normali[sz]ed|made\s+up)\s+to\b"
    r"|/\s*well\b|\s*;|\s*:\s|\s+-\s|\s+and\s+(?=(?:incubate|mix|shake|tap|cover|seal|read|"
    r"wash|leave|allow|place|add|pipette|aspirate|discard|remove)\b)",
    re.I,
)
_PAREN_DROP = lazy_re(
    r"cat\b|catalog|see\b|e\.g|i\.e|recommended|step|page|table|section|http|"
    r"prepared|above|below|provided|supplied|\bno\.|kit|part|lot|\d{4,}|reservoir|layout|"
    r"\d\s*(?:[munpfµμ]?g|[munpµμ]?M|U|IU)\s*/\s*(?:[munpµμ]?[lL]|well)|\b1\s*:\s*\d|\b1/\d{2,}",
    re.I,
)

_FOREIGN_STANDARDS = r"étalons?|points?\s+de\s+(?:la\s+)?gamme|gammes?\s+étalons?"
_FOREIGN_SAMPLES = r"échantillons?|extraits?|muestras?|campion[ei]"
SAMPLE_WORDS = lazy_re(
    r"\b(?:standards?|stds?|samples?|calibra(?:nts?|tors?)|cals?|blanks?|controls?|ctrls?|qcs?\d*|"
    r"specimens?|"
    r"unknowns?|supernatants?|sera|serum\s+samples?|dilution\s+series|test\s+samples?|"
    # "each 1:100 serum", "every plasma": one per well or row, so the layout's samples
    r"(?:each|every|individual)\s+(?:[\w:/.-]+\s+){0,2}?(?:serum|plasma|lysate|extract|urine))\b",
    re.I,
)
"""Words naming liquids that come from the plate layout (each well its own liquid)."""
_FOREIGN_SAMPLE_WORDS = lazy_re(rf"\b(?:{_FOREIGN_STANDARDS}|{_FOREIGN_SAMPLES})\b", re.I)
"""The same in a name kept whole in its language ("point de gamme", "extrait dilué")."""


_FOREIGN_LETTERS = ("é", "xtrait", "muestra", "campion", "gamme")


def _foreign_sample(text: str) -> bool:
    """True when ``text`` names a layout liquid in French, Spanish or Italian (a name the
    language tables kept whole); the test runs only on a text with one of their letters."""
    return any(map(text.__contains__, _FOREIGN_LETTERS)) and \
        bool(_FOREIGN_SAMPLE_WORDS.search(text))

_SAMPLE_NOT = lazy_re(
    r"\b(?:standards?|samples?|calibrators?|blanks?|controls?)\s+(?:diluent|antibod\w*|buffer|"
    r"solution|reagent|curve\s+diluent|dilution\s+buffer|medium|media|serum\b(?!\s+samples?))",
    re.I,
)

_GROUPS = [
    ("blanks", lazy_re(r"\bblanks?\b", re.I)),
    ("standards", lazy_re(r"\b(?:standards?|stds?|calibra\w+|cals?|" + _FOREIGN_STANDARDS
                          + r")\b", re.I)),
    ("controls", lazy_re(r"\b(?:controls?|ctrls?|qcs?\d*)\b", re.I)),
    ("samples", lazy_re(r"\b(?:samples?|specimens?|unknowns?|supernatants?|sera|"
                        + _FOREIGN_SAMPLES + r")\b", re.I)),
]

@cache
def _listed_matrix() -> re.Pattern[str]:
    """A sample matrix in a list with layout roles ("cells/std", "standards or plasma", "blank,
    standards and serum"): those wells are the samples, each with its own liquid.  The words
    are ``sample_matrices`` of ``lexicon/groups.yaml``."""
    words = "|".join(sorted(map(re.escape, sample_matrices()), key=len, reverse=True))
    sep = r"(?:/|,|&|\bor\b|\band\b)"
    return re_compile(rf"\b(?:{words})\s*{sep}|{sep}\s*(?:the\s+)?(?:{words})\b", re.I)


_DEST_GROUP = lazy_re(
    r"\b(?:the\s+)?(?P<group>blank|standard|calibrator|calibrant|sample|control|qc|unknown)s?"
    r"(?:\s+and\s+(?P<group2>blank|standard|sample|control)s?)?\s+wells?\b",
    re.I,
)

_DEST_PLURAL = lazy_re(
    r"^\s*(?:(?:to|into|in)\s+)?the\s+(?P<group>blank|standard|calibrator|control)s"
    r"(?P<group2>(?!))?"
    r"(?=\s*(?:\(|[.,;:]|$))", re.I)
"""A destination that is a layout role's plural alone: "(in) the BLANKS (H10, H11, H12)",
"(to) the blanks." (at the destination's start only: "standards (250 to 3.9 pg/mL), blank
and samples" is the liquid; no second group, in ``_DEST_GROUP``'s shape)."""

_ALL_WELLS = lazy_re(
    r"\b(?:all|every|each)\s+(?:the\s+)?(?:used\s+)?wells?\b|\b(?:including|incl\.?|except|"
    r"excluding|but\s+not|other\s+than)\b", re.I)


def _mask(text: str) -> tuple[str, list[str]]:
    """Replace (...) and [...] with placeholders so no cut falls inside them."""
    saved: list[str] = []
    for _ in range(3):
        def keep(match: re.Match) -> str:
            saved.append(match.group(0))
            return f"\x01{len(saved) - 1}\x02"

        text, count = _PAREN.subn(keep, text)
        if not count:
            break
    return text, saved


_PLACEHOLDER = lazy_re(r"\x01(\d+)\x02")


_ON_ICE = lazy_re(r"\bon\s+ice\b|\bcold\b|\bpre-?warmed\b|\bwarm\b", re.I)


def _is_condition(body: str) -> bool:
    """A bracket that says how the step is done, not which liquid it is: "TMB (in the
    dark)", "conjugate (keep on ice)", "substrate (protect from light)", "(with shaking)".
    The step keeps the condition (the reader finds it in the sentence); the name drops it."""
    return bool(DARK.search(body) or SHAKING.search(body) or _ON_ICE.search(body))


def _unmask(text: str, saved: list[str], keep_short: bool = True) -> str:
    def restore(match: re.Match) -> str:
        inner = saved[int(match.group(1))]
        if "\x01" in inner:
            inner = _PLACEHOLDER.sub(lambda m: saved[int(m.group(1))], inner)
        body = inner[1:-1].strip()
        if (keep_short and inner.startswith("(") and 0 < len(body) <= 32
                and re.search(r"[A-Za-z]", body) and not _PAREN_DROP.search(body)
                and not _is_condition(body) and not is_source_remark(body)
                and not re.search(r"\d\s*(?:µ|μ|u|m)?[lL]\b|/\s*well", body)):
            return inner
        return ""

    for _ in range(3):
        if "\x01" not in text:
            break  # every placeholder restored
        text = _PLACEHOLDER.sub(restore, text)
    return text


_AFTER_VOLUME_HEDGE = lazy_re(
    r"^\s*,?\s*(?:or\s+so|or\s+thereabouts|or\s+more|or\s+less|more\s+or\s+less|"
    r"give\s+or\s+take|-?ish|\(?\s*approx(?:imately|\.)?\s*\)?|roughly|at\s+most|at\s+least)"
    r"\b\s*,?", re.I)
"""A hedge after the volume ("250 µL or so of dye"): it names no liquid."""


_OTHER_SPACE = lazy_re(r"[^\S ]")
"""Whitespace other than a plain space (with "  ", what a collapse of spaces would change)."""
_TRAILING_CONJUNCTION = gated(r"\s+(?:and|or|&)$", ("and", "or", "&"), re.I)
_LIST_ARTICLE = gated(r"(,\s*|\s(?:and|or)\s+)(?:of\s+(?:(?:the|each|every|all)\s+)?|"
                      r"(?:the|a|an|all)\s+)", (",", "and", "or"), re.I)
"""An article (or "of each") that opens a list's item: "each standard, of the blank and of
each unknown" is the standard, blank and unknown."""


_LEAD_OF = lazy_re(r"^\s*of\s+", re.I)
_COUNTED_NOUN = lazy_re(r"^\d{1,3}\s+(?=[A-Za-z]+s\b)")
_LEAD_OF_EACH_THE = lazy_re(r"^(?:of|each|the)\s+", re.I)
_QUOTED = lazy_re(r"^\s*[\"']([^\"']{2,60})[\"']")
_ADVERB_ONLY = lazy_re(r"(?:\s+\w+ly)?", re.I)
_PARTICIPLE_NAME = lazy_re(r"\s+(?:diluted|prepared|made|freshly)\b", re.I)
_LEAD_OF_EACH = lazy_re(r"^\s*(?:of|each)\s+", re.I)


_PRIME = lazy_re(r"(?<=[A-Za-z0-9])'{1,2}$")
"""A prime after a letter or digit ("Reagent A'", "B''"): part of the name, no closing quote."""


def _strip_quotes(text: str, also: str = "") -> str:
    """``text`` without the quotes around it or the stray quotes at its ends, keeping a
    prime that ends a name ("Reagent A'" is Reagent A plus Reagent S in DC protein kits)."""
    prime = _PRIME.search(text) if not text.startswith("'") else None
    kept = prime.group(0) if prime else ""
    body = text[:prime.start()] if prime else text
    return body.strip(also + "\"'") + kept if kept else text.strip(also + "\"'")


@short_text_cache()
def clean_phrase(text: str) -> str:
    """A reagent phrase without leading volumes, determiners, concentrations or tails."""
    text = _strip_quotes(text.strip().lstrip(":;,.->→ ").strip())
    text = without_cell_count(text) if "cells" in text else text
    masked, saved = _mask(text)
    masked = _LEAD_NOISE.sub("", masked)
    for _ in range(2):
        masked = strip_conditions(masked)  # "1h RT 200ul 1%BSA/PBS": the wait, then the name
        volumes = [v for v in find_volumes(masked) if v.start <= 2]
        if volumes:
            masked = _AFTER_VOLUME_HEDGE.sub("", masked[volumes[0].end:])
            tail = _PER_WELL_TAIL.match(masked)
            if tail:
                masked = masked[tail.end():]
            masked = _LEAD_OF_EACH.sub("", masked)
        masked = _LEAD_NOISE.sub("", masked)
        masked = _DETERMINERS.sub("", masked.lstrip())
        masked = _CONCENTRATION.sub("", masked)
        masked = _LEAD_OF.sub("", masked)
    quoted = _QUOTED.match(masked)
    if quoted:
        masked = quoted.group(1)
    padded = " " + masked
    cut = _CUT.search(padded)
    while cut and _ADVERB_ONLY.fullmatch(padded[:cut.start()]) and \
            _PARTICIPLE_NAME.match(cut.group(0)):
        # "the (serially) diluted protein": the participle opens the name, it cuts no tail
        cut = _CUT.search(padded, cut.end())
    if cut:
        masked = padded[:cut.start()]
    masked = list_or_cut(masked)
    phrase = _unmask(masked, saved)
    # drop volumes left inside a list ("QC1 and 20 µl QC2")
    for volume in reversed(find_volumes(phrase)):
        # ("serum with 60 µL of the tracer": its "of" goes with the volume)
        phrase = phrase[:volume.start] + _LEAD_OF.sub(" ", phrase[volume.end:], count=1)
    # each clean-up below runs only where its pattern can match (a character test first)
    if "/" in phrase:
        phrase = re.sub(r"\s*/\s*well\b", "", phrase, flags=re.I)
    if "#" in phrase:
        # "dilution tube #9 (control medium)": the container is no part of the liquid's name
        phrase = re.sub(r"\s*\b(?:tubes?|vials?|bottles?)\s*#\s*\d+(?:\s*[–-]\s*#?\s*\d+)?", "",
                        phrase, flags=re.I)
    if "(" in phrase:
        phrase = re.sub(r"\(\s*[,;:]?\s*\)", "", phrase)  # "PBST (200 µL)" leaves "()"
    if "  " in phrase or _OTHER_SPACE.search(phrase):
        phrase = re.sub(r"\s+", " ", phrase)
    if "," in phrase:
        phrase = re.sub(r"\s+,", ",", phrase)
    phrase = _strip_quotes(phrase, " ,.;:-")
    phrase = _TRAILING_CONJUNCTION.sub("", phrase)
    phrase = _LEAD_OF_EACH_THE.sub("", phrase)
    phrase = _COUNTED_NOUN.sub("", phrase)  # "6 standards", "40 samples"
    phrase = _LIST_ARTICLE.sub(r"\1", phrase)
    phrase = strip_conditions(phrase)  # "o/n 4C" names no liquid
    if " " in phrase:
        phrase = _MANNER_TAIL.sub("", phrase)  # "medium slowly down the wall": the medium
    if len(phrase) > 80:
        phrase = phrase[:80].rsplit(" ", 1)[0]
    return phrase


_MANNER_TAIL = lazy_re(rf"\s+(?:{MANNER}\b[\s,]*(?:and\s+)?)+$", re.I)
"""How a liquid goes in, after its name: "medium slowly down the wall", "PBS gently"."""
_ASSAY_REAGENT = lazy_re(r"\b(?:reagents?|substrates?|conjugates?|antibod(?:y|ies)|detection|"
                            r"stop|dyes?|developer|chromogen|tmb|cells?|suspension)\b", re.I)
"""Names of assay liquids that come from a reservoir, whichever wells they go to (cells too:
"seed 100 µL of cells into the sample and control wells" seeds them all from one
suspension, it does not give each well its sample)."""


def is_assay_reagent(reagent: str) -> bool:
    """True for an assay liquid drawn from a reservoir (substrate, conjugate, dye...), not a
    layout liquid, whichever wells it goes to."""
    text = _SAMPLE_NOT.sub(" ", reagent)
    return bool(_ASSAY_REAGENT.search(text)) and not SAMPLE_WORDS.search(text)
_OTHER_WELLS = lazy_re(r"\b(?:cell|cells|treated|test|experimental|assay|reaction)\s+wells?\b",
                          re.I)
"""Wells that are no layout group of standards, samples, blanks or controls."""


def sample_like_target(reagent: str, destination: str = "") -> str | WellSelection | None:
    """The layout group a dispense draws from, or None for a reservoir reagent.

    ``standard or sample`` -> ``sample_like``; ``each standard`` -> ``standards``;
    a dispense "to the blank wells" -> ``blanks`` whatever the liquid is called.
    """
    dest = _DEST_GROUP.search(destination) or (
        _DEST_PLURAL.match(destination) if "the" in destination[:12] else None)
    if dest and _ALL_WELLS.search(destination[:dest.start()]):
        dest = None  # "to all wells, including the blank wells": every well, one reservoir
    if dest and (_ASSAY_REAGENT.search(_SAMPLE_NOT.sub(" ", reagent))
                 and not SAMPLE_WORDS.search(_SAMPLE_NOT.sub(" ", reagent))
                 or _OTHER_WELLS.search(destination)):
        # "detection reagent to each sample well", "... to each cell well and standard well":
        # a reservoir reagent that reaches those wells too, not the wells' own liquid
        dest = None
    roles = {"blank": "blanks", "standard": "standards", "calibrator": "standards",
             "calibrant": "standards", "sample": "samples", "unknown": "samples",
             "control": "controls", "qc": "controls"}
    if dest:
        # "to the standard and sample wells", "to the standard wells and to the sample
        # wells", "standard wells as well as sample wells": every list names its roles
        found = list(_DEST_GROUP.finditer(destination, dest.start()))
        if not found or found[0].start() != dest.start():
            found.insert(0, dest)  # "the blanks (G11, G12)": a role's plural alone first
        named = {roles[m.group(g).lower()] for m in found for g in ("group", "group2")
                 if m.group(g)}
        if len(named) == 1:
            return named.pop()
        if named == {"standards", "samples"}:
            return "sample_like"
        # "calibrator or blank to the standard and blank wells": those two roles' wells,
        # not every layout well (the samples got a second addition)
        phrase = destination[dest.start():found[-1].end()]
        return WellSelection(include=sorted(named), phrase=" ".join(phrase.split()))
    text = _SAMPLE_NOT.sub(" ", reagent)
    if not SAMPLE_WORDS.search(text) and not _foreign_sample(text) and \
            not each_sample_container(text):
        return None
    groups = [name for name, regex in _GROUPS if regex.search(text)]
    if groups and "samples" not in groups and _listed_matrix().search(text):
        groups.append("samples")  # "cells/std", "standards or plasma": the unknowns' side
    if len(groups) == 1:
        return groups[0]
    return "sample_like"


_GROUP_NOUN = {"blanks": "blank", "standards": "standard", "samples": "sample",
               "controls": "control", "sample_like": "standards and samples"}


def group_noun(target: str | WellSelection) -> str:
    """The layout liquid a dispense names: "standard", or "standards and controls" for
    a selection of two roles ("LPS to the standard and control wells")."""
    if isinstance(target, WellSelection):
        return " and ".join(target.include)
    return _GROUP_NOUN[target]
