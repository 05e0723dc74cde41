"""Blank and control wells that a reservoir step names get that liquid as their own.

A competitive kit fills its NSB and B0 wells with assay buffer by name ("50 µL of assay
buffer into the NSB wells (B1-B2) and the B0 wells (C1-C2)") and then says "50 µL of each
standard or sample into the appropriate wells": the layout's liquids go to the standard and
sample wells only.  Before, the NSB and B0 wells got a "control NSB" and "control B0" liquid
the text never defines on top (B0 at 200 µL where the standards hold 150, every %B/B0 off).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.loop import translate
from plateflow.model.layout_io import read_layout

_LAYOUT = ("well,role,level,concentration,sample,replicate\n"
           "B1,control,,,NSB,1\nB2,control,,,NSB,2\nC1,control,,,B0,1\nC2,control,,,B0,2\n"
           "D1,calibrant,1,100,,1\nD2,calibrant,1,100,,2\nE1,sample,,,S1,1\nE2,sample,,,S1,2\n")


@pytest.mark.parametrize("first", [
    "Pipette 50 µL of assay buffer into wells B1-C2.",
    "Add 50 µL of assay buffer to the NSB and B0 wells.",
    "Dispense 50 µl assay buffer into the control wells.",
])
def test_named_controls_keep_their_buffer_and_get_no_layout_liquid(tmp_path: Path, first):
    path = tmp_path / "layout.csv"
    path.write_text(_LAYOUT, encoding="utf-8")
    text = (f"Competitive assay\n\n1. {first}\n"
            "2. Pipette 50 µL of each standard or sample into the appropriate wells.\n"
            "3. Add 50 µL of conjugate to every well except the NSB wells.\n"
            "4. Incubate 1 h at room temperature.\n5. Wash 3 times with 300 µL wash buffer.\n"
            "6. Add 100 µL TMB to each well.\n7. Incubate 15 min.\n"
            "8. Add 50 µL stop solution to each well.\n9. Read at 450 nm.\n")
    record = translate(text, read_layout(path))
    assert record.passed, [f.message for a in record.attempts for f in a.verdict.findings]
    wells = record.attempts[-1].simulation.wells
    for control in ("B1", "C1"):
        liquids = {e.liquid for e in wells[control].entries if e.kind == "add" and e.step == 1}
        assert not liquids  # step 2 (index 1) brings them nothing
    assert {e.liquid for e in wells["D1"].entries if e.step == 1} == {"calibrant 1"}
    assert {e.liquid for e in wells["E1"].entries if e.step == 1} == {"sample S1"}
