"""A kit insert's pipetting scheme: well types down the rows, liquids across the columns.

Competitive and sandwich kits print the first additions as a table ("volumes per well; add
the reagents in the order of the columns, left to right"):

    | Well type | Wells  | Assay Buffer | Standard / Sample | Conjugate | Antibody |
    | NSB       | B1, B2 | 75 µL        | -                 | 25 µL     | -        |
    | B0        | C1, C2 | 50 µL        | -                 | 25 µL     | 25 µL    |

Each liquid column is one addition per volume it gives, to the wells of the rows that get it
(the "Wells" column, else the row's well type as a layout group), column after column; a
"-" or an empty cell gives nothing.  The rows are collected while the table lasts and the
additions made when it ends (:func:`flush`), so that their order is the columns'.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from plateflow.model.protocol import DispenseStep
from plateflow.parse.lazy import lazy_re
from plateflow.parse.reagents import clean_phrase, is_reagent_phrase, sample_like_target
from plateflow.parse.wells import line_wells

_VOLUME_CELL = lazy_re(r"^\s*(?P<v>\d+(?:[.,]\d+)?)\s*(?:µ|μ|u)[lL]\s*$")
_NOTHING = lazy_re(r"^\s*(?:-|–|—|/|n/?a|none|0)?\s*$", re.I)
_NOT_LIQUIDS = frozenset({
    "volume", "volumes", "volume per well", "content", "contents", "amount", "step", "action",
    "time", "duration", "temperature", "note", "notes", "comment", "comments", "remarks",
    "description", "type", "well type", "row", "rows", "column", "columns", "position",
    "positions", "what", "how", "reagent", "reagents", "liquid", "liquids", "total"})
"""Column headings of other tables ("Columns | Contents | Volume"): no liquid of a scheme."""
_WELLS_HEADER = lazy_re(r"^\s*(?:wells?|positions?|locations?|well\s+positions?)\s*$", re.I)


@dataclass
class Scheme:
    """The header of a pipetting scheme and the rows read so far."""

    header: list[str]
    wells_column: int | None
    rows: list[tuple[list[str], list[str]]] = field(default_factory=list)  # (cells, wells)
    span: object = None


def _is_volume_row(cells: list[str]) -> bool:
    filled = [c for c in cells[1:] if not _NOTHING.match(c)]
    return bool(filled) and sum(bool(_VOLUME_CELL.match(c)) for c in filled) >= max(
        1, len(filled) - 1)


def is_header(cells: list[str]) -> bool:
    """A row that can head a scheme: words, no volumes, not only dashes."""
    return not _is_volume_row(cells) and sum(bool(c.strip()) and not _NOTHING.match(c)
                                             for c in cells) >= 3


def refers_to_scheme(step: object) -> bool:
    """ "Add the reagents in the order of the columns": the sentence that introduces a scheme,
    read as an addition of no volume of "the reagents" (the scheme's additions replace it)."""
    return isinstance(step, DispenseStep) and step.volume_ul is None and \
        step.reagent.lower().strip() in {"reagents", "the reagents", "all reagents", "liquids",
                                         "the liquids", "components", "the components"}


def start(header: list[str] | None, cells: list[str]) -> Scheme | None:
    """The scheme a volume row starts under ``header`` (the table row before it), or None
    when the two rows are no pipetting scheme (the header must name two liquids)."""
    if header is None or len(header) != len(cells) or not _is_volume_row(cells):
        return None
    wells_column = next((i for i, h in enumerate(header) if i and _WELLS_HEADER.match(h)), None)
    liquids = [i for i, h in enumerate(header) if i and i != wells_column
               and h.strip() and not any(ch.isdigit() for ch in h)
               and " ".join(h.lower().split()) not in _NOT_LIQUIDS]
    if len(liquids) < 2:
        return None
    return Scheme(header=header, wells_column=wells_column)


def add_row(scheme: Scheme, cells: list[str], grid) -> bool:  # noqa: ANN001 - a wells.Grid
    """Take one row into ``scheme``; False when the row does not fit it (another table)."""
    if len(cells) != len(scheme.header) or not (_is_volume_row(cells) or all(
            _NOTHING.match(c) for i, c in enumerate(cells)
            if i and i != scheme.wells_column)):
        return False
    wells = line_wells(cells[scheme.wells_column], grid) if scheme.wells_column is not None \
        else []
    scheme.rows.append((cells, wells))
    return True


def additions(scheme: Scheme) -> list[DispenseStep]:
    """The scheme's additions: per liquid column, left to right, one per volume."""
    out: list[DispenseStep] = []
    for column, name in enumerate(scheme.header):
        if column == 0 or column == scheme.wells_column:
            continue
        reagent = clean_phrase(re.sub(r"\(.*?\)", "", name)) or name.strip()
        if not is_reagent_phrase(reagent):
            continue
        by_volume: dict[float, tuple[list[str], list[str]]] = {}
        for cells, wells in scheme.rows:
            volume = _VOLUME_CELL.match(cells[column])
            if volume is None:
                continue
            value = float(volume.group("v").replace(",", "."))
            held = by_volume.setdefault(value, ([], []))
            held[0].extend(w for w in wells if w not in held[0])
            held[1].append(cells[0])
        layout = sample_like_target(reagent)
        for value, (wells, _labels) in by_volume.items():
            target: object = wells or (layout if layout is not None else "all")
            out.append(DispenseStep(reagent=reagent, volume_ul=value, target=target,
                                    from_layout=layout is not None))
    return out
