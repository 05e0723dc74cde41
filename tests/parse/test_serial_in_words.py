"""Issue 13, blind-set classes of PDF-pasted kit text: rows crossed with columns, a serial
dilution carried on in words, its last-row discard, and a heading that only looks like a
bibliography.  Every sentence here is written for these tests."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from plateflow.model.protocol import DispenseStep, RemoveStep, TransferStep
from plateflow.parse import parse_protocol
from plateflow.parse.sections import section_kind
from plateflow.parse.segment import segment
from plateflow.parse.wells import line_wells


def _block(rows: str, columns: range) -> set[str]:
    return {f"{r}{c}" for r in rows for c in columns}


@pytest.mark.parametrize(("text", "wells"), [
    ("into the wells of rows B-H in columns 1-3", _block("BCDEFGH", range(1, 4))),
    ("to columns 10 and 11, rows B-G only", _block("BCDEFG", (10, 11))),
    ("to row A of columns 4 to 6", _block("A", range(4, 7))),
    ("rows C through E, columns 7-9", _block("CDE", range(7, 10))),
    ("in columns 2, 4 and 6 of rows A-B", _block("AB", (2, 4, 6))),
])
def test_rows_and_columns_named_together_are_their_crossing(text, wells):
    assert set(line_wells(text)) == wells


@pytest.mark.parametrize(("text", "wells"), [
    ("to row A and column 12", _block("A", range(1, 13)) | _block("ABCDEFGH", (12,))),
    ("into column 1 & row H", _block("ABCDEFGH", (1,)) | _block("H", range(1, 13))),
    ("columns 1-2", _block("ABCDEFGH", (1, 2))),
])
def test_rows_and_columns_joined_by_and_stay_both_lines(text, wells):
    assert set(line_wells(text)) == wells


START = """1. Pipette 100 uL of the top calibrator into A1-A3.
2. Put 50 uL of assay buffer into rows B-H of columns 1-3.
"""
DOWN_TO_G = _block("BCDEFG", range(1, 4))


@pytest.mark.parametrize("series", [
    "3. Move 50 uL from row A to row B and mix, then from B to C, and so on down to row G.",
    "3. Transfer 50 uL from row A to row B, mix well, and carry on row by row through row G.",
    "3. Take 50 uL from row A into row B, pipette to mix, and continue in the same way "
    "until row G.",
    "3. Move 50 uL from row A to row B; mix. Then from B to C, C to D, D to E, E to F "
    "and F to G.",
])
def test_a_serial_dilution_carried_on_in_words_runs_to_its_last_row(series):
    protocol = parse_protocol(START + series + "\n4. Read at 450 nm.\n")
    transfers = [s for s in protocol.instrument if isinstance(s, TransferStep)]
    assert len(transfers) == 1, protocol.instrument
    step = transfers[0]
    assert set(step.targets) == DOWN_TO_G
    assert step.sources[:3] == ["A1", "A2", "A3"]
    # the liquid that moves is the one in row A, not the buffer added last
    assert "calibrator" in step.reagent.lower()


@pytest.mark.parametrize("discard", [
    "4. Discard the 50 uL taken out of row G.",
    "4. Aspirate 50 uL from G1, G2 and G3 and discard it.",
    "4. Remove 50 uL from row G to waste.",
])
def test_the_surplus_of_the_last_row_is_removed_from_that_row(discard):
    text = START + ("3. Move 50 uL from row A to row B and mix, and so on down to row G.\n"
                    + discard + "\n5. Read at 450 nm.\n")
    protocol = parse_protocol(text)
    removes = [s for s in protocol.instrument if isinstance(s, RemoveStep)]
    assert len(removes) == 1, protocol.instrument
    assert set(removes[0].target) == _block("G", range(1, 4))


@pytest.mark.parametrize("heading", [
    "5.1 Nitrite Standard Reference Curve",
    "Reference Standard Dilutions",
    "Preparing the reference curve on the plate",
])
def test_a_reference_curve_heading_keeps_its_steps(heading):
    assert section_kind(heading) != "none"
    text = f"{heading}\n1. Add 50 uL of standard to wells A1-A3.\n2. Read at 540 nm.\n"
    protocol = parse_protocol(text)
    assert any(isinstance(s, DispenseStep) for s in protocol.instrument)


@pytest.mark.parametrize("heading", ["References", "7. References", "Selected references",
                                     "Bibliography", "Literature cited"])
def test_a_bibliography_heading_holds_no_steps(heading):
    assert section_kind(heading) == "none"


@pytest.mark.parametrize(("sub", "step"), [
    ("4.2 Colour Development", "4. Using a multichannel pipette, add 50 uL of developer to "
                               "all wells."),
    ("3.3 Detection", "7. Pipette 100 uL of the conjugate into each well."),
    ("6.1 Signal readout", "9. Read the plate at 540 nm."),
])
def test_a_dotted_sub_heading_above_a_plain_numbered_step_is_a_heading(sub, step):
    text = f"1. Add 50 uL of standard to wells A1-A3.\n{sub}\n{step}\n"
    segmented = segment(text)
    assert any(name == sub.split(" ", 1)[1] for _, name in segmented.headings)
    protocol = parse_protocol(text)
    assert len(protocol.instrument) == 2, protocol.instrument


def test_a_dotted_item_followed_by_its_dotted_sibling_stays_a_step():
    text = "5.1 Add 50 uL of standard to wells A1-A3.\n5.2 Read at 450 nm.\n"
    assert segment(text).headings == []


@pytest.mark.parametrize(("text", "count"), [
    ("rows A and H, columns 1 and 12", 36),
    ("rows A & H and columns 1 & 12", 36),
    ("columns 1 and 12, rows A and H", 36),
])
def test_two_paired_lines_each_way_are_the_outer_ring(text, count):
    assert len(line_wells(text)) == count


@pytest.mark.parametrize("line", [
    "Fill the outer wells (rows A and H, columns 1 and 12) with 200 uL PBS to limit evaporation.",
    "Fill the edge wells with 200 uL sterile water to reduce evaporation.",
    "Fill the border wells with 200 uL of medium to stop edge effects.",
])
def test_wells_filled_with_a_liquid_are_the_wells_named_before_with(line):
    protocol = parse_protocol("1. Add 100 uL cells to wells B2-G11.\n2. " + line + "\n")
    step = [s for s in protocol.instrument if isinstance(s, DispenseStep)][1]
    assert isinstance(step.target, list) and len(step.target) == 36
    assert step.volume_ul == 200


ACROSS_START = "1. Add 100 uL diluent to columns 2-11.\n2. Add 200 uL standard to column 1.\n"


@pytest.mark.parametrize("series", [
    "3. Transfer 100 uL from column 1 to column 2, mix, repeat down to column 11.",
    "3. Move 100 uL from column 1 to column 2, mix 3 times, and so on across the plate to "
    "column 11.",
    "3. Take 100 uL from column 1 to column 2, mix, continue column by column through column "
    "11, then discard 100 uL from column 11.",
])
def test_a_series_across_columns_carried_on_in_words_ends_at_its_column(series):
    protocol = parse_protocol(ACROSS_START + series + "\n4. Read at 450 nm.\n")
    transfers = [s for s in protocol.instrument if isinstance(s, TransferStep)]
    assert len(transfers) == 1, protocol.instrument
    assert set(transfers[0].targets) == _block("ABCDEFGH", range(2, 12))
    assert transfers[0].reagent == "standard"


@pytest.mark.parametrize(("line", "first", "second"), [
    ("Add 10 uL compound to columns 2-9 and 10 uL vehicle to columns 10 and 11, rows B-G only.",
     _block("BCDEFG", range(2, 10)), _block("BCDEFG", (10, 11))),
    ("Add 20 uL inhibitor to columns 1-3 and 5 uL dye to wells A4-A6, rows A-D only.",
     _block("ABCD", range(1, 4)), _block("A", range(4, 7))),
    ("Add 30 uL drug to rows A-B and 30 uL solvent to rows C-D, in columns 1-6 only.",
     _block("AB", range(1, 7)), _block("CD", range(1, 7))),
])
def test_a_closing_rows_or_columns_only_narrows_every_line_of_the_sentence(line, first, second):
    protocol = parse_protocol("1. Add 100 uL cells to all wells.\n2. " + line + "\n")
    added = [s for s in protocol.instrument if isinstance(s, DispenseStep)][1:]
    assert [set(s.target) for s in added] == [first, second]


@given(st.integers(0, 7), st.integers(0, 7), st.integers(1, 12), st.integers(1, 12),
       st.sampled_from(["in", "of", ",", "within"]))
def test_any_row_range_crossed_with_any_column_range_is_their_product(r1, r2, c1, c2, join):
    rows = "ABCDEFGH"[min(r1, r2):max(r1, r2) + 1]
    columns = range(min(c1, c2), max(c1, c2) + 1)
    text = f"into rows {rows[0]}-{rows[-1]} {join} columns {columns[0]}-{columns[-1]}"
    assert set(line_wells(text)) == _block(rows, columns)
