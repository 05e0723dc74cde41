"""A numbered sub-section title a blank line above its list ("8.1 Summary ...", blank,
"1. Add ...") is a heading, so that a summary told before the detailed steps runs once."""

from __future__ import annotations

import pytest

from plateflow.parse.parser import parse_protocol
from plateflow.parse.segment import segment

_BODY = """{first}

   1. Add 100 µL diluent to each well.
   2. Add 50 µL standard or sample. Incubate 2 h at RT.
   3. Wash 4 times.
   4. Add 100 µL conjugate. Incubate 1 h at RT.
   5. Wash 4 times.
   6. Add 100 µL TMB. Incubate 15 min at RT in the dark.
   7. Add 50 µL stop solution and read at 450 nm.

{second}

 1. Add 100 µL of diluent to each well.
 2. Add 50 µL of standard or sample to the wells. Cover and incubate for 2 hours at room
    temperature.
 3. Aspirate and wash each well four times with 300 µL of wash buffer.
 4. Add 100 µL of conjugate to each well. Incubate for 1 hour at room temperature.
 5. Repeat the wash as in step 3.
 6. Add 100 µL of TMB to each well. Incubate for 15 minutes at room temperature in the dark.
 7. Add 50 µL of stop solution to each well. Read at 450 nm within 30 minutes.
"""

_TITLES = [
    ("8.1 Summary of the assay procedure", "8.2 Detailed procedure"),
    ("4.1 Assay summary", "4.2 Step-by-step procedure"),
    ("6.1. Procedure in brief", "6.2. Full protocol"),
]


@pytest.mark.parametrize(("first", "second"), _TITLES)
def test_a_numbered_title_above_a_blank_line_is_a_heading(first: str, second: str) -> None:
    headings = [text for _, text in segment(_BODY.format(first=first, second=second)).headings]
    assert first.split(None, 1)[1] in headings
    assert second.split(None, 1)[1] in headings


@pytest.mark.parametrize(("first", "second"), _TITLES)
def test_a_numbered_summary_before_the_procedure_runs_once(first: str, second: str) -> None:
    steps = parse_protocol(_BODY.format(first=first, second=second)).instrument
    ops = [s.op for s in steps]
    assert ops.count("wash") == 2
    assert ops.count("read") == 1
    # the detailed steps are the ones kept: they give the wash volume
    assert all(s.volume_ul == 300 for s in steps if s.op == "wash")


@pytest.mark.parametrize("first_line", [
    "Glucose was measured by the glucose oxidase method (Trinder)",
    "Cells were counted on a haemocytometer (trypan blue)",
    "Protein was assayed with the BCA reagent (Pierce)",
])
def test_a_first_line_that_runs_on_as_prose_is_no_title(first_line: str) -> None:
    text = (f"2.4. Methods\n\n{first_line}\nwith a plate reader at 540 nm. Add 10 µL sample "
            "to each well. Add 200 µL reagent. Incubate 10 min at 37 °C. Read at 540 nm.\n")
    assert segment(text).title != first_line
