"""The reader's table rows: a step table's row becomes a sentence, a pipetting scheme's rows
become its additions when the table ends, a row of per-well volumes a dispense.

A part of :class:`plateflow.parse.sentence_reader.SentenceReader` (a mixin, as the other
``read_*`` modules), kept apart from the implicit steps of :mod:`plateflow.parse.read_implicit`.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import DispenseStep
from plateflow.parse import pipetting_scheme
from plateflow.parse.abbreviations import expand_abbreviation
from plateflow.parse.header_units import header_units, with_units
from plateflow.parse.reagents import clean_phrase, sample_like_target
from plateflow.parse.segment import Sentence
from plateflow.parse.tables import _column_roles, _row_sentence


class TableRows:
    """Rows of tables (mixed into SentenceReader)."""

    def _scheme_row(self, cells: list[str]) -> bool:
        """A row of a pipetting scheme (parse.pipetting_scheme), taken; else the row is kept
        as the header the next row may start one under."""
        scheme = getattr(self, "scheme", None)
        if scheme is not None:
            if pipetting_scheme.add_row(scheme, cells, self.ctx.grid):
                return True
            self.flush_scheme()
        started = pipetting_scheme.start(getattr(self, "table_header", None), cells)
        if pipetting_scheme.is_header(cells):
            self.table_header = cells
        if started is None:
            return False
        started.span = self.span
        self.scheme = started
        pipetting_scheme.add_row(started, cells, self.ctx.grid)
        return True

    def flush_scheme(self) -> None:
        """Make the additions of the pipetting scheme read so far (the table ended)."""
        scheme = getattr(self, "scheme", None)
        self.scheme = None
        if scheme is None:
            return
        steps = pipetting_scheme.additions(scheme)
        if steps and self.ctx.drafts and pipetting_scheme.refers_to_scheme(
                self.ctx.drafts[-1].step):
            self.ctx.remove_draft(self.ctx.drafts[-1])  # "Add the reagents as in the table"
        here = self.span
        self.span = scheme.span
        for step in steps:
            self._emit(step, " | ".join(scheme.header))
        self.span = here
        self.ctx.plate_phase = True

    def _table_row(self, sentence: Sentence, section: str) -> str | None:
        """A table row: a step-table row becomes a sentence; a pipetting row a dispense."""
        ctx = self.ctx
        cells = [self.clean(c) for c in sentence.cells]
        if len(cells) < 2 or section == "none":
            return None
        roles = _column_roles(cells)
        if roles is not None:
            ctx.table_columns, ctx.table_units = roles, header_units(cells)
            return None
        if ctx.table_columns and "action" in ctx.table_columns.values():
            return _row_sentence(with_units(cells, ctx.table_units), ctx.table_columns)
        if self._scheme_row(cells):
            return None  # a pipetting scheme's row: its additions come when the table ends
        label = cells[0]
        unit = re.search(r"\(\s*(µ|μ|u)?[lL]\s*\)|\b(?:µ|μ|u)[lL]\b|\bvolume\b", label)
        numbers = []
        for cell in cells[1:]:
            try:
                numbers.append(float(cell.replace(",", ".")))
            except ValueError:
                numbers = []
                break
        if not unit or not numbers or not (ctx.table_dispense or ctx.plate_phase):
            return None
        reagent = expand_abbreviation(clean_phrase(re.sub(r"\(.*?\)", "", label)), ctx.words)
        positive = [n for n in numbers if n > 0]
        target = sample_like_target(reagent)
        step = DispenseStep(reagent=reagent or "unnamed reagent",
                            target=target or "all", from_layout=target is not None)
        if positive and len(set(positive)) == 1:
            step.volume_ul = positive[0]
        else:
            low, high = (min(positive), max(positive)) if positive else (0, 0)
            step.warnings.append(
                f"the table gives different volumes per well ({low:g} to {high:g} µL); "
                "no single volume can be used: split the step by well or give it in the layout")
        self._emit(step, sentence.raw)
        ctx.plate_phase = True
        return None
