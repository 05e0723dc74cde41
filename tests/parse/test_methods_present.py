"""Methods prose in either tense: a passive with a hyphenated prefix ("is pre-incubated"), a
well's total volume beside an addition ("giving a final volume of 200 µL"), a second clause
that starts the reaction by adding a liquid, a wait phrase that no comma closes ("After 10 min
at 25 °C the absorbance is read") and further additions after "followed by"."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.well_totals import without_well_total

_START = "Add 50 µL of sample to each well of the plate. "


def _steps(text: str) -> list[dict]:
    return to_bench(parse_protocol(_START + text))["instrument"][1:]


@pytest.mark.parametrize("text", [
    "The plate is then pre-incubated for 15 min at 30 °C.",
    "The plates were pre-incubated for 15 minutes at 30 °C before the read.",
    "Next the microplate is gently pre-incubated at 30 °C for 15 min.",
])
def test_a_prefixed_passive_is_an_incubation(text: str) -> None:
    steps = _steps(text)
    assert [(s["op"], s["duration_s"], s["temperature_c"]) for s in steps] == [
        ("incubate", 900, 30)]


@pytest.mark.parametrize("text", [
    "Then 25 µL of substrate is added, giving a final volume of 150 µL.",
    "Substrate (25 µL) was added to a total volume of 150 µL per well.",
    "Add 25 µL of substrate, bringing the mixture to a final volume of 150 µL.",
])
def test_a_well_sized_total_leaves_the_addition_on_the_plate(text: str) -> None:
    steps = _steps(text)
    assert [(s["op"], s["volume_ul"]) for s in steps] == [("dispense", 25)]
    assert "substrate" in steps[0]["reagent"].lower()


def test_a_total_larger_than_a_well_is_still_preparation() -> None:
    assert without_well_total("dilute to a final volume of 10 mL") == \
        "dilute to a final volume of 10 mL"
    assert without_well_total("add 5 µL, giving a final volume of 500 µL") == \
        "add 5 µL, giving a final volume of 500 µL"
    assert without_well_total("add 5 µL, giving a final volume of 95 µL").strip() == "add 5 µL"


@pytest.mark.parametrize("text, first, second", [
    ("Probe (15 µL) is added, and the reaction is started by the addition of 30 µL of "
     "peroxide.", ("probe", 15), ("peroxide", 30)),
    ("20 µL of chromogen was added and the reaction was initiated by adding 30 µL of "
     "substrate.", ("chromogen", 20), ("substrate", 30)),
    ("The cofactor mix (40 µL) is dispensed; the assay is then started with 10 µL of "
     "luciferin.", ("cofactor", 40), ("luciferin", 10)),
])
def test_a_clause_that_starts_the_reaction_adds_its_liquid(
        text: str, first: tuple[str, int], second: tuple[str, int]) -> None:
    steps = _steps(text)
    assert [(s["op"], s["volume_ul"]) for s in steps] == [("dispense", first[1]),
                                                          ("dispense", second[1])]
    assert first[0] in steps[0]["reagent"].lower() and second[0] in steps[1]["reagent"].lower()


@pytest.mark.parametrize("text, wait, then", [
    ("After 10 min at 30 °C the fluorescence is read at 485/530 nm.", (600, 30), "read"),
    ("Following 2 h at 37 °C the plates were washed three times with PBS.", (7200, 37), "wash"),
    ("After 30 minutes in the dark add 50 µL of stop solution.", (1800, None), "dispense"),
])
def test_a_wait_phrase_without_a_comma_is_a_wait_first(
        text: str, wait: tuple[int, int | None], then: str) -> None:
    steps = _steps(text)
    assert [s["op"] for s in steps] == ["incubate", then]
    assert (steps[0]["duration_s"], steps[0].get("temperature_c")) == wait


def test_an_action_in_the_phrase_is_no_wait() -> None:
    steps = _steps("After adding the substrate for 5 min the plate is read at 450 nm.")
    assert [s["op"] for s in steps] == ["read"]


@pytest.mark.parametrize("text", [
    "Each well then receives 150 µL of buffer, followed by 2 µL of inhibitor and 20 µL of "
    "enzyme.",
    "Add 150 µL of buffer, followed by 2 µL of inhibitor and 20 µL of enzyme.",
    "Pipette 150 µL of buffer followed by 2 µL of inhibitor and then 20 µL of enzyme.",
])
def test_followed_by_a_volume_is_another_addition(text: str) -> None:
    steps = _steps(text)
    assert [(s["op"], s["volume_ul"]) for s in steps] == [
        ("dispense", 150), ("dispense", 2), ("dispense", 20)]
    assert ["buffer" in steps[0]["reagent"], "inhibitor" in steps[1]["reagent"],
            "enzyme" in steps[2]["reagent"]] == [True, True, True]
