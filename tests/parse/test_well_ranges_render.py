"""structured.txt writes a step's explicit wells as rectangles ("A1-H2, A3-H12"), and the
rule parser reads them back as the same wells (property test over random well sets)."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.model.protocol import DispenseStep
from plateflow.model.render import step_text
from plateflow.model.well_ranges import rectangles, wells_text
from plateflow.parse import parse_protocol

ROWS = "ABCDEFGH"
ALL96 = [f"{r}{c}" for c in range(1, 13) for r in ROWS]


def test_a_full_plate_and_two_blocks_read_as_ranges() -> None:
    by_rows = sorted(ALL96, key=lambda w: (w[0], int(w[1:])))
    assert wells_text(by_rows) == "A1-H12"
    two_blocks = [w for w in by_rows if int(w[1:]) <= 2] + [w for w in by_rows if int(w[1:]) > 2]
    assert wells_text(two_blocks) == "A1-H2, A3-H12"
    assert wells_text(ALL96[:16]) == "A1-H1, A2-H2"  # column by column: one column each
    assert wells_text(["A1", "B1", "C1"]) == "A1-C1"
    assert wells_text(["B5"]) == "B5"
    assert wells_text(["A1", "A3"]) == "A1, A3"


def test_names_that_are_no_wells_stay_as_written() -> None:
    assert wells_text(["A1", "reservoir"]) == "A1, reservoir"
    assert rectangles(["A1", "A1"]) is None  # a well twice: no rectangles


@settings(max_examples=60, deadline=None)
@given(st.permutations(ALL96), st.integers(1, 96))
def test_the_rectangles_read_row_by_row_are_the_list(order: list[str], size: int) -> None:
    wells = list(order[:size])
    boxes = rectangles(wells)
    covered = [f"{ROWS[r]}{c}" for top, bottom, left, right in boxes
               for r in range(top, bottom + 1) for c in range(left, right + 1)]
    assert covered == wells


@settings(max_examples=40, deadline=None)
@given(st.sets(st.sampled_from(ALL96), min_size=2, max_size=96), st.booleans())
def test_the_written_step_reads_back_as_the_same_wells(wells: set[str], by_rows: bool) -> None:
    ordered = sorted(wells, key=(lambda w: (w[0], int(w[1:]))) if by_rows else
                     (lambda w: (int(w[1:]), w[0])))
    step = DispenseStep(reagent="conjugate", volume_ul=50.0, target=ordered)
    line = step_text(step)
    again = parse_protocol(f"Procedure\n1. {line}\n").instrument[0]
    assert isinstance(again, DispenseStep)
    assert again.target == ordered
