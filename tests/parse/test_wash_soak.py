"""Soak times of washes: in the wash sentence, or in a sentence of their own after it."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep, WashStep
from plateflow.model.render import step_text
from plateflow.parse import parse_protocol

BEFORE = "Add 100 µL of diluted serum to each well.\nIncubate for 1 hour.\n"
AFTER = "\nAdd 100 µL of HRP conjugate to each well."


def washes(text: str) -> list[WashStep]:
    protocol = parse_protocol(BEFORE + text + AFTER)
    return [s for s in protocol.instrument if isinstance(s, WashStep)]


@pytest.mark.parametrize("text, soak", [
    ("Wash 3 times with 300 µL wash buffer, soaking for 30 seconds each time.", 30),
    ("Wash wells five times with 250 µl TBS-T (soak 1 minute per wash).", 60),
    ("Wash three times with PBS, allowing a 20 s soak for each wash.", 20),
    ("Wash the plate 4x with 300 µL buffer. Let the wash buffer stand 1 min each time.", 60),
    ("Wash 4 times with 200 µl PBST; leave for 2 minutes between washes.", 120),
    ("Wash 3x with PBS. Allow the wash solution to sit for 45 seconds before aspirating.", 45),
    ("Rinse the wells 3 times with 300 µl PBS-T and let soak 20 sec per rinse.", 20),
])
def test_a_stated_soak_is_the_washes_soak(text, soak):
    found = washes(text)
    assert len(found) == 1
    assert found[0].soak_s == soak
    assert "soak" not in found[0].reagent.lower()  # no liquid named "buffer (soak 1 min)"


@pytest.mark.parametrize("text", [
    "Wash 3 times with 300 µL PBS.",
    "Wash twice with 200 µL TBST, do not soak.",
    "Wash 3 times with PBS. Leave the plate for 1 h at room temperature after the last wash.",
])
def test_no_soak_unless_the_text_states_one(text):
    assert [w.soak_s for w in washes(text)] == [None]


def test_a_wait_after_the_last_wash_stays_an_incubation():
    protocol = parse_protocol(BEFORE + "Wash 3 times with PBS. Leave the plate for 1 h at room "
                              "temperature after the last wash." + AFTER)
    kinds = [type(s).__name__ for s in protocol.instrument]
    assert kinds.count("IncubateStep") == 2
    assert isinstance(protocol.instrument[3], IncubateStep)


def test_a_soak_between_washes_is_no_incubation_of_empty_wells():
    protocol = parse_protocol(BEFORE + "Wash 4 times with 200 µl PBST; leave for 2 minutes "
                              "between washes." + AFTER)
    assert [type(s).__name__ for s in protocol.instrument] == [
        "DispenseStep", "IncubateStep", "WashStep", "DispenseStep"]


def test_the_soak_is_rendered_and_read_back():
    step = WashStep(repeats=3, volume_ul=300, reagent="PBST", soak_s=90)
    line = step_text(step)
    assert "soaking 1.5 min each cycle" in line or "soaking 90 s each cycle" in line
    assert [w.soak_s for w in washes(line)] == [90]


def test_a_wash_as_before_keeps_the_soak():
    found = washes("Wash 3 times with PBST, soaking 30 s each time.\nAdd 100 µL of biotin "
                   "antibody to each well.\nWash as before.")
    assert [w.soak_s for w in found] == [30, 30]


@pytest.mark.parametrize("text", [
    "Wash 3 times with 300 µL PBST. Let the wash buffer stand 1 min each time.",
    "Wash 4 times with 300 µL wash buffer; leave for 2 minutes between washes.",
])
def test_the_soak_time_is_used_by_the_wash_not_flagged_as_unused(text):
    from plateflow.validate.accounting import check_accounting

    source = BEFORE + text + AFTER
    findings, _ = check_accounting(source, parse_protocol(source))
    assert not [f for f in findings if f.check == "source.unused_quantity"]
