"""Wells a run fills outside the layout, which a later "all wells" step passes by, are named.

"All wells" is the layout's used wells: controls the text fills by name (columns 11-12) but the
layout leaves out get no stop solution, and the run looked complete (review22 F4).  A
warning (NEEDS REVIEW) names them; an evaporation barrier in the outer ring, which plate-wide
steps rightly skip, is no such well.
"""

from __future__ import annotations

from pathlib import Path

from plateflow.loop import translate
from plateflow.model.layout_io import read_layout


def _layout(tmp_path: Path, columns: range) -> Path:
    rows = ["well,role,level,concentration,sample,replicate"]
    rows += [f"{r}{c},sample,,,S{c},1" for c in columns for r in "BCDEFG"]
    path = tmp_path / "layout.csv"
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


def _outside(tmp_path: Path, first: str, columns: range, platform: str = "bioforge") -> list:
    text = (f"1. {first}\n2. Add 50 µL of each sample to its wells.\n"
            "3. Add 50 µL of substrate to wells B2-G11.\n4. Incubate 15 min.\n"
            "5. Add 50 µL of stop solution to all wells.\n6. Read at 450 nm.\n")
    record = translate(text, read_layout(_layout(tmp_path, columns)), platform)
    return [f for a in record.attempts for f in a.verdict.findings
            if f.check == "layout.outside"]


def test_controls_filled_by_name_outside_the_layout_are_named(tmp_path: Path):
    found = _outside(tmp_path, "Add 50 µL of assay buffer to wells B10-G11.", range(2, 10))
    assert len(found) == 1 and found[0].severity == "warning"
    assert "B10-G10, B11-G11" in found[0].message and "step [5]" in found[0].message


def test_an_evaporation_barrier_outside_the_layout_is_no_such_well(tmp_path: Path):
    found = _outside(tmp_path, "Fill the outer wells with 200 µL of PBS to limit evaporation.",
                     range(2, 12))
    assert found == []


def test_a_layout_that_holds_every_filled_well_gives_nothing(tmp_path: Path):
    assert _outside(tmp_path, "Add 50 µL of assay buffer to wells B10-G11.", range(2, 12)) == []


def test_wells_a_multichannel_wash_fills_and_empties_are_no_such_wells(tmp_path: Path):
    # The layout holds rows B-G; an 8-channel wash on the OT-2 takes whole columns, so rows A
    # and H are filled and emptied every cycle: dry when the stop solution comes, owed nothing.
    found = _outside(tmp_path, "Wash the plate 3 times with 300 µL of wash buffer.",
                     range(2, 12), "opentrons-ot2")
    assert found == []
    # The same wells, left holding buffer, are named on the same platform.
    found = _outside(tmp_path, "Add 50 µL of assay buffer to wells A2-A11.", range(2, 12),
                     "opentrons-ot2")
    assert len(found) == 1 and "A2-A11" in found[0].message
