"""State the rule parser carries from sentence to sentence, and its draft steps.

A :class:`Draft` is an instrument step under construction together with the clause
it came from and facts the later passes need (did the clause name the plate, was
the wash "as before", is a lid step folded into an incubation ...).  The typed step
itself is always one of the shared models of :mod:`plateflow.model.protocol`.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from plateflow.model.plate_start import PlateStart
from plateflow.model.protocol import InstrumentStep, LidStep, ManualStep, Span
from plateflow.parse.wells import GRIDS, Grid


@dataclass
class Draft:
    """One instrument step in the making, with where it came from."""

    step: InstrumentStep
    span: Span
    clause: str
    plate_cue: bool = False  # the clause names the plate or its wells
    inherit: bool = False  # wash "as before" / "again": copy the previous wash
    more: int = 0  # wash "N more times": add to the previous wash
    unrolled: tuple[int, int] | None = None  # "(k/n)" of an unrolled wash
    restated: bool = False  # a dispense whose only content is a reagent name
    moved: bool = False  # the reorder pass moved it
    named: bool = True  # a wash whose liquid the text names
    total: int | None = None  # "repeat ... for a total of N washes"
    extra_repeats: int = 0  # "repeat N more times"
    mode_named: bool = True  # a read whose mode the text names
    block: int = -1  # the paragraph or list item of the source it came from
    detail: bool = False  # "Wash by filling each well with 300 µL": how the last wash is done
    title: bool = False  # from a list item's short first sentence that only names the step
    cycle_rounds: int | None = None  # the addition of a wash cycle the text counts (wash_rounds)
    placement: bool = False  # a read said only by putting the plate into the reader


@dataclass
class ParseContext:
    """What the parser knows while reading on: phase, last reagent, the wash liquid ..."""

    plate_phase: bool = False  # something has been put on the plate
    subject: str = ""  # the reagent the text last prepared or named
    tube_context: bool = False  # the previous sentence worked in tubes
    plate_mentioned: bool = False  # a recent sentence named the plate ("On the plate:")
    table_dispense: bool = False  # rows of the next table are pipetting volumes
    table_heading: str = ""
    table_columns: dict[int, str] | None = None  # column index -> role of a step table
    table_units: dict[int, str] | None = None  # column index -> its header's unit ("VOL_UL")
    explicit_reservoirs: dict[int, str] = field(default_factory=dict)
    volume_hints: dict[str, tuple[float, int]] = field(default_factory=dict)  # key -> (µL, line)
    order_notes: list[tuple] = field(default_factory=list)  # (incubation, before what, span)
    pending_references: list[tuple[list[float], int, bool]] = field(default_factory=list)
    drafts: list[Draft] = field(default_factory=list)
    manual: list[ManualStep] = field(default_factory=list)
    plate_start: list[PlateStart] = field(default_factory=list)  # held before the run
    warnings: list[str] = field(default_factory=list)
    manual_keys: set[str] = field(default_factory=set)
    grid: Grid = GRIDS[96]  # the plate the text works on ("a 384-well plate")
    words: Counter[str] = field(default_factory=Counter)  # the text's lower-case word counts
    last_wells: list[str] = field(default_factory=list)  # the explicit wells of the last step
    named_wells: set[str] = field(default_factory=set)  # every well a step named so far
    step_blocks: dict[int, int] = field(default_factory=dict)  # list number -> its block
    substep_blocks: dict[str, int] = field(default_factory=dict)  # "3.2" -> its block
    wash_section: list[tuple[int, str, int]] = field(default_factory=list)  # wash_definition
    wash_defined: bool = False  # a "wash = ..." line defines every wash (wash_definition)
    wash_programs: dict[str, str] = field(default_factory=dict)  # washer program -> its wash
    racks: dict[int, str] = field(default_factory=dict)  # a run sheet's rack -> what it holds
    map_labels: dict[str, list[str]] = field(default_factory=dict)  # a text plate map (text_map)
    map_roles: dict[str, str] = field(default_factory=dict)  # its labels' roles ("B": "blank")
    by_start: dict[int, list[Draft]] = field(default_factory=dict)
    """The drafts of each source offset, so that "did this sentence make a step" is one
    look-up, not a scan of every draft so far (which made long texts quadratic)."""

    def add_draft(self, draft: Draft) -> None:
        """Append ``draft`` (the only way drafts are added while reading)."""
        self.drafts.append(draft)
        self.by_start.setdefault(draft.span.start, []).append(draft)

    def remove_draft(self, draft: Draft) -> None:
        """Drop ``draft`` (folded into another step of its sentence)."""
        self.drafts.remove(draft)
        self.by_start[draft.span.start].remove(draft)

    def drafts_at(self, start: int) -> list[Draft]:
        """The drafts made so far from the sentence that starts at offset ``start``."""
        return self.by_start.get(start, [])

    def warn(self, message: str) -> None:
        if message not in self.warnings:
            self.warnings.append(message)


def next_draft(drafts: list[Draft], index: int, skip=(LidStep,)) -> int | None:
    """The index of the first draft after ``index`` that is not a ``skip`` step, or None."""
    for j in range(index + 1, len(drafts)):
        if not isinstance(drafts[j].step, skip):
            return j
    return None


def previous_draft(drafts: list[Draft], index: int, skip=(LidStep,)) -> int | None:
    """The index of the last draft before ``index`` that is not a ``skip`` step, or None."""
    for j in range(index - 1, -1, -1):
        if not isinstance(drafts[j].step, skip):
            return j
    return None
