"""Every quantity form of issue 3, read from clauses written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.quantities import Range, resolve, room_temperature
from plateflow.parse.quantities import (
    OVERNIGHT,
    find_durations,
    find_repeats,
    find_speeds,
    find_temperatures,
    find_volumes,
    find_wavelengths,
    overnight_or_hours,
)


def one(hits):
    assert len(hits) == 1, hits
    return hits[0]


# --- volumes -----------------------------------------------------------------------------

@pytest.mark.parametrize("text, microlitres", [
    ("add 100 µL of buffer", 100), ("add 100 µl of buffer", 100), ("add 100 μl of buffer", 100),
    ("add 100 ul of buffer", 100), ("add 100 uL of buffer", 100), ("add 100uL of buffer", 100),
    ("add 0.5 mL of buffer", 500), ("add 2 ml of buffer", 2000), ("fill a 1 L bottle", 1e6),
    ("add 1,5 ml", 1500), ("add 50 microlitres of serum", 50), ("add 25 microliters", 25),
])
def test_volume_units(text, microlitres):
    assert one(find_volumes(text)).value == pytest.approx(microlitres)


@pytest.mark.parametrize("text", ["100 µl/well of conjugate", "100 µL per well",
                                  "100 ul / well", "100 µl each well", "100 µl a well"])
def test_volume_per_well_is_marked(text):
    assert one(find_volumes(text)).per == "well"


def test_volume_per_plate_or_per_ml_is_not_a_well_volume():
    assert one(find_volumes("10 ml/96 well plate")).per == "other"
    assert one(find_volumes("11 µl of H2O2 per 11 ml of substrate")[:1]).per == "other"


def test_concentrations_are_not_volumes():
    assert find_volumes("dilute to 0.5 – 8 µg/ml in buffer") == []
    assert find_volumes("12 EU/ml endotoxin") == []


def test_volume_range_alternatives_and_hedges():
    assert one(find_volumes("100-200 µL")).value == Range(min=100, max=200)
    hit = one(find_volumes("5 or 25 µL of each standard"))
    assert hit.value == 5 and hit.alternatives == [5, 25]
    assert one(find_volumes("~50 µL")).value == Range(min=37.5, max=75, nominal=50)
    assert one(find_volumes("at least 300 µl per well")).value == Range(min=300, max=600)


# --- durations ---------------------------------------------------------------------------

@pytest.mark.parametrize("text, seconds", [
    ("for 30 s", 30), ("for 30 sec", 30), ("for 30 seconds", 30), ("20 min", 1200),
    ("20 minutes", 1200), ("20 mins", 1200), ("2 h", 7200), ("2 hr", 7200), ("2 hrs", 7200),
    ("2 hours", 7200), ("1hour", 3600), ("one minute", 60), ("two hours", 7200),
    ("1/2 hour", 1800), ("half an hour", 1800), ("1.5 h", 5400), ("1 h 30 min", 5400),
    ("an hour and a half", 5400), ("after 15' add", None), ("15' at 37 °C", 900),
    ("10 secondes", 10), ("5 minuts", 300),
])
def test_duration_forms(text, seconds):
    hits = find_durations(text)
    if seconds is None:
        assert hits == []
    else:
        assert one(hits).value == pytest.approx(seconds)


def test_duration_ranges_and_hedges_follow_the_benchmark_conventions():
    assert one(find_durations("1-2 hours")).value == Range(min=3600, max=7200)
    assert one(find_durations("1 to 2 h")).value == Range(min=3600, max=7200)
    assert one(find_durations("5~20 minutes")).value == Range(min=300, max=1200)
    assert one(find_durations("approximately 5~20 minutes")).value == Range(min=300, max=1200)
    assert one(find_durations("at least 2 hours")).value == Range(min=7200, max=14400)
    assert one(find_durations("≥ 1 hour")).value == Range(min=3600, max=7200)
    assert one(find_durations("2 h or longer")).value == Range(min=7200, max=14400)
    hedged = Range(min=900, max=1800, nominal=1200)
    for text in ("~20 min", "about 20 minutes", "approximately 20 min", "approx. 20 min",
                 "around 20 min", "ca. 20 min"):
        assert one(find_durations(text)).value == hedged, text
    assert one(find_durations("20 minutes")).value == 1200


def test_overnight_and_explicit_hours():
    assert one(find_durations("incubate overnight at 4 °C")).value == OVERNIGHT
    assert one(find_durations("O/N at 4C")).value == OVERNIGHT
    assert one(find_durations("coat (50 ul/well) ON at 4 deg C")).value == OVERNIGHT
    assert Range(min=28800, max=86400, label="overnight") == OVERNIGHT
    hits = find_durations("overnight (16-18 hrs) at room temperature")
    assert overnight_or_hours(hits).value == Range(min=57600, max=64800)


def test_deadlines_are_not_durations():
    assert find_durations("read within 30 minutes") == []
    assert find_durations("thaw 30 min before use") == []


# --- temperatures ------------------------------------------------------------------------

@pytest.mark.parametrize("text, celsius", [
    ("at 37 °C", 37), ("at 37°C", 37), ("at 4'C", 4), ("at 4ºC", 4), ("at 37 degrees", 37),
    ("at 37 deg C", 37), ("at 37 degrees Celsius", 37), ("at 37C", 37), ("at -20 °C", -20),
    ("at 98.6 °F", 37), ("at twenty-two degrees Celsius", 22),
])
def test_temperature_forms(text, celsius):
    assert one(find_temperatures(text)).value == pytest.approx(celsius)


def test_bare_number_after_at_only_in_incubation_clauses():
    assert find_temperatures("incubate at 37 for 1 h") == []
    assert one(find_temperatures("incubate at 37 for 1 h", bare_at=True)).value == 37
    assert find_temperatures("at 50ul/well", bare_at=True) == []


@pytest.mark.parametrize("text", ["at RT", "at room temperature", "at room temp",
                                  "at ambient temperature", "1 h rt", "at R.T."])
def test_room_temperature_is_the_papers_range(text):
    value = one(find_temperatures(text)).value
    assert value == room_temperature() and resolve(value) == 20.0


def test_temperature_ranges():
    # 2-8 °C keeps its bounds and gets the refrigerator set point (4 °C) as the robot's value
    assert one(find_temperatures("store at 2-8 °C")).value == Range(min=2, max=8, nominal=4)
    assert one(find_temperatures("2~8°C")).value == Range(min=2, max=8, nominal=4)
    assert one(find_temperatures("overnight at 2-8oC")).value == Range(min=2, max=8, nominal=4)
    # other written ranges get their midpoint
    assert one(find_temperatures("at 30-37 °C")).value == Range(min=30, max=37, nominal=33.5)
    assert resolve(one(find_temperatures("at 2-8 °C")).value) == 4
    rt = one(find_temperatures("at room temperature (20-25 °C)")).value
    assert rt == Range(min=20, max=25, nominal=20, label="room temperature")


# --- repeats -----------------------------------------------------------------------------

@pytest.mark.parametrize("text, count", [
    ("wash x4 with PBS", 4), ("wash 4x with PBS", 4), ("wash 4× with PBS", 4),
    ("wash ×4", 4), ("rinse 2Xs with TBST", 2), ("wash 4 times", 4), ("wash four times", 4),
    ("wash twice", 2), ("wash once", 1), ("wash x3 PBST 200ul", 3),
    ("wash 3 x 5 min with PBS", 3),
])
def test_repeat_forms(text, count):
    assert one(find_repeats(text)).value == count


def test_concentration_factors_are_not_repeats():
    assert find_repeats("with 1X Wash Buffer") == []
    assert find_repeats("dilute 10x Wash Buffer concentrate") == []
    assert find_repeats("centrifuge at 5,000xg") == []


def test_total_more_and_unrolled_repeats():
    by_role = {h.role: h.value for h in
               find_repeats("repeat three more times for a total of four washes")}
    assert by_role == {"more": 3, "total": 4}
    hit = one(find_repeats("Wash with PBS/Tween (2/3)."))
    assert (hit.role, hit.value, hit.extra) == ("unrolled", 3, 2)
    assert one(find_repeats("wash 3 to 5 times")).value == Range(min=3, max=5)


# --- speeds ------------------------------------------------------------------------------

def test_shaking_speeds():
    assert one(find_speeds("shake at 500 rpm")).value == 500
    assert one(find_speeds("(400~500 rpm)")).value == Range(min=400, max=500)
    assert one(find_speeds("700-900 RPM")).value == Range(min=700, max=900)
    assert find_speeds("centrifuge at 1000 x g") == []


# --- wavelengths -------------------------------------------------------------------------

def roles(text):
    return [(h.value, h.role or "primary") for h in find_wavelengths(text)]


def test_wavelength_forms():
    assert roles("read at 450 nm") == [(450, "primary")]
    assert roles("read at 450nm") == [(450, "primary")]
    assert roles("Read A410 in the reader") == [(410, "primary")]
    assert roles("measure OD450") == [(450, "primary")]
    assert roles("1 nM peptide") == []


def test_reference_wavelengths():
    assert roles("450 nm, correction at 570 nm") == [(450, "primary"), (570, "reference")]
    assert roles("450 nm (620 nm correction)") == [(450, "primary"), (620, "reference")]
    assert roles("dual read 450nm with blank at 650nm") == [(450, "primary"),
                                                           (650, "reference")]
    assert roles("read A450, ref 630") == [(450, "primary"), (630, "reference")]
    assert roles("read at 450 and 590 nm") == [(450, "primary"), (590, "primary")]


def test_fluorescence_excitation_and_emission():
    assert roles("Ex/Em 485/535 nm") == [(485, "excitation"), (535, "emission")]
    assert roles("excitation 380 nm, emission 460 nm") == [(380, "excitation"),
                                                         (460, "emission")]


def test_resolve_rule_is_nominal_then_minimum():
    assert resolve(Range(min=900, max=1800, nominal=1200)) == 1200
    assert resolve(Range(min=3600, max=7200)) == 3600
    assert resolve(OVERNIGHT) == 28800
    assert resolve(room_temperature()) == 20


@pytest.mark.parametrize("text", [
    "- wash buf 1x from 20x",
    "Dilute 10X PBS to 1X.",
    "Dilute the 25x concentrate to 1x in water.",
])
def test_a_strength_after_from_or_to_is_no_repeat_count(text: str) -> None:
    assert find_repeats(text) == []


@pytest.mark.parametrize("text", ["wash 3x with PBS-T", "Wash the plate 3x.", "wash x4, 300 ul"])
def test_a_wash_count_stays_a_count(text: str) -> None:
    assert [r.value for r in find_repeats(text)] in ([3.0], [4.0])
