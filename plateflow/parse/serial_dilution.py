"""In-plate serial dilutions: one chained transfer read from a dilution frame.

Standard curves are often built in the plate: diluent into rows B-G, the top standard
into row A, then "a 2-fold serial dilution from row A to row G", "serially dilute 1:2
across columns 1-11", "transfer 50 µL from row A to row B, mix, continue to row G".
Each is one :class:`TransferStep` whose pairs form a chain (A1->B1, B1->C1, ...): the
compiler runs them in order.  The frame gives the first line of wells (explicit wells,
or a row/column narrowed to the wells earlier steps filled), the direction, the last line,
the factor, the volume (stated, or what the factor and the diluent imply) and mixing.
The words are in ``lexicon/serial.yaml``.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from functools import cache

from plateflow.model.protocol import DispenseStep, TransferStep
from plateflow.model.quantities import resolve
from plateflow.parse.context import Draft
from plateflow.parse.gate import phrase_needles
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_volumes
from plateflow.parse.wells import explicit_wells

_WELL = r"[A-P](?:[1-9]|1\d|2[0-4])"
_WELLS = rf"{_WELL}(?:\s*(?:-|–|,|/|and|&|to|through)\s*{_WELL})*"
_TO = r"(?:to|through|thru|until|till|into|-|–)"
_ROW_SPAN = lazy_re(
    rf"\b(?:from\s+)?(?:the\s+)?rows?\s+(?P<a>[A-P])\b(?:[^.;]{{0,60}}?)\b{_TO}\s*(?:the\s+)?"
    rf"(?:rows?\s+)?(?P<b>[A-P])\b(?!\d)", re.I)
_COL_SPAN = lazy_re(
    rf"\b(?:from\s+)?(?:the\s+)?columns?\s+(?P<a>\d{{1,2}})\b(?:[^.;]{{0,60}}?)\s*{_TO}\s*"
    rf"(?:the\s+)?(?:columns?\s+)?(?P<b>\d{{1,2}})\b", re.I)
_FROM_WELLS = lazy_re(rf"\bfrom\s+(?:the\s+)?(?:wells?\s+)?(?P<wells>{_WELLS})", re.I)
_TO_LINE = lazy_re(
    rf"\b(?:down\s+|across\s+|along\s+)?(?:to|through|thru|until|till)\s+(?:the\s+)?"
    rf"(?:(?:wells?\s+)?(?P<wells>{_WELLS})|rows?\s+(?P<row>[A-P])\b(?!\d)|"
    rf"columns?\s+(?P<col>\d{{1,2}})\b)", re.I)
_FOLD = lazy_re(r"\b(?P<n>\d+(?:\.\d+)?)\s*[-‐ ]?\s*fold\b|\b1\s*[:/]\s*(?P<r>\d+(?:\.\d+)?)\b"
                   r"|\b1\s+in\s+(?P<i>\d+)\b", re.I)
_MIX_VOLUME = lazy_re(
    r"\bmix\w*\b[^.;]{0,40}?\b(?:with|using|of)\s+(?P<v>\d+(?:[.,]\d+)?)\s*(?:µ|μ|u|micro)l",
    re.I)
_COUNT = lazy_re(r"\bmix\w*\b[^.;]{0,30}?\b(?P<n>\d+)\s*(?:times|x\b|cycles)|"
                    r"\b(?P<m>\d+)\s*(?:times|x)\s+(?:to\s+)?mix", re.I)


_SPACES_HYPHENS = lazy_re(r"[\s-]+")


ONWARD = lazy_re(
    r"\b(?:and\s+so\s+(?:on|forth)|etc\b|(?:row|column|well)\s+by\s+(?:row|column|well)|"
    r"in\s+the\s+same\s+way|keep\s+going|carry\s+on|all\s+the\s+way\s+(?:across|down|along))"
    r"[^.;]*?\b(?:to|through|thru|until|till)\s+(?:the\s+)?"
    r"(?:(?:last\s+)?(?:rows?|columns?|wells?)\s+\w+|[A-P]\d{1,2}\b)|"
    r"^\s*(?:and\s+)?(?:then\s+)?from\s+(?:rows?\s+)?[A-P]\s+(?:to|into|->|→)\s+"
    r"(?:rows?\s+)?[A-P]\b(?!\d)", re.I)
"""A serial dilution carried on in words after its first transfer: "and so on down to row
G" (or to a well: "and so on down to G1"), "row by row down to row G", "then from B to C" (a
later pair, the next rows); spoken, "keep going ... all the way across until you get to
column 10"."""


WELL_TO_WELL = lazy_re(
    r"\bfrom\s+(?:the\s+)?(?:wells?\s+)?(?:rows?\s+[A-P]\b|columns?\s+\d|[A-P]\d{1,2}\b)"
    r"[^.;]*?\b(?:to|into)\s+(?:the\s+)?(?:wells?\s+)?(?:rows?\s+[A-P]\b|columns?\s+\d|"
    r"[A-P]\d{1,2}\b)", re.I)
"""From a row, column or well of the plate to another: a transfer whatever its verb."""


NOT_SERIES_VERBS = frozenset({"transfer", "continue", "repeat", "discard", "remove", "aspirate"})
"""Verbs whose own handlers read a serial step ("transfer ... from row A to row B")."""


@cache
def _lexicon() -> dict:
    return lexicon("serial.yaml")


@cache
def _frames() -> tuple[tuple[str, ...], re.Pattern[str]]:
    """The frames' first words (a necessary condition) and one pattern for all frames."""
    frames = _lexicon()["frames"]
    pattern = re_compile(rf"(?<!\w)(?:{'|'.join(map(re.escape, frames))})(?!\w)")
    return phrase_needles(frames), pattern


def names_series(text: str) -> bool:
    """Whether ``text`` names a serial dilution ("2-fold serial dilution", "serially dilute")."""
    low = text.lower()
    needles, pattern = _frames()
    # a frame's first word holds no space or hyphen, so it is in the text before the spaces
    # and hyphens are folded: most clauses name none and skip the pattern
    for needle in needles:  # (a loop of "in": cheaper than any(map(...)))
        if needle in low:
            break
    else:
        return False
    return pattern.search(_SPACES_HYPHENS.sub(" ", low)) is not None


def dilution_factor(text: str) -> float | None:
    """The fold a text states: "2-fold", "twofold", "1:3", "1 in 10" (None when unstated)."""
    for word, fold in _lexicon()["fold_words"].items():
        if re.search(rf"(?<!\w){re.escape(word)}(?!\w)", text, re.I):
            return float(fold)
    hit = _FOLD.search(text)
    if hit is None:
        return None
    value = float(hit.group("n") or hit.group("r") or hit.group("i"))
    return value if value > 1 else None


def mix_volume(text: str) -> float | None:
    """The volume of each mixing cycle: "mix 5 times with 40 µL" (None when unstated)."""
    hit = _MIX_VOLUME.search(text)
    return float(hit.group("v").replace(",", ".")) if hit else None


def mix_count(text: str) -> int:
    """The mixing cycles a dilution frame states ("mixing 5 times", "mix 3x"), else 0."""
    hit = _COUNT.search(text)
    return int(hit.group("n") or hit.group("m")) if hit else 0


def filled_wells(drafts: Iterable[Draft]) -> dict[str, float]:
    """Wells earlier steps named explicitly, with the volume each received so far."""
    held: dict[str, float] = {}
    for draft in drafts:
        step = draft.step
        if isinstance(step, DispenseStep) and isinstance(step.target, list):
            volume = float(resolve(step.volume_ul) or 0.0) if step.volume_ul is not None else 0.0
            for well in step.target:
                held[well] = held.get(well, 0.0) + volume
        elif isinstance(step, TransferStep):
            volume = float(resolve(step.volume_ul) or 0.0) if step.volume_ul is not None else 0.0
            for well in step.targets:
                held[well] = held.get(well, 0.0) + volume
    return held


def _received(drafts: Iterable[Draft]) -> dict[str, set[str]]:
    """Well -> the (lower-cased) names of the liquids dispensed into it by explicit wells."""
    names: dict[str, set[str]] = {}
    for draft in drafts:
        step = draft.step
        if isinstance(step, DispenseStep) and isinstance(step.target, list) and step.reagent:
            for well in step.target:
                names.setdefault(well, set()).add(step.reagent.lower())
    return names


def _shift(well: str, rows: int, columns: int) -> str | None:
    row, column = ord(well[0]) - ord("A") + rows, int(well[1:]) + columns
    if not (0 <= row < 16 and 1 <= column <= 24):
        return None
    return f"{chr(ord('A') + row)}{column}"


def chain(first: list[str], rows: int, columns: int, steps: int) -> tuple[list[str], list[str]]:
    """The pairs of a serial chain: ``first`` moved ``steps`` times by (rows, columns)."""
    sources: list[str] = []
    targets: list[str] = []
    current = list(first)
    for _ in range(steps):
        moved = [_shift(w, rows, columns) for w in current]
        if any(m is None for m in moved):
            break
        sources += current
        targets += [m for m in moved if m is not None]
        current = [m for m in moved if m is not None]
    return sources, targets


def _line(well: str, down: bool) -> int:
    return ord(well[0]) - ord("A") if down else int(well[1:])


def _frame_lines(text: str, held: dict[str, float]) -> tuple[list[str], bool, int] | None:
    """(first wells, down?, index of the last line) that the frame names, or None."""
    start = _FROM_WELLS.search(text)
    if start is not None:
        first = explicit_wells(start.group("wells"))
        end = _TO_LINE.search(text, start.end())
        if first and end is not None:
            if end.group("row"):
                return first, True, ord(end.group("row").upper()) - ord("A")
            if end.group("col"):
                return first, False, int(end.group("col"))
            last = explicit_wells(end.group("wells"))
            if last:
                down = last[0][1:] == first[0][1:]
                return first, down, _line(last[-1], down)
    for pattern, down in ((_ROW_SPAN, True), (_COL_SPAN, False)):
        hit = pattern.search(text)
        if hit is None:
            continue
        a, b = hit.group("a").upper(), hit.group("b").upper()
        if down:
            first_line, last_line = ord(a) - ord("A"), ord(b) - ord("A")
            line = [f"{a}{c}" for c in range(1, 13)]
        else:
            first_line, last_line = int(a), int(b)
            line = [f"{chr(ord('A') + r)}{a}" for r in range(8)]
        if last_line <= first_line:
            continue
        first = [w for w in line if held.get(w)] or line
        return first, down, last_line
    return None


def serial_frame(text: str, drafts: list[Draft]) -> TransferStep | None:
    """The chained transfer of a serial-dilution sentence, or None when it is none.

    ``text`` must name a serial dilution and the lines it runs over ("from row A to row
    G", "across columns 1-11", "from A1-A3 down to row G"); a row or column is narrowed
    to the wells the earlier steps filled (the standards' columns, not all twelve).
    """
    if not names_series(text):
        return None
    held = filled_wells(drafts)
    lines = _frame_lines(text, held)
    if lines is None:
        return None
    first, down, last_line = lines
    steps = last_line - _line(first[0], down)
    if steps <= 0:
        return None
    rows, columns = (1, 0) if down else (0, 1)
    sources, targets = chain(first, rows, columns, steps)
    factor = dilution_factor(text)
    warnings: list[str] = []
    mixing_volume = mix_volume(text)
    volumes = [v for v in find_volumes(text)
               if mixing_volume is None or abs(float(resolve(v.value) or 0) - mixing_volume) > 1e-9]
    volume = float(resolve(volumes[0].value) or 0) if volumes else None
    if volume is None and factor and held.get(targets[0] if targets else ""):
        # "2-fold" into 50 µL of diluent: 50 µL moves (v / (v + D) = 1 / factor)
        diluent = held[targets[0]]
        volume = round(diluent / (factor - 1), 3)
        warnings.append(f"transfer volume not stated: {volume:g} µL, from the {diluent:g} µL "
                        f"of diluent in {targets[0]} and the {factor:g}-fold dilution")
    if volume is None:
        warnings.append("no transfer volume stated (write e.g. 'transferring 50 µL each time')")
    reagent = next((d.step.reagent for d in reversed(drafts) if isinstance(d.step, DispenseStep)
                    and isinstance(d.step.target, list) and first[0] in d.step.target), "")
    return TransferStep(reagent=reagent, volume_ul=volume, sources=sources, targets=targets,
                        mix_cycles=mix_count(text), mix_volume_ul=mixing_volume,
                        dilution_factor=factor, warnings=warnings)


def restrict_to_filled(step: TransferStep, drafts: list[Draft], text: str) -> None:
    """Keep the pairs of a line-to-line transfer whose chain starts in a filled well.

    "Transfer 50 µL from row A to row B" after the standard went into A1-A3 moves
    A1-A3 only: the other wells of row A hold nothing to transfer.  Explicit wells the
    text lists are kept as written (the compiler reports an empty one).
    """
    if not re.search(r"\b(?:rows?|columns?)\s+(?:[A-P]\b|\d)", text, re.I):
        return
    held = filled_wells(drafts)
    carrying = {s for s in step.sources if held.get(s)}
    # a source well that holds only the diluent (what the chain's destinations received:
    # "PBS into every well of row G" before "from column 1 into column 2") carries nothing
    # to dilute when other source wells hold something else (the sera in A1-F1)
    received = _received(drafts)
    diluent = {name for well in step.targets for name in received.get(well, ())}
    plain = {s for s in carrying if received.get(s) and received[s] <= diluent}
    if plain and carrying - plain:
        carrying -= plain
    if not carrying or len(carrying) == len(set(step.sources)):
        return
    kept_sources: list[str] = []
    kept_targets: list[str] = []
    for source, target in zip(step.sources, step.targets, strict=False):
        if source in carrying:
            kept_sources.append(source)
            kept_targets.append(target)
            carrying.add(target)
    step.sources, step.targets = kept_sources, kept_targets



def source_liquid(step: TransferStep, drafts: list[Draft]) -> str:
    """The liquid the first source well of ``step`` received last ("" when none named it):
    "move 50 µL from row A to row B" after the standard went into A1-A3 moves the standard."""
    if not step.sources:
        return ""
    return next((d.step.reagent for d in reversed(drafts) if isinstance(d.step, DispenseStep)
                 and isinstance(d.step.target, list) and step.sources[0] in d.step.target), "")
