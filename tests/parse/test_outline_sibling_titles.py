"""A study plan or SOP numbers its sub-sections alike ("7.3.1 Background", "7.3.2 Samples",
"7.3.3 Plate procedure"): once one of them is a heading, a sibling whose words can title a
section is a heading too, whatever the line under it is (a paragraph of prose, not a step).
Read as a step of the first section, every section below stayed under the first one's
heading; under a background heading the plate procedure gave no step at all."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ReadStep
from plateflow.parse import parse_protocol
from plateflow.parse.section_headings import is_outline_title
from plateflow.parse.segment import segment

PLANS = [
    # a background section first, then prose under each sibling title
    ("4.2 Esterase activity\n\n"
     "4.2.1 Background\n"
     "Activity is measured by the yellow product of the reaction.\n\n"
     "4.2.2 Samples\n"
     "Within two days of the collection each sample is thawed once on ice.\n\n"
     "4.2.3 Plate procedure\n"
     "All wells are run in duplicate in a clear plate at room temperature.\n"
     "  (1) Pipette 25 uL of diluted sample into the sample wells.\n"
     "  (2) Add 150 uL of chromogen solution to each well.\n"
     "  (3) Read the absorbance at 405 nm.\n"),
    # the parent number titles the part, the siblings have closing remarks
    ("9.4 Enzyme assay\n\n"
     "9.4.1 Principle\n"
     "Activity is determined by the release of a coloured product, adapted to 96-well plates.\n\n"
     "9.4.2 Reagents (made up on the day of use)\n"
     "Substrate stock will be kept in the dark until it is used.\n\n"
     "9.4.3 Assay steps (performed at room temperature)\n"
     "Each run will contain a blank of buffer only.\n"
     "a) Add 40 uL of sample to each well.\n"
     "b) Add 60 uL of substrate to each well.\n"
     "c) Read at 405 nm.\n"),
    # a top-level part over them, a summary section between
    ("12. Study design\n"
     "12.1 Introduction\n"
     "Esterase activity is measured in tissue extracts from all animals.\n\n"
     "12.2 Overview of the work\n"
     "Extracts are prepared on the morning of the measurement by the technician.\n\n"
     "12.3 Measurement\n"
     "Plates will be read within one hour of the last addition by the analyst.\n"
     "1. Dispense 30 uL of extract into the wells.\n"
     "2. Add 170 uL of reagent to every well.\n"
     "3. Read absorbance at 412 nm.\n"),
]


@pytest.mark.parametrize("text", PLANS)
def test_the_sibling_titles_of_an_outline_are_headings(text):
    headings = [heading for _, heading in segment(text).headings]
    assert len(headings) >= 3
    assert not any(s.kind == "list" and s.raw in headings for s in segment(text).sentences)


@pytest.mark.parametrize("text", PLANS)
def test_the_plate_procedure_below_a_background_section_is_read(text):
    steps = parse_protocol(text).instrument
    assert len([s for s in steps if isinstance(s, DispenseStep)]) == 2
    assert len([s for s in steps if isinstance(s, ReadStep)]) == 1


@pytest.mark.parametrize("item, mark, following, marks", [
    ("Washing", "5.2", "5.3 Add 100 uL of substrate.", {"5.1"}),  # a terse step list
    ("Washing", "5.2", "The plate is washed by the washer.", set()),  # no title numbered yet
    ("Add the substrate", "5.2", "The plate turns blue.", {"5.1"}),  # an instruction
    ("Incubation for 30 min", "5.2", "The plate is kept dark.", {"5.1"}),  # a quantity
    ("Washing", "6.2", "The plate is washed by the washer.", {"5.1"}),  # another part's number
])
def test_what_is_no_sibling_title(item, mark, following, marks):
    assert not is_outline_title(item, mark, following, marks)


@pytest.mark.parametrize("item, mark, following, marks", [
    ("Washing", "5.2", "The plate is washed by the washer.", {"5.1"}),
    ("Sample preparation (performed in tubes)", "3.1.2", "Tubes are kept on ice.", {"3.1.1"}),
    ("Acceptance criteria", "8.4", "A run is valid when the blank is low.", {"8"}),
])
def test_what_is_a_sibling_title(item, mark, following, marks):
    assert is_outline_title(item, mark, following, marks)
