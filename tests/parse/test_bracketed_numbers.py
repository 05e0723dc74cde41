"""Steps numbered in square brackets ("[01] ...", "[2] ...", as a liquid handler's method
summary prints them) are list items like "1." or "(1)"; a short bracketed title with no
instruction stays a section heading (plateflow/parse/lines.py, ``_LIST_MARK``)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol


def ops(text: str) -> list[str]:
    return [s.op for s in parse_protocol(text).instrument]


@pytest.mark.parametrize("text", [
    "Run order\n  [01] Add 50 uL of buffer to all wells.\n  [02] Incubate 30 min at 37 C.\n"
    "  [03] Read absorbance at 405 nm.\n",
    "[1] Dispense 25 µL of substrate into each well\n[2] Incubate 15 min at RT\n"
    "[3] Read at 450 nm\n",
    "Sequence:\n    [10] Pipette 100 uL of sample into the plate.\n"
    "    [11] Leave for 1 h at room temperature.\n    [12] Measure fluorescence.\n",
])
def test_bracket_numbered_lines_are_steps(text):
    assert ops(text) == ["dispense", "incubate", "read"]


def test_the_step_number_is_no_part_of_the_step():
    step = parse_protocol("[01] Add 40 uL of detection mix to all wells.\n"
                          "[02] Read luminescence.\n").instrument[0]
    assert step.volume_ul == 40 and "01" not in step.reagent


def test_a_bracketed_title_still_heads_its_section():
    text = ("[1] Reagent preparation\nDilute the conjugate 1:100 in buffer.\n"
            "[2] Assay procedure\nAdd 100 µL of conjugate to each well.\nRead at 450 nm.\n")
    found = parse_protocol(text)
    assert [s.op for s in found.instrument] == ["dispense", "read"]
    assert any("Dilute" in m.text for m in found.manual)
