"""Two liquids with their volumes and one destination, as the first plate step: "Add 50 µL
of sample and 50 µL of conjugate to each well" is two dispenses into the wells (the first
liquid's clause has no destination of its own; the sentence's is shared), not bench work."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol, to_bench


@pytest.mark.parametrize("sentence, liquids", [
    ("Add 50 µL of sample and 50 µL of conjugate to each well.", ["sample", "conjugate"]),
    ("Pipette 20 µL of standard and 80 µL of diluent into the wells of row A.",
     ["standard", "diluent"]),
    ("Dispense 10 µL of each sample and 90 µL of assay buffer into the plate.",
     ["sample", "assay buffer"]),
])
def test_a_shared_destination_in_the_wells(sentence: str, liquids: list[str]) -> None:
    ops = to_bench(parse_protocol(f"Procedure\n1. {sentence}\n2. Read at 450 nm.\n"))
    dispenses = [s for s in ops["instrument"] if s["op"] == "dispense"]
    assert len(dispenses) == 2
    assert all(want in got["reagent"] for want, got in zip(liquids, dispenses, strict=True))


def test_a_shared_destination_in_tubes_stays_bench_work() -> None:
    text = ("Procedure\n1. Add 400 µL of lysis buffer and 200 µL of ethanol to each sample "
            "tube.\n2. Add 100 µL of the lysate to each well.\n3. Read at 450 nm.\n")
    ops = to_bench(parse_protocol(text))["instrument"]
    assert [s["op"] for s in ops] == ["dispense", "read"] and ops[0]["volume_ul"] == 100.0


@pytest.mark.parametrize("phrase, name", [
    ("serum with 60 µL of the tracer", "serum with the tracer"),
    ("sample with 180 µL of reagent", "sample with reagent"),
    ("standard or 50 µL of blank", "standard or blank"),
])
def test_a_volume_inside_a_name_takes_its_of_along(phrase: str, name: str) -> None:
    from plateflow.parse.reagents import clean_phrase
    assert clean_phrase(phrase) == name
