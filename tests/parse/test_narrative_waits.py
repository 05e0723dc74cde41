"""Waits told in narrative prose (issue 13, methods paragraphs): a wait in a phrase before the
main clause ("After 1 h incubation at 37 °C, ..."), a plate kept, held or allowed to stand in
the passive, "X before Y was added", a few µL added "to give a final concentration", an
incubator the plate is taken out of, and the stillness after a timed shake."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    ReadStep,
    ShakeStep,
    WashStep,
    _Step,
)
from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol

FIRST = "Assay\n\n1. Add 100 µL of sample to each well.\n2. "


def _steps(sentence: str) -> list[_Step]:
    return parse_protocol(FIRST + sentence).instrument[1:]  # after the first addition


def _summary(steps: list[_Step]) -> list[tuple]:
    out: list[tuple] = []
    for step in steps:
        if isinstance(step, WashStep):
            out.append(("wash", step.repeats))
        elif isinstance(step, DispenseStep):
            out.append(("dispense", step.volume_ul))
        elif isinstance(step, IncubateStep):
            out.append(("incubate", resolve(step.duration_s), resolve(step.temperature_c)))
        elif isinstance(step, ShakeStep):
            out.append(("shake", step.duration_s, step.speed_rpm))
        elif isinstance(step, ReadStep):
            out.append(("read",))
        else:
            out.append((step.op,))
    return out


@pytest.mark.parametrize("sentence, expected", [
    ("After 1 h incubation at 37 °C, wash the plate 3 times with 300 µL wash buffer.",
     [("incubate", 3600, 37), ("wash", 3)]),
    ("Following a 30 min incubation at room temperature, 100 µL TMB was added to each well.",
     [("incubate", 1800, 20), ("dispense", 100)]),
    ("After pre-treatment for 1 h at 37 °C, 5 µL of TNF was added to the wells.",
     [("incubate", 3600, 37), ("dispense", 5)]),
    ("Upon 2 h of stimulation at 37 °C, 50 µL of lysis buffer was added to each well.",
     [("incubate", 7200, 37), ("dispense", 50)]),
    ("After 15 min, add 50 µL of stop solution to each well.",
     [("incubate", 900, None), ("dispense", 50)]),
])
def test_a_fronted_wait_comes_first(sentence: str, expected: list[tuple]) -> None:
    assert _summary(_steps(sentence)) == expected


def test_a_fronted_wait_after_that_incubation_is_the_same_wait() -> None:
    steps = _steps("Incubate for 1 h at 37 °C. After the 1 h incubation, wash the plate 3 times.")
    assert _summary(steps) == [("incubate", 3600, 37), ("wash", 3)]
    longer = _steps("Incubate for 1 h. After a further 30 min incubation, wash the plate twice.")
    assert _summary(longer) == [("incubate", 3600, None), ("incubate", 1800, None), ("wash", 2)]


def test_a_fronted_action_is_no_wait() -> None:
    """"After adding the substrate" names an action: no incubation is made of it."""
    steps = _steps("After adding the conjugate, incubate for 30 min at room temperature.")
    assert _summary(steps) == [("incubate", 1800, 20)]


def test_a_preparation_sentence_is_listed_as_written() -> None:
    text = ("Reagent preparation\n\nAfter 30 minutes incubation, mix the standard by inversion."
            "\n\nAssay\n\n1. Add 100 µL of standard to each well.")
    manual = [m.text for m in parse_protocol(text).manual]
    assert "After 30 minutes incubation, mix the standard by inversion." in manual


@pytest.mark.parametrize("sentence, expected", [
    ("Plates were allowed to equilibrate to room temperature for 10 min.",
     [("incubate", 600, 20)]),
    ("The plates were taken out of the incubator and kept at RT for 15 min.",
     [("incubate", 900, 20)]),
    ("The plate was held for 10 min at 25 °C.", [("incubate", 600, 25)]),
    ("Plates were washed and held at room temperature for 20 min.",
     [("wash", 1), ("incubate", 1200, 20)]),
    ("Allow to cool for 5 min at room temperature.", [("incubate", 300, 20)]),
])
def test_a_plate_kept_in_the_passive_waits(sentence: str, expected: list[tuple]) -> None:
    assert _summary(_steps(sentence)) == expected


def test_a_liquid_allowed_to_warm_is_bench_work() -> None:
    assert _steps("Allow the TMB to warm up to room temperature.") == []


@pytest.mark.parametrize("sentence, expected", [
    ("The plate was left at room temperature for 5 min before 50 µL stop solution was added.",
     [("incubate", 300, 20), ("dispense", 50)]),
    ("Plates were left for a further 3 min at room temperature before luminescence was "
     "recorded.", [("incubate", 180, 20), ("read",)]),
    ("The plate was left for 10 min before the absorbance was measured at 450 nm.",
     [("incubate", 600, None), ("read",)]),
])
def test_before_puts_the_steps_in_order(sentence: str, expected: list[tuple]) -> None:
    assert _summary(_steps(sentence)) == expected


@pytest.mark.parametrize("sentence, volume", [
    ("5 µL of cytokine was added to give a final concentration of 10 ng/mL.", 5),
    ("Add 10 µL of drug to give a final concentration of 1 µM.", 10),
    ("Add 20 µL of inhibitor to a final concentration of 5 µM.", 20),
    ("Compounds were dissolved in DMSO, diluted 1:50 in medium, and 5 µL of each dilution was "
     "added to the cells.", 5),
])
def test_a_few_microlitres_to_a_final_concentration_go_into_the_wells(sentence: str,
                                                                     volume: int) -> None:
    assert _summary(_steps(sentence)) == [("dispense", volume)]


@pytest.mark.parametrize("sentence", [
    "Add 10 µL of stock to 990 µL of diluent to a final concentration of 10 ng/mL.",
    "Dilute the antibody in PBS to a final concentration of 1 µg/mL.",
    "Add 500 µL of the 10x stock to 4.5 mL buffer to give a final concentration of 1x.",
])
def test_making_a_reagent_to_a_final_concentration_is_bench_work(sentence: str) -> None:
    assert _steps(sentence) == []


@pytest.mark.parametrize("sentence, atmosphere", [
    ("Take the plate out of the CO2 incubator and leave it at RT for 30 min.", None),
    ("The plates were removed from the humidified incubator and kept at room temperature "
     "for 20 min.", None),
    ("Return the plate to the incubator for 48 h (37 °C, 5% CO2).", "incubator, 5% CO2"),
])
def test_an_incubator_the_plate_leaves_is_no_incubation_there(sentence: str,
                                                            atmosphere: str | None) -> None:
    waits = [s for s in _steps(sentence) if isinstance(s, IncubateStep)]
    assert len(waits) == 1 and waits[0].atmosphere == atmosphere


@pytest.mark.parametrize("sentence, rpm", [
    ("Plates were mixed on an orbital shaker at 400 rpm for 2 min and left for 3 min.", None),
    ("Shake at 500 rpm for 1 min, then let stand for 5 min.", None),
    ("Incubate for 1 h at room temperature on a shaker at 500 rpm.", 500),
])
def test_the_wait_after_a_timed_shake_stands_still(sentence: str, rpm: float | None) -> None:
    waits = [s for s in _steps(sentence) if isinstance(s, IncubateStep)]
    assert len(waits) == 1 and waits[0].shake_rpm == rpm


@pytest.mark.parametrize("sentence, expected", [
    ("The reaction was stopped after 15 min with 50 µL of 2 M H2SO4.",
     [("incubate", 900, None), ("dispense", 50)]),
    ("Stop the reaction after 20 minutes by adding 50 µL stop solution.",
     [("incubate", 1200, None), ("dispense", 50)]),
    ("Colour development was stopped after exactly 10 min using 100 µL 0.5 M sulfuric acid.",
     [("incubate", 600, None), ("dispense", 100)]),
    ("Incubate for 15 min. Stop the reaction after 15 min with 50 µL 1 M HCl.",
     [("incubate", 900, None), ("dispense", 50)]),
    ("Stop the reaction with 50 µL stop solution.", [("dispense", 50)]),
])
def test_a_stop_after_a_time_ends_that_wait(sentence: str, expected: list[tuple]) -> None:
    assert _summary(_steps(sentence)) == expected
