"""A terse card's lines that each open with a quantity ("25 ul std per well, duplicates" /
"200 ul WR per well") are one step each, not one wrapped sentence; a line that wraps in the
middle ("... 100 µL of" / "50 µL ...") still joins."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench


def _dispenses(text: str) -> list[tuple[str, float]]:
    return [(s["reagent"], s["volume_ul"]) for s in to_bench(parse_protocol(text))["instrument"]
            if s["op"] == "dispense"]


@pytest.mark.parametrize("text, expected", [
    ("LDH card\n\nplate\n  50 ul supernatant per well, triplicates\n"
     "  50 ul reaction mix per well, no bubbles\n  30 min RT dark\n  50 ul stop per well\n",
     [("supernatant", 50), ("reaction mix", 50), ("stop", 50)]),
    ("resazurin, quick\n\n  100 µl cells/well, edge wells PBS\n  20 µl resazurin per well\n"
     "  3 h 37C\n  read 560/590\n", [("cells", 100), ("resazurin", 20)]),
    ("Bradford card\n\n  5 ul std or sample per well, duplicate\n"
     "  250 ul dye reagent per well, mix on shaker\n  10 min RT\n  A595\n",
     [("std or sample", 5), ("dye reagent", 250)]),
])
def test_each_quantity_line_is_a_step(text: str, expected: list[tuple[str, int]]) -> None:
    found = _dispenses(text)
    assert [v for _, v in found] == [v for _, v in expected]
    assert all(name in reagent for (reagent, _), (name, _) in zip(found, expected, strict=True))


def test_a_line_that_ends_mid_phrase_still_joins() -> None:
    text = ("Procedure\n\n1. To each well add 100 µL of\n   50 µg/mL streptavidin-HRP and "
            "incubate 30 min.\n")
    found = _dispenses(text)
    assert len(found) == 1 and found[0][1] == 100 and "streptavidin" in found[0][0]
