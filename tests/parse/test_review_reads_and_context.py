"""Fluorescence reads without "nm", reader settings, a fronted context clause before ":",
and darkness stated anywhere in an incubation sentence (issue 13, a reviewer's classes 2, 3
and 5)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse import parse_protocol
from plateflow.parse.incubation import is_darkness_note
from plateflow.parse.quantities import find_wavelengths
from plateflow.parse.read_settings import read_settings

TITLE = "Cell assay\n\n"
BEFORE = "1. Add 20 µL of the dye to each well.\n"


def _read(line: str) -> ReadStep:
    steps = parse_protocol(TITLE + BEFORE + line + "\n").instrument
    reads = [s for s in steps if isinstance(s, ReadStep)]
    assert len(reads) == 1
    return reads[0]


@pytest.mark.parametrize("line, ex, em", [
    ("2. Read fluorescence ex 530 / em 585.", 530, 585),
    ("2. Measure the plate at Ex/Em 490/525.", 490, 525),
    ("2. Read the plate, excitation 540, emission 600.", 540, 600),
    ("2. Record the signal with excitation at 485 and emission at 535.", 485, 535),
    ("2. Read fluorescence (λex 355, λem 460).", 355, 460),
])
def test_unitless_excitation_and_emission_are_a_fluorescence_read(line, ex, em):
    read = _read(line)
    assert read.mode == "fluorescence"
    assert (read.excitation_nm, read.emission_nm) == (ex, em)


def test_bare_role_numbers_that_are_not_wavelengths_are_not_read_as_such():
    assert find_wavelengths("ex 20 µL") == []
    assert find_wavelengths("emission 590 s") == []
    assert [h.role for h in find_wavelengths("ex 560 / em 590")] == ["excitation", "emission"]


@pytest.mark.parametrize("line, settings", [
    ("2. Read fluorescence ex 560 / em 590, bottom read, focal height 7 mm.",
     ["focal height 7 mm"]),
    ("2. Read at Ex/Em 485/520 (top reading, well scan, settle time 50 ms).",
     ["well scan", "settle time 50 ms"]),
    ("2. Read HTRF, excitation 337 nm, emission 620 nm and 665 nm, delay 50 µs.",
     ["delay 50 µs"]),
    ("2. Read fluorescence at 485/520 nm with gain 80 and gain 100.", ["gain 80", "gain 100"]),
])
def test_reader_settings_no_field_holds_are_kept_as_a_warning_on_the_read(line, settings):
    read = _read(line)
    notes = [w for w in read.warnings if w.startswith("reader settings")]
    assert len(notes) == 1
    for setting in settings:
        assert setting in notes[0]


@pytest.mark.parametrize("line, held", [
    ("2. Read fluorescence ex 560 / em 590, bottom read, gain 60.",
     {"read_from": "bottom", "gain": 60}),
    ("2. Read at Ex/Em 485/520 (top reading, 25 flashes).", {"read_from": "top", "flashes": 25}),
    ("2. Read fluorescence at 485/520 nm from the bottom with gain: 80.",
     {"read_from": "bottom", "gain": 80}),
    ("2. Measure the fluorescence at excitation 490 nm, emission 520 nm, reading from below "
     "with a gain of 60.", {"read_from": "bottom", "gain": 60}),
    ("2. Read luminescence from the top with an integration time of 1 s.",
     {"read_from": "top", "integration_s": 1.0}),
    ("2. Record luminescence (0.5 s integration per well, optimal gain).",
     {"integration_s": 0.5, "gain": "auto"}),
    ("2. Read fluorescence (Ex 360/40, Em 450/40, Gain 55, 400 µs integration).",
     {"gain": 55, "integration_s": 0.0004}),
])
def test_reader_settings_a_read_holds_are_its_fields(line, held):
    """"Read fluorescence from the bottom ..., gain 80": the side, the gain, the flashes and
    the integration time are the read's own fields (the bottom read was dropped without a
    word, the gain only a warning), shown in the step's line, never a warning."""
    read = _read(line)
    assert {name: getattr(read, name) for name in held} == held
    assert not any(w.startswith("reader settings") for w in read.warnings)
    for name in ("read_from", "gain", "flashes", "integration_s"):
        if name not in held:
            assert getattr(read, name) is None


@pytest.mark.parametrize("line", [
    "2. Aspirate the medium from the bottom of the wells and read fluorescence at 485/520 nm.",
    "2. Read fluorescence at 485/520 nm with a gain of 80%.",
    "2. Read luminescence with an integration time of 1000.",
])
def test_a_setting_not_held_as_written_is_no_field(line):
    """"from the bottom of the wells" is where a tip aspirates; a gain in % and an
    integration time without its unit are no value a field can hold as written."""
    read = _read(line)
    assert (read.read_from, read.gain, read.integration_s) == (None, None, None)


def test_a_read_without_settings_has_no_settings_warning():
    assert read_settings("Read absorbance at 450 nm.") == []
    assert not any(w.startswith("reader settings") for w in _read("2. Read at 450 nm.").warnings)


@pytest.mark.parametrize("text", [
    "We normally do this in a clear 96-well plate on the bench: pipette 10 µL of each "
    "standard and sample into the wells, then add 200 µL of the working reagent to every well.",
    "Everything here happens at room temperature in a flat-bottom plate: add 10 µL of each "
    "standard and sample to the wells, then add 200 µL of the working reagent to each well.",
    "Our lab runs this in a half-area plate: dispense 10 µL of each standard and sample into "
    "the wells, then add 200 µL of working reagent to all wells.",
])
def test_a_fronted_context_clause_does_not_make_the_instruction_a_note(text):
    protocol = parse_protocol(TITLE + text + " Read at 562 nm.\n")
    dispenses = [s for s in protocol.instrument if isinstance(s, DispenseStep)]
    assert len(dispenses) == 2
    assert dispenses[0].from_layout and dispenses[0].volume_ul == 10
    assert "working reagent" in dispenses[1].reagent and dispenses[1].volume_ul == 200
    assert not any("pipette 10" in m.text or "add 10" in m.text for m in protocol.manual)


def test_an_instruction_before_a_colon_stays_preparation():
    protocol = parse_protocol(TITLE + "Prepare the wash buffer: dilute 50 mL of the 20X "
                              "concentrate in 950 mL water.\nAdd 100 µL of each sample to the "
                              "wells.\n")
    assert any("wash buffer" in m.text for m in protocol.manual)


@pytest.mark.parametrize("line", [
    "2. Incubate 15 min at room temperature, protect from light.",
    "2. Leave 30 min at 37 °C, keep dark.",
    "2. Incubate 20 min at RT, foil-wrapped.",
    "- 37 °C 2 h, shield from light",
    "2. 45 min at room temperature and keep the plate wrapped in foil.",
])
def test_darkness_anywhere_in_an_incubation_sentence_sets_dark(line):
    protocol = parse_protocol(TITLE + BEFORE + line + "\n")
    waits = [s for s in protocol.instrument if isinstance(s, IncubateStep)]
    assert len(waits) == 1 and waits[0].dark
    assert not any(is_darkness_note(m.text) for m in protocol.manual)


def test_an_incubation_that_says_no_darkness_is_needed_is_not_dark():
    protocol = parse_protocol(TITLE + BEFORE + "2. Incubate 10 min at RT; no need to keep it "
                              "in the dark.\n")
    waits = [s for s in protocol.instrument if isinstance(s, IncubateStep)]
    assert waits and not waits[0].dark


def test_darkness_notes_are_only_about_light():
    assert is_darkness_note("protect from light")
    assert is_darkness_note("keep the plate dark")
    assert not is_darkness_note("dilute the substrate and keep dark")
