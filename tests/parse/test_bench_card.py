"""A bench card: aligned lines ("det Ab    100 µL ..." / "wash      3x PBST") are one step
each however long the line above; a step line above a "-----" rule is a step, not a heading;
"wash = 3x PBST, 300 µL" defines every wash; "ON 4C" is overnight at 4 °C."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep, ReadStep, WashStep
from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol

CARD = """\
TNF ELISA - bench card
wash = 3x PBST, 300 µL, tap dry
-----
coat      100 µL capture Ab 4 µg/mL in PBS, seal, ON 4C
wash      3x PBST
block     200 µL 1% BSA in PBS with 0.05% Tween-20, inc 1 h RT on shaker
wash      3x PBST
det Ab    100 µL biotin-anti-TNF 0.25 µg/mL in 1% BSA/PBS, inc 1 h RT on shaker
wash      4x PBST
TMB       100 µL, inc 15 min RT dark
stop      50 µL 1 M H2SO4
read      450 nm, ref 570 nm
-----
"""


def test_each_aligned_line_is_its_own_step() -> None:
    steps = parse_protocol(CARD).instrument
    assert [s.op for s in steps] == ["dispense", "incubate", "wash", "dispense", "incubate",
                                     "wash", "dispense", "incubate", "wash", "dispense",
                                     "incubate", "dispense", "read"]


def test_the_definition_gives_every_wash_its_volume_and_keeps_their_counts() -> None:
    washes = [s for s in parse_protocol(CARD).instrument if isinstance(s, WashStep)]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(3, 300), (3, 300), (4, 300)]


def test_a_step_above_a_rule_is_a_step() -> None:
    steps = parse_protocol(CARD).instrument
    assert isinstance(steps[-1], ReadStep) and steps[-1].wavelength_nm == 450


@pytest.mark.parametrize("line", ["coat 100 µL antigen, ON 4C", "coat 100 µL antigen, ON 4 °C",
                                  "coat 100 µL antigen; seal; ON at 4°C"])
def test_capital_on_before_a_temperature_is_overnight(line: str) -> None:
    steps = parse_protocol(f"card\n{line}\nwash 3x PBST\n").instrument
    wait = next(s for s in steps if isinstance(s, IncubateStep))
    assert resolve(wait.duration_s) is not None and resolve(wait.duration_s) >= 8 * 3600
    assert resolve(wait.temperature_c) == 4


@pytest.mark.parametrize("rule", ["-----", "=====", "~~~~~"])
def test_a_line_of_text_above_a_rule_still_heads_a_section(rule: str) -> None:
    """A title or section name above a rule stays a heading (no instruction with a number)."""
    text = f"Procedure\n{rule}\nAdd 100 µL sample to each well.\nRead at 450 nm.\n"
    assert [s.op for s in parse_protocol(text).instrument] == ["dispense", "read"]


@pytest.mark.parametrize("sentence, op", [
    ("Shake for 10 min on the orbital shaker at 300 rpm to dissolve the formazan.", "shake"),
    ("Shake the plate 15 min at 500 rpm to solubilize the crystals.", "shake"),
    ("Shake 5 min to mix the contents.", "shake"),
    ("Shake for 10 min on the plate shaker.", "incubate"),
])
def test_a_shake_to_dissolve_is_a_mix(sentence: str, op: str) -> None:
    steps = parse_protocol(f"MTT\n\n1. Add 100 µL DMSO to each well.\n2. {sentence}\n").instrument
    assert steps[-1].op == op
