"""Methods prose in the passive: a list of measured liquids combined in the wells, wells that
"received" liquids, a change "followed at" a wavelength, and bench work stated in the passive
("DTNB was dissolved in buffer") kept as MANUAL work instead of dropped."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

_TITLE = "Inhibition assay\n\n"


def _dispenses(text: str) -> list[tuple[str, float]]:
    return [(s.reagent, s.volume_ul) for s in parse_protocol(_TITLE + text).instrument
            if s.op == "dispense"]


@pytest.mark.parametrize("sentence, expected", [
    ("In each well, 140 µL of buffer A, 20 µL of test compound and 20 µL of the enzyme "
     "solution were combined.",
     [("buffer A", 140.0), ("test compound", 20.0), ("enzyme solution", 20.0)]),
    ("150 µl of assay buffer, 25 µl of inhibitor and 25 µl of kinase were mixed in each well "
     "of the plate.",
     [("assay buffer", 150.0), ("inhibitor", 25.0), ("kinase", 25.0)]),
    ("Into every well of a clear plate, 50 uL substrate and 50 uL of developer were combined.",
     [("substrate", 50.0), ("developer", 50.0)]),
    # a bracketed aside inside the list does not cut the list off from its wells
    ("In each well, 100 µL of medium, 10 µL of drug (or medium with 0.1 % DMSO for the vehicle "
     "wells, prepared the same morning) and 10 µL of cells were combined.",
     [("medium", 100.0), ("drug", 10.0), ("cells", 10.0)]),
])
def test_a_list_of_measured_liquids_combined_in_the_wells_is_one_addition_each(
        sentence, expected):
    assert _dispenses(sentence) == expected


def test_one_liquid_mixed_with_no_other_is_no_list():
    """ "X was mixed gently" names no second liquid: no addition is made up for it."""
    text = "Add 100 µL of sample to each well.\nIn each well, 50 µL of sample was mixed gently.\n"
    assert _dispenses(text) == [("sample", 100.0)]


@pytest.mark.parametrize("sentence, expected", [
    ("Each well received 140 uL buffer, 20 uL compound and 20 uL enzyme.",
     [("buffer", 140.0), ("compound", 20.0), ("enzyme", 20.0)]),
    ("All wells then received 100 uL of substrate.", [("substrate", 100.0)]),
    ("Every well got 50 µl TMB.", [("TMB", 50.0)]),
])
def test_wells_that_received_liquid_in_the_past_tense_get_it(sentence, expected):
    assert _dispenses("Add 100 µL of sample to each well.\n" + sentence)[1:] == expected


def test_named_wells_that_were_given_a_liquid_keep_their_wells():
    text = "Add 100 µL of sample to each well.\nWells A1-A3 were given 20 µL of standard.\n"
    step = parse_protocol(_TITLE + text).instrument[1]
    assert (step.reagent, step.volume_ul, step.target) == ("standard", 20.0, ["A1", "A2", "A3"])


@pytest.mark.parametrize("sentence, nm", [
    ("The formation of the yellow anion was followed at 412 nm.", 412.0),
    ("Hydrolysis of the substrate was tracked at 405 nm over 30 min.", 405.0),
    ("The colour change was followed at 540 nm in the reader.", 540.0),
])
def test_a_change_followed_at_a_wavelength_is_a_read(sentence, nm):
    steps = parse_protocol(_TITLE + "Add 50 µL of substrate to each well.\n" + sentence).instrument
    assert [(s.op, getattr(s, "wavelength_nm", None)) for s in steps][-1] == ("read", nm)


def test_following_instructions_at_a_wavelength_is_no_read():
    text = ("Add 50 µL of substrate to each well.\n"
            "Follow the reader's manual for the 450 nm filter.\n")
    assert [s.op for s in parse_protocol(_TITLE + text).instrument] == ["dispense"]


@pytest.mark.parametrize("sentence", [
    "DTNB was dissolved in buffer A containing 15 mM NaHCO3.",
    "The standards were prepared in assay diluent on the day of use.",
    "ATCI is freshly made in water.",
    "All reagents were prepared in 0.1 M phosphate buffer, pH 8.0.",
])
def test_bench_work_said_in_the_passive_is_listed_not_dropped(sentence):
    parsed = parse_protocol(_TITLE + sentence + "\nAdd 50 µL of sample to each well.\n")
    assert [m.text for m in parsed.manual] == [sentence]
    assert [s.op for s in parsed.instrument] == ["dispense"]


def test_a_passive_description_is_no_bench_work():
    """ "The kit is designed for 96-well plates" describes; it is not work to list."""
    text = "The kit is designed for 96-well plates.\nAdd 50 µL of sample to each well.\n"
    assert parse_protocol(_TITLE + text).manual == []
