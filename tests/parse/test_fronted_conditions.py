"""A condition said before a verbless line's volume ("In the dark, 100 uL TMB per well, 15
min", "On ice, ...", "At 37 °C, ...") names no liquid: the liquid is what follows the volume,
and the condition holds for the line's wait (parse/fronted_places.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol


def steps(line: str) -> list:
    return parse_protocol(f"Assay\n\n1. Add 100 µL sample to each well.\n2. {line}\n"
                          "3. Read at 450 nm.\n").instrument[1:-1]


@pytest.mark.parametrize(("line", "liquid"), [
    ("In the dark, 100 uL TMB per well, 15 min.", "TMB"),
    ("At room temperature, 50 uL conjugate per well, 1 h.", "conjugate"),
    ("On ice, 20 uL lysis buffer per well.", "lysis buffer"),
    ("At 37 °C, 100 uL pre-warmed substrate per well, 30 min.", "pre-warmed substrate"),
])
def test_a_fronted_condition_names_no_liquid(line, liquid):
    assert steps(line)[0].op == "dispense" and steps(line)[0].reagent == liquid


def test_the_condition_holds_for_the_lines_wait():
    dark = steps("In the dark, 100 uL TMB per well, 15 min.")[1]
    warm = steps("At 37 °C, 100 uL pre-warmed substrate per well, 30 min.")[1]
    assert (dark.op, dark.duration_s, dark.dark) == ("incubate", 900.0, True)
    assert (warm.op, warm.temperature_c) == ("incubate", 37.0)


def test_a_liquid_before_the_volume_is_still_the_liquid():
    assert steps("Anti-mouse HRP, 100 uL per well, 1 h.")[0].reagent == "Anti-mouse HRP"


@pytest.mark.parametrize(("line", "temperature", "dark"), [
    ("At 37 °C, seal the plate and incubate 30 min.", 37.0, False),
    ("In the dark, add 100 µL TMB per well and incubate 15 min.", None, True),
    ("At 4 °C, cover the plate and leave it overnight.", 4.0, False),
])
def test_a_condition_before_clauses_holds_for_their_wait(line, temperature, dark):
    wait = [s for s in steps(line) if s.op == "incubate"][0]
    assert (wait.temperature_c, wait.dark) == (temperature, dark)
