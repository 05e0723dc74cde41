"""Verbless notebook shorthand for plate steps: a liquid and a volume per well (and a time) is the
addition and incubation it notes, wherever it stands - also on a text's first line, which is no
title then (plateflow/parse/read_implicit.py, section_headings.is_step_shorthand)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.section_headings import is_step_shorthand

BEFORE = "Add 100 µL of sample to each well.\nIncubate 1 h.\nWash 3 times.\n"


def plate_steps(text: str) -> list[tuple]:
    out = []
    for step in parse_protocol(text).instrument:
        if step.op == "dispense":
            out.append(("dispense", step.reagent, step.volume_ul))
        elif step.op == "incubate":
            out.append(("incubate", step.duration_s))
        else:
            out.append((step.op,))
    return out


@pytest.mark.parametrize("line, liquid, volume, seconds", [
    ("Sera on: 50 uL per well, 1 h RT", "Sera", 50, 3600),
    ("2nd Ab 1:5000, 100 ul, 1h", "2nd Ab", 100, 3600),
    ("TMB 100ul/well 15 min dark", "TMB", 100, 900),
    ("Anti-IgG-HRP 1/4000 (100 µL per well) 1 h", "Anti-IgG-HRP", 100, 3600),
    ("Detection Ab (1:1000) – 100 µL/well – 1 h RT", "Detection Ab", 100, 3600),
    ("streptavidin-HRP: 100 µl each well, 20 min", "streptavidin-HRP", 100, 1200),
    ("Conjugate (100 µl/well), 30 min RT", "Conjugate", 100, 1800),
])
def test_a_shorthand_line_is_an_addition_and_an_incubation(line, liquid, volume, seconds):
    found = plate_steps(BEFORE + line + "\nRead at 450 nm.\n")[3:-1]
    assert len(found) == 2, found
    assert found[0][0] == "dispense" and found[0][1].startswith(liquid) and found[0][2] == volume
    assert found[1] == ("incubate", seconds)


@pytest.mark.parametrize("text, first", [
    ("Sera on: 50 uL per well, 1 h RT\nwash x3\nConjugate 100 ul/well, 1h\n", "Sera"),
    ("Diluted sera 100 µl into each well, 1 h 37 °C\nwash 3 times\nTMB 100 µl/well 15 min\n",
     "Diluted sera"),
    ("Plate coated with antigen 100 uL/well o/n 4C.\nBlocking buffer 200 uL per well, 1 hr RT.\n",
     "antigen"),
])
def test_a_shorthand_first_line_is_a_step_not_the_title(text, first):
    protocol = parse_protocol(text)
    assert protocol.kit_title == ""
    assert protocol.instrument[0].op == "dispense"
    assert protocol.instrument[0].reagent.startswith(first)


@pytest.mark.parametrize("line, liquid", [
    ("Goat anti-mouse IgG-HRP added, 100 µL per well", "Goat anti-mouse IgG-HRP"),
    ("100 µl sera added per well", "sera"),
    ("coated plate with 100 µl antigen per well", "antigen"),
    ("Wells loaded with 50 µL standard per well", "standard"),
])
def test_the_participle_of_the_addition_is_no_part_of_the_liquid(line, liquid):
    found = plate_steps(BEFORE + line + "\nRead at 450 nm.\n")[3]
    assert found[0] == "dispense" and found[1].split(" (")[0] == liquid


@pytest.mark.parametrize("line, shorthand", [
    ("Sera on: 50 uL per well, 1 h RT", True),
    ("2nd Ab 1:5000, 100 ul, 1h", True),
    ("Human IL-6 ELISA Kit", False),
    ("Sandwich ELISA (96 tests)", False),
    ("Mouse IgG assay, 100 µL format", False),
])
def test_step_shorthand(line, shorthand):
    assert is_step_shorthand(line) is shorthand


@pytest.mark.parametrize("line, repeats, liquid", [
    ("washed 3x PBS-T", 3, "PBS-T"),
    ("rinse 4x TBST", 4, "TBST"),
    ("Wash the plate 2x PBS", 2, "PBS"),
])
def test_a_count_before_the_wash_liquid_is_the_count(line, repeats, liquid):
    washes = [s for s in parse_protocol("Add 100 µL of sample to each well.\nIncubate 1 h.\n"
                                        + line + "\nRead at 450 nm.\n").instrument
              if s.op == "wash"]
    assert [(w.repeats, w.reagent) for w in washes] == [(repeats, liquid)]


def test_a_strength_after_with_is_no_count():
    washes = [s for s in parse_protocol("Add 100 µL of sample to each well.\nIncubate 1 h.\n"
                                        "Wash with 1x PBS.\nRead at 450 nm.\n").instrument
              if s.op == "wash"]
    assert [w.repeats for w in washes] == [1]
