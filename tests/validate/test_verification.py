"""The verifier on protocols written for these tests: each check fails the wrong run."""

from __future__ import annotations

import pytest
from verify_cases import GOOD, run, sample_layout

from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.outcome import Outcome
from plateflow.validate.accounting import is_procedure, sentences


def test_correct_protocol_is_verified() -> None:
    outcome, checks, _ = run(GOOD)
    assert outcome is Outcome.VERIFIED, checks


@pytest.mark.parametrize(("old", "new", "check"), [
    # wrong wavelength for the chemistry (TMB stopped is read at 450 nm)
    ("Read the absorbance at 450 nm.", "Read the absorbance at 405 nm.",
     "assay.chemistry_wavelength"),
    # a wash between the substrate and the read throws the colour away
    ("9. Add 50 µL of stop solution to each well.",
     "9. Wash the wells 2 times with 300 µL of wash buffer.", "assay.substrate_then_stop_or_read"),
    # the read is dropped: an ELISA that is never measured
    ("10. Read the absorbance at 450 nm.\n", "", "assay.read_present"),
    # the wash between detection antibody and substrate is removed
    ("6. Wash the wells 4 times with 300 µL of wash buffer.\n", "",
     "assay.wash_between_layers"),
    # ... or the wells are only emptied before the substrate (a film of conjugate stays):
    # three wordings of an emptying that is no wash
    ("6. Wash the wells 4 times with 300 µL of wash buffer.\n",
     "6. Aspirate the liquid from all wells.\n", "assay.wash_between_layers"),
    ("6. Wash the wells 4 times with 300 µL of wash buffer.\n",
     "6. Flick out the contents of the plate and blot it on paper towels.\n",
     "assay.wash_between_layers"),
    ("6. Wash the wells 4 times with 300 µL of wash buffer.\n",
     "6. Remove the detection antibody solution from the wells.\n",
     "assay.wash_between_layers"),
])
def test_damaged_protocol_is_not_verified(old: str, new: str, check: str) -> None:
    assert old in GOOD
    outcome, checks, _ = run(GOOD.replace(old, new))
    assert outcome is not Outcome.VERIFIED
    assert check in checks


@pytest.mark.parametrize("wrapped", [
    "2. Incubate for 60 minutes at\n37.5 C on the shaker at 500 rpm.\n",
    "2. Leave the plate for 60 minutes at\n37.5 °C while shaking at 500 rpm.\n",
    "2. Incubate the strips 60 min at\n37.5 C with orbital shaking at 500 rpm.\n",
])
def test_hard_wrapped_qualifiers_are_not_lost(wrapped: str) -> None:
    text = GOOD.replace("2. Incubate for 2 hours at room temperature.\n", wrapped)
    outcome, checks, record = run(text)
    steps = record.final.protocol.instrument if record.final.protocol else []
    honoured = any(s.op == "incubate" and s.temperature_c == 37.5 and s.shake_rpm == 500
                   for s in steps)
    assert honoured or outcome is not Outcome.VERIFIED
    if not honoured:
        assert checks & {"source.qualifier_ignored", "source.unused_quantity"}


@pytest.mark.parametrize("typo", ["standarts", "standrads", "stnadards"])
def test_standards_never_dispensed_are_refused(typo: str) -> None:
    text = GOOD.replace("1. Add 100 µL of standard or sample to each well.",
                        f"1. Add 100 µL of {typo} to the standard wells.")
    outcome, checks, _ = run(text)
    assert outcome is not Outcome.VERIFIED


def test_excluded_wells_get_nothing() -> None:
    plate = PlateLayout(wells=[*sample_layout().wells,
                                WellAssignment(well="D1", role=WellRole.CONTROL, sample="NSB")])
    text = GOOD.replace("4. Add 100 µL of HRP-conjugated detection antibody to each well.",
                        "4. Add 100 µL of HRP-conjugated detection antibody to each well, "
                        "excluding the NSB wells.")
    outcome, checks, record = run(text, plate)
    reached = record.final.simulation.wells["D1"].entries
    got_antibody = any(e.kind == "add" and "antibody" in e.liquid.lower() for e in reached)
    assert not got_antibody or "layout.excluded" in checks


def test_assay_option_overrides_the_family() -> None:
    _, _, record = run(GOOD, assay="bca")
    notes = record.final.verdict.notes
    assert any("BCA" in n and "given" in n for n in notes)
    # the detection chemistry comes from the text's words (TMB), not from the family
    assert any(f.check == "assay.chemistry_wavelength" for f in record.final.findings) is False


def test_sentences_join_hard_wraps_and_keep_lines() -> None:
    found = sentences("Intro line.\n\nIncubate for 60 minutes at\n37.5 C on a shaker.\n2. Read.")
    joined = [s for s in found if "37.5" in s.text][0]
    assert "60 minutes at 37.5 C" in joined.text
    assert (joined.first_line, joined.last_line) == (3, 4)


@pytest.mark.parametrize(("sentence", "expected"), [
    ("Add 100 µL of sample to each well.", True),
    ("Incubate the plate for 30 min at 37 °C.", True),
    ("Do not let the wells dry for more than 5 minutes.", False),
    ("Store the kit at 2-8 °C.", False),
    ("Dilute the wash buffer 1:20 in water.", False),
])
def test_procedure_sentences(sentence: str, expected: bool) -> None:
    assert is_procedure(sentence) is expected


@pytest.mark.parametrize("title", [
    "Human VEGF immunoassay (full plate)",
    "Enzyme-linked immunosorbent assay for interleukin-6",
    "IL-8 Immunoassay Kit: assay procedure",
])
def test_an_immunoassay_by_another_name_gets_its_layers_checked(title: str) -> None:
    """A kit named 'immunoassay' without 'ELISA' is still read as one: a substrate on wells
    that were only emptied after the conjugate is refused, not verified."""
    from plateflow.assays import recognise

    assert recognise(title + "\nRead the optical density at 450 nm.")[0].layers
    text = GOOD.replace("6. Wash the wells 4 times with 300 µL of wash buffer.\n",
                        "6. Aspirate the liquid from all wells.\n")
    text = "\n".join([title, *text.splitlines()[1:]]).replace("ELISA", "assay")
    outcome, checks, _ = run(text)
    assert outcome is not Outcome.VERIFIED and "assay.wash_between_layers" in checks
