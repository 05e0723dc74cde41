"""A numbered section heading that names its vessel in brackets is still a heading.

"3  Plate procedure (clear flat-bottom 96-well plate)" after a numbered preparation section
opens the plate section: the digits of "96-well" are the vessel's format, no quantity of a
step.  Read as a list item of the section above, the whole procedure stayed preparation.
"""

from __future__ import annotations

import pytest

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol
from plateflow.parse.section_headings import is_section_heading


def _ops(text: str) -> list[str]:
    return [s["op"] for s in to_bench(parse_protocol(text))["instrument"]]


@pytest.mark.parametrize("heading", [
    "4  Assay procedure (black 384-well plate)",
    "2. Plate work (half-area 96-well microplate)",
    "5  Running the test (96 well strip plate):",
])
def test_a_numbered_heading_with_its_vessel_opens_the_plate_section(heading: str) -> None:
    text = ("Lipase screen, document LP-7\n\n"
            "1  Solutions\n"
            "1.1 Assay buffer: 50 mM Tris pH 8.0, 0.1% Triton X-100.\n"
            "1.2 Substrate stock 20 mM in DMSO.\n"
            f"{heading}\n"
            "4.1 Dispense 20 µL of enzyme into each well.\n"
            "4.2 Add 5 µL of substrate to every well.\n"
            "4.3 Incubate 30 min at 30 °C.\n"
            "4.4 Read fluorescence at ex 360 / em 460 nm.\n")
    assert _ops(text) == ["dispense", "dispense", "incubate", "read"]


@pytest.mark.parametrize("line", [
    "Blocking (200 µL per well)",
    "Incubation (37 °C)",
    "Detection (30 min)",
])
def test_a_bracket_with_a_quantity_keeps_the_line_a_step(line: str) -> None:
    assert not is_section_heading(line, "3.1 Add the buffer", True, "3")


def test_a_vessel_remark_alone_makes_no_heading_of_an_instruction() -> None:
    assert not is_section_heading("Wash the plate (96-well plate)", "3.1 Add", True, "3")
    assert is_section_heading("Plate procedure (96-well plate)", "3.1 Add X", True, "3")
