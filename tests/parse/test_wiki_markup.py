"""A lab-wiki page: "== Heading ==" headings and "#" numbered items (MediaWiki markup), with
section names in the lab's own language. A "#" line that instructs with a quantity is a list
item, not a markdown heading (every step had become a heading and the page read as no steps)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

PAGE = """= Phosphatase test =

== {purpose} ==
Activity in cell lysates, normalised to protein later.

== {prep} ==
# Wash the cells twice with PBS in the culture dish.
# Warm the substrate to 37 °C.

== {procedure} ==
# Pipette 20 µL of each standard into columns 1-2.
# Add 80 µL substrate to all used wells (columns 1-3).
# Incubate 30 min at 37 °C.
# Stop the reaction with 50 µL 3 M NaOH per well.
# Read absorbance at 405 nm.
"""


@pytest.mark.parametrize(("purpose", "prep", "procedure"), [
    ("Purpose", "Preparation", "Procedure"),
    ("Zweck", "Vorbereitung", "Durchführung"),
    ("Principe", "Préparation", "Mode opératoire"),
])
def test_a_wiki_page_reads_its_numbered_items(purpose, prep, procedure):
    protocol = parse_protocol(PAGE.format(purpose=purpose, prep=prep, procedure=procedure))
    assert [s.op for s in protocol.instrument] == [
        "dispense", "dispense", "incubate", "dispense", "read"]
    assert sorted(protocol.instrument[0].target) == sorted(
        f"{r}{c}" for r in "ABCDEFGH" for c in (1, 2))
    assert any("Warm the substrate" in m.text for m in protocol.manual)


@pytest.mark.parametrize("heading", ["# Procedure", "## Plate setup (day 2)",
                                     "### Add the samples"])
def test_a_markdown_heading_stays_a_heading(heading):
    """A heading names (no quantity): it stays a heading, and adds no step of its own."""
    text = f"{heading}\n\n1. Add 100 µL of sample to each well.\n2. Read at 450 nm.\n"
    assert [s.op for s in parse_protocol(text).instrument] == ["dispense", "read"]
