"""A quick reference above a full procedure whose steps sit under the headings of its parts
("FULL PROCEDURE" / "Reagent preparation" / "Assay") is a summary, not a second run; a
heading with a semicolon in its brackets is still a heading.  Texts written for these tests."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

PARTS = """Human IL-1b ELISA bench card

{summary_heading}
{summary}

{procedure_heading}

Reagent preparation
Dilute the wash concentrate 1:20 in water.

{assay_heading}
1. Add 100 uL of standard or sample to the wells.
2. Incubate for 2 hours at room temperature.
3. Wash four times with 300 uL of wash buffer.
4. Add 100 uL of TMB and incubate for 15 minutes in the dark.
5. Add 50 uL of stop solution.
6. Read at 450 nm.
"""


@pytest.mark.parametrize("summary_heading, summary", [
    ("QUICK REFERENCE", "100 uL sample -> 2 h RT -> wash x4 -> 100 uL TMB -> 15 min -> 50 uL "
                        "stop -> read 450 nm"),
    ("At a glance:", "100 µL sample → 2 h RT → wash ×4 → 100 µL TMB → 15 min dark → stop → "
                     "450 nm"),
    ("Summary", "Samples (100 uL) 2 h at RT, four washes, TMB 100 uL for 15 min, 50 uL stop, "
                "read at 450 nm."),
])
@pytest.mark.parametrize("procedure_heading, assay_heading", [
    ("FULL PROCEDURE", "Assay (everything in duplicate; follow the plate map)"),
    ("Detailed protocol", "Running the assay"),
    ("Procedure", "Assay steps (in duplicate; at room temperature)"),
])
def test_the_summary_is_no_second_run(summary_heading: str, summary: str,
                                      procedure_heading: str, assay_heading: str) -> None:
    text = PARTS.format(summary_heading=summary_heading, summary=summary,
                        procedure_heading=procedure_heading, assay_heading=assay_heading)
    ops = [s.op for s in parse_protocol(text).instrument]
    assert ops == ["dispense", "incubate", "wash", "dispense", "incubate", "dispense", "read"]


def test_an_arrow_card_alone_is_the_protocol() -> None:
    text = ("IL-1b bench card\n\nQUICK REFERENCE\n100 uL sample -> 2 h RT -> wash x4 -> "
            "100 uL TMB -> 15 min -> 50 uL stop -> read 450 nm\n")
    ops = [s.op for s in parse_protocol(text).instrument]
    assert "read" in ops and "wash" in ops
