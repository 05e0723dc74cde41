"""A shaker speed stated once for the run holds for every shaken incubation that names none;
with no speed anywhere every shaken incubation warns (plateflow/parse/shaker_setting.py)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep
from plateflow.parse import parse_protocol

STEPS = ("Add 100 µL of sample to each well. Incubate 1 h at RT with shaking.\n"
         "Wash 3 times with PBS-T.\n"
         "Add 100 µL of conjugate to each well and incubate for 30 min on the shaker.\n"
         "Read at 450 nm.\n")


def incubations(text: str) -> list[IncubateStep]:
    return [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]


@pytest.mark.parametrize("setting, rpm", [
    ("All incubations are done on a plate shaker at 600 rpm.\n", 600),
    ("Note: shaking is always at 500 rpm on an orbital shaker.\n", 500),
    ("The plate shaker should be set to 700 rpm for all steps.\n", 700),
    ("Unless stated otherwise, agitation is at 450 rpm.\n", 450),
])
def test_a_plate_wide_speed_holds_for_the_shaken_incubations(setting, rpm):
    found = incubations(setting + STEPS)
    assert [s.shake_rpm for s in found] == [rpm, rpm]
    assert not any(w.startswith("shaking speed not stated") for s in found for w in s.warnings)


def test_an_incubation_without_shaking_stays_unshaken():
    found = incubations("All incubations are done on a plate shaker at 600 rpm.\n"
                        "Add 100 µL of sample to each well. Incubate overnight at 4 °C.\n"
                        "Read at 450 nm.\n")
    assert [s.shake_rpm for s in found] == [None]


def test_a_speed_of_its_own_wins_over_the_setting():
    found = incubations("All incubations are done on a plate shaker at 600 rpm.\n"
                        "Add 100 µL of sample to each well. Incubate 1 h shaking at 300 rpm.\n"
                        "Read at 450 nm.\n")
    assert [s.shake_rpm for s in found] == [300]


@pytest.mark.parametrize("setting", [
    "",  # no speed anywhere
    "Centrifuge the tubes at 10000 rpm for all samples.\n",  # a speed of other work
    "Shake the plate for 1 min at 800 rpm before the first incubation.\n",  # a step's own
])
def test_no_setting_keeps_the_warning(setting):
    found = incubations("Add 100 µL of sample to each well.\n" + setting + STEPS)
    assert [s.shake_rpm for s in found] == [None, None]
    assert all(any(w.startswith("shaking speed not stated") for w in s.warnings) for s in found)


@pytest.mark.parametrize("text", [
    "On an orbital shaker, incubate the plate 1 h, then add 50 µL of conjugate and incubate a "
    "further 30 min.",
    "Incubate 1 h, then add 50 µL of conjugate and incubate 30 min, both on a plate shaker.",
    "Incubate 1 h; add 50 µL of conjugate and incubate 30 min (each with agitation).",
])
def test_a_sentence_with_two_incubations_shakes_both_and_warns_for_both(text):
    found = incubations("Add 100 µL of sample to each well. " + text + "\nRead at 450 nm.\n")
    assert len(found) == 2
    assert all(any(w.startswith("shaking speed not stated") for w in s.warnings) for s in found)


def test_a_sentence_with_two_incubations_takes_its_speed():
    found = incubations("Add 100 µL of sample to each well. On a shaker at 500 rpm, incubate "
                        "1 h, then add 50 µL of conjugate and incubate 30 min.\nRead at 450 nm.")
    assert [s.shake_rpm for s in found] == [500, 500]
