"""Robot texts written column by column (issue 13, "robot-oriented texts").

"Aspirate column 1 ... repeat step N for all columns", "dispense wash buffer into column 1,
repeat for all columns, aspirate, repeat, repeat steps X-Y for a total of 4 washes" is one
emptying and one wash of 4 over the plate, not a step per line; a step list item that opens
with "(Note: ...)" still has its instruction; a modal passive ("the plate should be
incubated ...") and a passive after a fronted "After the last step," are steps.
"""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.asides import blank_leading_notes
from plateflow.parse.quantities import find_repeats

CYCLES = [
    """\
1. Add 100 µL of conjugate to all wells.
2. Aspirate 100 µL from all wells in column 1.
3. Repeat step 2 for all columns on the plate.
4. Dispense 300 µL of wash buffer into all wells in column 1.
5. Repeat step 4 for every column.
6. Aspirate 300 µL from all wells in column 1.
7. Repeat step 6 for all columns.
8. Repeat steps 4-7 for a total of 3 washes.
9. Add 100 µL of TMB to all wells.
""",
    """\
1. Add 100 µL of conjugate to all wells.
2. Remove the liquid from the wells of column 1 with the multichannel.
3. Repeat step 2 for the remaining columns.
4. Transfer 300 µL of wash buffer into column 1.
5. Repeat step 4 for the other columns.
6. Aspirate 300 µL from column 1 (3 washes total).
7. Repeat step 6 for the remaining columns.
8. Repeat steps 4-7 for a total of 3 washes per well.
9. Add 100 µL of TMB to all wells.
""",
    """\
Step 1. Add 100 µL of conjugate to all wells.
Step 2. Aspirate 100 µL from all wells in column 1.
Step 3. Repeat step 2 across the whole plate.
Step 4. Add 300 µL of wash buffer into all wells in column 1.
Step 5. Repeat step 4 for each column.
Step 6. Aspirate 300 µL from column 1.
Step 7. Repeat step 6 for each column.
Step 8. Repeat steps 4 to 7 for a total of 3 washes.
Step 9. Add 100 µL of TMB to all wells.
""",
]


@pytest.mark.parametrize("text", CYCLES)
def test_column_wise_aspirate_and_refill_is_one_wash_of_the_plate(text):
    steps = parse_protocol(text).instrument
    washes = [s for s in steps if isinstance(s, WashStep)]
    assert len(washes) == 1, steps
    assert washes[0].repeats == 3 and washes[0].volume_ul == 300
    assert washes[0].target == "all"
    dispenses = [s for s in steps if isinstance(s, DispenseStep)]
    assert [d.reagent for d in dispenses] == ["conjugate", "TMB"]


@pytest.mark.parametrize("text, expected", [
    ("Repeat step 2 for rows B-D", {f"{r}{c}" for r in "ABCD" for c in range(1, 13)}),
    ("Repeat step 2 for columns 2-3", {f"A{c}" for c in range(1, 13)}
     | {f"{r}{c}" for r in "ABCDEFGH" for c in (2, 3)}),
])
def test_repeat_for_named_lines_adds_those_wells(text, expected):
    protocol = parse_protocol(f"1. Add 50 µL of buffer to all wells.\n2. Add 20 µL of dye to row A."
                              f"\n3. {text}.\n4. Read at 450 nm.\n")
    dye = [s for s in protocol.instrument if isinstance(s, DispenseStep) and s.reagent == "dye"]
    assert len(dye) == 1 and set(dye[0].target) == expected


@pytest.mark.parametrize("phrase, total", [
    ("keep the tips - 4 washes total", 4), ("three washes in total", 3),
    ("for 5 cycles total", 5)])
def test_n_washes_total_is_a_total(phrase, total):
    hits = [h for h in find_repeats(phrase) if h.role == "total"]
    assert [h.value for h in hits] == [total]


@pytest.mark.parametrize("item", [
    "3. (NOTE: be quick here) Add 50 µL of stop solution to all wells",
    "- (Caution: corrosive) (Tip: use a reservoir) Add 50 µL of stop solution to every well.",
    "c) [Important: keep the order] Add 50 µL of stop solution to each well.",
])
def test_a_step_that_opens_with_a_note_keeps_its_instruction(item):
    blanked = blank_leading_notes(item)
    assert len(blanked) == len(item) and "Add 50" in blanked and "(" not in blanked[:30]
    text = f"1. Add 100 µL of TMB to all wells.\n2. Incubate 15 min.\n{item}\n4. Read at 450 nm.\n"
    stops = [s for s in parse_protocol(text).instrument
             if isinstance(s, DispenseStep) and "stop" in s.reagent]
    assert len(stops) == 1 and stops[0].volume_ul == 50


def test_a_note_with_nothing_after_it_stays_a_note():
    assert blank_leading_notes("4. (Note: the plate may be stored at 4 °C)") == \
        "4. (Note: the plate may be stored at 4 °C)"


@pytest.mark.parametrize("sentence, seconds", [
    ("The plate should be incubated at 37 °C for 15 minutes.", 900),
    ("After the last addition, the plate must be incubated for 1 h at 37 °C.", 3600),
    ("Immediately after step 1, the strip plate is to be kept at 37 °C for 30 min.", 1800),
])
def test_modal_and_fronted_passive_incubations_are_steps(sentence, seconds):
    text = f"1. Add 100 µL of conjugate to all wells.\n2. {sentence}\n3. Read at 450 nm.\n"
    waits = [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
    assert len(waits) == 1 and waits[0].duration_s == seconds


@pytest.mark.parametrize("sentence", [
    "Wash buffer must be dispensed with equal force in order to wash the wells evenly.",
    "The wells should be washed carefully.",
    "When the substrate is added, the colour develops.",
])
def test_advice_in_the_passive_is_no_step(sentence):
    text = f"1. Add 100 µL of conjugate to all wells.\n2. {sentence}\n3. Read at 450 nm.\n"
    ops = [s.op for s in parse_protocol(text).instrument]
    assert ops == ["dispense", "read"]
