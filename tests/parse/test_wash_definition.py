"""A wash defined once in a section of its own and referred to by the steps (issue 13):
"wash as described under 'Washing'", "perform the wash procedure (section 3)", "wash (see
Plate washing)".  The section is no step; each referring wash has its count, volume and
liquid.  A section under a wash heading that no step refers to stays plate work."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.wash_definition import is_wash_heading, section_wash

DEFINITIONS = [
    ("Serum ELISA\n\nPlate wash procedure\nAll washes are done by hand: flick out the wells, "
     "add 300 µL PBST to every well and flick out again. Do this four times in all.\n\n",
     (4, 300.0, "PBST")),
    ("Kit manual\n\n3. Washing\nAspirate the wells and dispense 250 µl of 1x Wash Solution per "
     "well; five cycles make one wash.\n\n", (5, 250.0, "Wash Solution")),
    ("Lab method\n\nWashing the plate\nEach wash: empty the wells, then fill them with 350 µL "
     "of TBS-T (TBS, 0.1% Tween) using the washer. Repeat for a total of three washes. Blot "
     "dry after the last one.\n\n", (3, 350.0, "TBS-T")),
]
REFERENCES = [
    "Wash as described under 'Washing'.",
    "Perform the wash procedure (see above).",
    "Wash the plate according to section 3.",
    "Carry out the plate wash as detailed under Plate wash procedure.",
    "Wash (see Washing).",
]


def _steps(head: str, reference: str):
    text = (head + "Procedure\n1. Add 100 µL of coating antigen to each well and incubate "
            f"1 h at 37 °C.\n2. {reference}\n3. Add 100 µL of TMB to each well and incubate "
            "10 min.\n4. Read the absorbance at 650 nm.\n")
    return parse_protocol(text).instrument


@pytest.mark.parametrize("head, expected", DEFINITIONS)
@pytest.mark.parametrize("reference", REFERENCES)
def test_a_referring_wash_takes_the_section_wash(head, expected, reference):
    steps = _steps(head, reference)
    assert [s.op for s in steps] == ["dispense", "incubate", "wash", "dispense", "incubate",
                                     "read"]
    wash = steps[2]
    assert (wash.repeats, wash.volume_ul, wash.reagent) == expected


def test_a_wash_that_gives_its_own_count_keeps_it():
    steps = _steps(DEFINITIONS[0][0], "Wash twice as described under 'Plate wash procedure'.")
    wash = next(s for s in steps if s.op == "wash")
    assert (wash.repeats, wash.volume_ul) == (2, 300.0)


def test_a_wash_section_no_step_refers_to_stays_plate_work():
    text = ("Coating\nAdd 100 µL capture antibody to each well and incubate overnight at 4 °C.\n"
            "Washing\nWash the plate three times with 300 µL PBST.\nBlocking\nAdd 200 µL "
            "blocking buffer and incubate 1 h.\nWashing\nWash as before.\nDetection\n"
            "Add 100 µL TMB and read at 450 nm.\n")
    washes = [s for s in parse_protocol(text).instrument if s.op == "wash"]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(3, 300.0), (3, 300.0)]


@pytest.mark.parametrize("heading, expected", [
    ("Washing", True), ("4. Wash procedure", True), ("Plate washing:", True),
    ("Washing the plate", True), ("Wash buffer preparation", False), ("Procedure", False),
    ("Washing and blocking", False),
])
def test_wash_headings(heading, expected):
    assert is_wash_heading(heading) is expected


def test_a_section_with_neither_count_nor_volume_defines_nothing():
    assert section_wash(["Use the plate washer for every wash."]) is None


@pytest.mark.parametrize("reference", ["Wash as described.", "Wash the plate in the usual way.",
                                       "Wash as above."])
def test_a_generic_reference_takes_a_section_that_stands_first(reference):
    wash = next(s for s in _steps(DEFINITIONS[2][0], reference) if s.op == "wash")
    assert (wash.repeats, wash.volume_ul, wash.reagent) == DEFINITIONS[2][1]


def test_a_wash_section_between_the_steps_is_a_step_for_a_generic_reference():
    text = ("Procedure\n1. Add 100 µL capture antibody to each well and incubate 1 h.\n\n"
            "Washing\nWash the plate three times with 300 µL PBST.\n\n"
            "Detection\n2. Add 100 µL conjugate to each well, incubate 30 min, then wash as "
            "described above.\n3. Add 100 µL TMB and read at 450 nm.\n")
    washes = [s for s in parse_protocol(text).instrument if s.op == "wash"]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(3, 300.0), (3, 300.0)]


@pytest.mark.parametrize("label, reference", [
    ("Plate washing: every wash is 3 x 300 µL PBST with the plate washer.",
     "Wash the plate (see Notes)."),
    ("Washing: each wash consists of 3 cycles of 300 µL PBST.", "Wash as described."),
    ("Wash procedure: aspirate, fill the wells with 300 µL PBST using a multichannel, "
     "3 times in all.", "Perform the wash procedure."),
])
def test_a_labelled_wash_line_outside_the_steps_defines_the_wash(label, reference):
    text = (f"Anti-X ELISA\n\nNotes\n{label}\nKeep reagents cold.\n\nProcedure\n"
            "1. Add 100 µL of sample to each well. Incubate 1 h.\n"
            f"2. {reference}\n3. Add 100 µL TMB, read at 450 nm.\n")
    protocol = parse_protocol(text)
    washes = [s for s in protocol.instrument if s.op == "wash"]
    assert [(w.repeats, w.volume_ul, w.reagent) for w in washes] == [(3, 300.0, "PBST")]
    assert not any(w.startswith("line 4:") for w in protocol.warnings)


def test_a_labelled_wash_in_the_numbered_steps_is_a_step():
    text = ("Procedure\n1. Add 100 µL of sample to each well. Incubate 1 h.\n"
            "2. Washing: aspirate and wash 3 times with 300 µL PBST.\n"
            "3. Add 100 µL conjugate, incubate 30 min, then wash as described above.\n"
            "4. Add 100 µL TMB, read at 450 nm.\n")
    washes = [s for s in parse_protocol(text).instrument if s.op == "wash"]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(3, 300.0), (3, 300.0)]
