"""A text that says the wells must not dry is held to the plan's empty-well time.

After a wash, a robot that gives 40 samples one tube at a time leaves the last washed well
empty for minutes.  "Do not let the wells dry" (no number) is then a warning past five
minutes; a stated limit ("do not leave the wells dry for more than 2 min") is an error.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.loop import translate
from plateflow.model.layout_io import read_layout


def _layout(tmp_path: Path) -> Path:
    wells = [f"{r}{c}" for c in range(1, 6) for r in "ABCDEFGH"]
    rows = ["well,role,level,concentration,sample,replicate"]
    rows += [f"{w},sample,,,S{i},1" for i, w in enumerate(wells)]
    path = tmp_path / "layout.csv"
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


def _findings(tmp_path: Path, note: str) -> list:
    text = ("1. Wash the plate 3 times with 300 µL wash buffer. " + note + "\n"
            "2. Add 100 µL of each sample to its well.\n3. Incubate 1 h at 37 °C.\n"
            "4. Read at 450 nm.\n")
    record = translate(text, read_layout(_layout(tmp_path)))
    return [f for a in record.attempts for f in a.verdict.findings
            if f.check == "plate.wells_dry"]


@pytest.mark.parametrize("note", [
    "Do not let the wells dry out.",
    "Never allow the wells to dry.",
    "Proceed without letting the plate dry.",
])
def test_do_not_let_dry_warns_past_five_minutes(tmp_path: Path, note):
    found = _findings(tmp_path, note)
    assert len(found) == 1 and found[0].severity == "warning"
    assert "stands empty" in found[0].message and found[0].location.wells


def test_a_stated_limit_that_the_plan_exceeds_is_an_error(tmp_path: Path):
    found = _findings(tmp_path, "Don't leave the wells dry for more than 2 min.")
    assert len(found) == 1 and found[0].severity == "error"


@pytest.mark.parametrize("note", ["", "Tap the plate dry on paper towels."])
def test_no_instruction_no_finding(tmp_path: Path, note):
    assert _findings(tmp_path, note) == []
