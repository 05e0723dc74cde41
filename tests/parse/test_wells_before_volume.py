"""A verbless layout item that names the liquid, then its wells, then the volume per well
("standards: columns 1-2, 50 µL per well"): the wells before the volume are the step's, the
"per well" after it names none (plateflow/parse/read_implicit.py).  Our own items."""

from __future__ import annotations

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench


def _bench(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


def test_columns_before_a_volume_per_well() -> None:
    steps = _bench("1) standards: columns 1-2, 50 ul per well\n"
                   "2) samples: columns 3 to 5, 50 ul per well\n")
    assert [s["volume_ul"] for s in steps] == [50, 50]
    assert len(steps[0]["wells"]) == 16 and "H2" in steps[0]["wells"]
    assert len(steps[1]["wells"]) == 24 and "A3" in steps[1]["wells"]


def test_rows_and_a_well_block_before_the_volume() -> None:
    steps = _bench("- controls in rows G and H, 25 µl each well\n")
    assert steps[0]["volume_ul"] == 25
    assert set(steps[0]["wells"]) >= {"G1", "H12"} and len(steps[0]["wells"]) == 24
    steps = _bench("- lysate B2-D4, 40 uL/well\n")
    assert sorted(steps[0]["wells"]) == sorted(
        f"{r}{c}" for r in "BCD" for c in (2, 3, 4))


def test_wells_named_after_the_volume_still_win() -> None:
    steps = _bench("- buffer, 100 ul into column 12\n")
    assert steps[0]["wells"] == [f"{r}12" for r in "ABCDEFGH"]


def test_an_off_plate_heading_makes_its_lines_bench_work() -> None:
    text = ("Reagents:\n- Reagent A: 1 mg/mL ninhydrin in ethanol\n\n"
            "Off-plate:\n1. 5 uL plasma or calibrator + 0.5 mL reagent A + 1 mL reagent B, "
            "cap, mix\n2. Heating block 10 min (lids open)\n3. Cool on ice 5 min\n\n"
            "Plate:\n4. Pipette 150 uL of each tube into the plate\n5. Read A540\n")
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == ["dispense", "read"]
    assert protocol.instrument[0].volume_ul == 150
    assert any("Cool on ice" in m.text for m in protocol.manual)
