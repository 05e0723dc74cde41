"""A course worksheet: steps labelled by part letter and number ("B3."), cited by label ("the
wells you used in B1 and B2"), an optional item marked by a bracket, and a part of questions
to the student (wordings of our own)."""

from __future__ import annotations

import pytest

from plateflow.parse.parser import parse_protocol
from plateflow.parse.sections import section_kind
from plateflow.parse.step_labels import cite_step_labels, step_labels

_SHEET = """Practical 4: Lowry assay
PART B - The plate
B1. Pipette 10 µL of each standard into wells A1-A6 and again into B1-B6.
B2. Pipette 10 µL of the samples into wells C1-D3.
B3. Add 200 µL of reagent to {target}.
B4. Incubate for 10 min at room temperature.
B5. Read the absorbance at 750 nm.
B6. {optional} Read the plate again after 20 min.

PART C - {questions}
C1. Which wavelength does the blue complex absorb at? __750 nm__
C2. Why do you read within 30 min? __the colour fades__
"""


@pytest.mark.parametrize("target", [
    "every well you used in B1 and B2 (A1-B6, C1-D3)",
    "the wells from B1 and B2 (A1-B6, C1-D3)",
    "each well filled in steps B1, B2 (A1-B6, C1-D3)",
])
def test_step_labels_cited_by_a_step_are_no_wells(target: str) -> None:
    text = _SHEET.format(target=target, optional="(optional)", questions="Questions")
    reagent = parse_protocol(text).instrument[2]
    assert reagent.volume_ul == 200 and len(reagent.target) == 18


@pytest.mark.parametrize("optional", ["(Only if time permits - optional)", "(optional)",
                                      "[only if time permits]"])
def test_an_item_made_optional_by_a_bracket_is_not_run(optional: str) -> None:
    text = _SHEET.format(target="all wells used", optional=optional, questions="Questions")
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument].count("read") == 1
    assert any("not executed" in w for w in protocol.warnings)


def test_a_bracket_that_says_do_it_anyway_keeps_the_item() -> None:
    text = _SHEET.format(target="all wells used", questions="Questions",
                         optional="(optional - but always do it for screening plates)")
    assert [s.op for s in parse_protocol(text).instrument].count("read") == 2


@pytest.mark.parametrize("questions", ["Questions", "Pre-lab questions", "Review questions"])
def test_a_part_of_questions_gives_no_steps(questions: str) -> None:
    assert section_kind(f"PART C - {questions}") == "none"
    text = _SHEET.format(target="all wells used", optional="(optional)", questions=questions)
    reads = [s for s in parse_protocol(text).instrument if s.op == "read"]
    assert [r.wavelength_nm for r in reads] == [750]


def test_only_the_texts_own_labels_are_cited() -> None:
    labels = step_labels(["B1.", "B2.", "B3.", "1."])
    assert labels == {"B1", "B2", "B3"}
    assert cite_step_labels("as in B1 and B2", labels) == "as in step_B1 and step_B2"
    assert cite_step_labels("into wells B1 and B2", labels) == "into wells B1 and B2"
    assert cite_step_labels("as in B1 and H7", labels) == "as in B1 and H7"
    assert step_labels(["A1.", "1.", "2."]) == frozenset()


@pytest.mark.parametrize("row", [
    "S0          0               __0__           __200__",
    "S1        125             12.5        187.5",
    "Q2   50   25   75",
])
def test_a_table_row_of_numbers_is_no_heading(row: str) -> None:
    from plateflow.parse.lines import _is_heading_like

    assert not _is_heading_like("    " + row, "    S2   250   25   175")


@pytest.mark.parametrize("caution", ["Do not shake (foam!).", "Do not vortex the reagent.",
                                     "Never freeze the conjugate."])
def test_a_caution_in_the_preparation_is_listed_for_the_person(caution: str) -> None:
    text = ("Lowry assay\nPART A - Preparation\nA1. Warm the reagent to room temperature. "
            f"{caution}\n\nPART B - The plate\nB1. Add 10 µL of sample to each well.\n"
            "B2. Read the absorbance at 750 nm.\n")
    listed = " ".join(m.text for m in parse_protocol(text).manual)
    assert caution.rstrip(".") in listed
