"""Plates named by a letter after the noun ("plate D", "PLATE A") and the heading above.

"Plate S = sample plate, never read" beside "Plate R = the read plate": the steps under the
heading "PLATE S" work in plate S, the move "take 40 ul from plate S into plate R" makes it
the preparation plate (its work is manual), and the move is plate R's dispense of plate S's
contents ("take" with a volume moves liquid as "transfer" does).
"""

from __future__ import annotations

import pytest

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol
from plateflow.parse.plates import mentions


def _run(text: str) -> tuple[list[dict], list[str]]:
    protocol = parse_protocol(text)
    return to_bench(protocol)["instrument"], [m.text for m in protocol.manual]


@pytest.mark.parametrize(("prep", "assay"), [("S", "R"), ("D", "A"), ("B", "C")])
def test_a_lettered_source_plate_is_bench_work(prep: str, assay: str) -> None:
    text = (f"Two plates\n\nPLATE {prep}\n"
            f"1. 60 ul diluent in columns 2-6\n"
            f"2. 120 ul standard in column 1\n\n"
            f"PLATE {assay}\n"
            f"3. 50 ul substrate into every well\n"
            f"4. take 40 ul from plate {prep} columns 1-6 into plate {assay} columns 1-6\n"
            f"5. 30 min at 37 C\n"
            f"6. read absorbance 405 nm\n")
    steps, manual = _run(text)
    assert [s["op"] for s in steps] == ["dispense", "dispense", "incubate", "read"]
    assert steps[1]["volume_ul"] == 40.0 and f"plate {prep}" in steps[1]["reagent"]
    assert len(steps[1]["wells"]) == 48
    assert any("60 ul diluent" in m for m in manual)


@pytest.mark.parametrize(("text", "key"), [
    ("move 50 ul into plate B", "label:b"),
    ("PLATE Q (never read)", "label:q"),
    ("the dilution plate D", "role:dilution"),
])
def test_a_letter_after_the_noun_names_the_plate(text: str, key: str) -> None:
    assert [m.key for m in mentions(text)] == [key]


@pytest.mark.parametrize("text", ["seal plate A1-A6 wells", "plate a sample", "plate A-H"])
def test_a_well_or_a_word_after_the_noun_is_no_plate_name(text: str) -> None:
    assert not any(m.key.startswith("label:") for m in mentions(text))
