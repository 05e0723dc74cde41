"""A heading's bracketed remark says how the section's work is done ("Plate work (UV plate,
black plate not needed)"); its words do not make the section a notes or materials section
without steps (plateflow/parse/sections.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.sections import section_kind

STEPS = ("1. You will add 150 µL of substrate mix to each well.\n"  # (an imperative is read
         "2. You will incubate 10 min at 30 °C.\n"  # under any heading; a person's "you
         "3. You will read absorbance at 405 nm.\n")  # will" only under one of steps)


def ops(text: str) -> list[str]:
    return [s.op for s in parse_protocol(text).instrument]


@pytest.mark.parametrize("heading", [
    "On the plate (clear 96-well; a lid is not needed)",
    "Assay (see the notes below for the blanks)",
    "In the reader (no shaking required, reagents at RT)",
    "Plate work (UV plate, black plate not needed)",
])
def test_steps_under_a_heading_with_a_remark_are_read(heading):
    assert ops(f"Enzyme run\n\n{heading}\n{STEPS}") == ["dispense", "incubate", "read"]


@pytest.mark.parametrize("heading, kind", [
    ("Plate steps (tips needed: 200 µL)", "normal"),
    ("Notes (for the analysis)", "none"),  # the words outside the brackets still decide
    ("Materials (not supplied)", "none"),
    ("(Notes)", "none"),  # all remark: read whole
])
def test_only_the_words_outside_the_brackets_decide(heading, kind):
    assert section_kind(heading) == kind
