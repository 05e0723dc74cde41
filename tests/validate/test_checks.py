"""Each check on protocols written for it, in several wordings: the damaged run is not
VERIFIED and the finding names the right check (and wells, where it concerns wells)."""

from __future__ import annotations

import pytest
from verify_cases import GOOD, run, sample_layout

from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.outcome import Outcome


def _with_nsb() -> PlateLayout:
    return PlateLayout(wells=[*sample_layout().wells,
                              WellAssignment(well="D1", role=WellRole.CONTROL, sample="NSB")])


ANTIBODY = "4. Add 100 µL of HRP-conjugated detection antibody to each well."


@pytest.mark.parametrize("sentence", [
    "4. Add 100 µL of HRP-conjugated detection antibody to each well, excluding the NSB wells.",
    "4. Add 100 µL of HRP-conjugated detection antibody to every well except the NSB wells.",
    "4. Pipette 100 µL of HRP-conjugated detection antibody into all wells other than the NSB "
    "wells.",
])
def test_excluded_wells(sentence: str) -> None:
    outcome, checks, record = run(GOOD.replace(ANTIBODY, sentence), _with_nsb())
    d1 = record.final.simulation.wells["D1"].entries
    if any(e.kind == "add" and "antibody" in e.liquid.lower() for e in d1):
        assert outcome is Outcome.REFUSED and "layout.excluded" in checks
        finding = next(f for f in record.final.findings if f.check == "layout.excluded")
        assert finding.location.wells == ["D1"] and finding.location.step == 3


@pytest.mark.parametrize("sentence", [
    "2b. Add 50 µL of assay buffer to the NSB wells only.",
    "2b. Add 50 µL of assay buffer only to the NSB wells.",
])
def test_only_wells(sentence: str) -> None:
    text = GOOD.replace("3. Wash", f"{sentence}\n3. Wash")
    outcome, checks, record = run(text, _with_nsb())
    reached = {w for w, ledger in record.final.simulation.wells.items()
               if any(e.kind == "add" and "assay buffer" in e.liquid for e in ledger.entries)}
    if reached - {"D1"}:
        assert outcome is Outcome.REFUSED and "layout.only" in checks


@pytest.mark.parametrize("sentence", [
    "9b. Aspirate all wells.", "9b. Remove the liquid from every well.",
    "9b. Wash the wells 2 times with 300 µL of wash buffer.",
])
def test_nothing_empties_the_wells_between_stop_and_read(sentence: str) -> None:
    outcome, checks, _ = run(GOOD.replace("10. Read", f"{sentence}\n10. Read"))
    assert outcome is Outcome.REFUSED
    assert "assay.stop_read_no_empty" in checks


@pytest.mark.parametrize("late", [
    "11. Add 50 µL of stop solution to each well.\n",
    "11. Then add 50 µL of stop solution to all wells.\n",
])
def test_stop_after_the_read(late: str) -> None:
    text = GOOD.replace("9. Add 50 µL of stop solution to each well.\n", "") + late
    outcome, checks, _ = run(text)
    assert outcome is Outcome.REFUSED
    assert "assay.read_last" in checks


def test_binding_layer_without_incubation() -> None:
    outcome, checks, _ = run(GOOD.replace("5. Incubate for 1 hour at room temperature.\n", ""))
    assert outcome is Outcome.REFUSED
    assert "assay.binding_incubation" in checks


@pytest.mark.parametrize("hot", ["at 60 °C", "at 55 degrees C"])
def test_temperature_outside_the_family(hot: str) -> None:
    text = GOOD.replace("2. Incubate for 2 hours at room temperature.",
                        f"2. Incubate for 2 hours {hot}.")
    outcome, checks, _ = run(text)
    assert outcome is Outcome.REFUSED
    assert "assay.ranges" in checks


@pytest.mark.parametrize("again", [
    "1b. Add 100 µL of sample to the sample wells.",
    "1b. Pipette 100 µL of each sample into its sample wells.",
])
def test_sample_wells_filled_twice(again: str) -> None:
    outcome, checks, record = run(GOOD.replace("2. Incubate", f"{again}\n2. Incubate"))
    assert outcome is Outcome.REFUSED
    finding = next(f for f in record.final.findings if f.check == "layout.twice")
    assert set(finding.location.wells) == {"B1", "B2", "B3"}


@pytest.mark.parametrize("shaken", [
    "on a plate shaker", "with shaking", "on an orbital shaker",
])
def test_shaking_without_a_speed_needs_review(shaken: str) -> None:
    text = GOOD.replace("2. Incubate for 2 hours at room temperature.",
                        f"2. Incubate for 2 hours at room temperature {shaken}.")
    outcome, checks, record = run(text)
    steps = record.final.protocol.instrument
    static = all(s.shake_rpm is None for s in steps if s.op == "incubate")
    if static:
        assert outcome is not Outcome.VERIFIED
        assert "source.shaking_ignored" in checks


@pytest.mark.parametrize(("read", "verified"), [
    ("Read the absorbance at 450 nm.", True),
    ("Read the absorbance at 450 nm with 570 nm as reference.", True),
    ("Read the absorbance at 562 nm.", False),
    ("Read the absorbance at 595 nm.", False),
])
def test_tmb_wavelengths(read: str, verified: bool) -> None:
    outcome, checks, _ = run(GOOD.replace("Read the absorbance at 450 nm.", read))
    assert (outcome is Outcome.VERIFIED) is verified, checks
    if not verified:
        assert "assay.chemistry_wavelength" in checks


def test_every_finding_has_what_a_user_needs() -> None:
    text = GOOD.replace("10. Read", "9b. Aspirate all wells.\n10. Read").replace(
        "2. Incubate for 2 hours at room temperature.", "2. Incubate for 2 hours at 60 °C.")
    _, _, record = run(text)
    new = [f for f in record.final.findings if f.check]
    assert len({f.check for f in new}) >= 2  # all findings at once, not the first only
    for finding in new:
        assert finding.fix and "JSON" not in finding.fix
        assert finding.location.step is not None or finding.location.wells
        assert finding.location.line is not None or finding.location.wells


BCA = """BCA protein assay written for a test.
1. Add 25 µL of standard or sample to each well.
2. Add 200 µL of BCA working reagent to each well.
3. Incubate the plate for 30 minutes at 37 °C.
4. Read the absorbance at 562 nm.
"""


def test_the_bca_protocol_is_verified() -> None:
    outcome, checks, _ = run(BCA)
    assert outcome is Outcome.VERIFIED, checks


@pytest.mark.parametrize("emptying", [
    "3b. Remove the liquid from all wells.", "3b. Aspirate every well.",
    "3b. Wash the wells once with 200 µL of PBS.",
])
def test_a_read_of_emptied_wells(emptying: str) -> None:
    outcome, checks, _ = run(BCA.replace("4. Read", f"{emptying}\n4. Read"))
    assert outcome is Outcome.REFUSED
    assert "assay.read_needs_liquid" in checks


def test_a_bca_without_its_incubation() -> None:
    outcome, checks, _ = run(BCA.replace("3. Incubate the plate for 30 minutes at 37 °C.\n", ""))
    assert outcome is Outcome.REFUSED
    assert "assay.incubation_present" in checks


@pytest.mark.parametrize("wrapped", [
    "3. Incubate the plate for 30 minutes at\n37 °C.\n",
    "3. Cover the plate and incubate it at\n37 °C for 30 minutes.\n",
    "3. Incubate the plate for\n30 minutes at 37 °C.\n",
])
def test_a_wrapped_37_degree_step_is_kept_or_flagged(wrapped: str) -> None:
    outcome, checks, record = run(BCA.replace("3. Incubate the plate for 30 minutes at 37 °C.\n",
                                              wrapped))
    warm = any(s.op == "incubate" and s.temperature_c == 37
               for s in record.final.protocol.instrument)
    assert warm or outcome is not Outcome.VERIFIED


@pytest.mark.parametrize("line", [
    "4. Add 100 µL of HRP-conjugated detection antibody to each well.\n",
    "7. Add 100 µL of TMB substrate to each well.\n",
    "5. Incubate for 1 hour at room temperature.\n",
])
def test_a_sentence_no_step_comes_from_is_found(line: str) -> None:
    """Its '100 µL' or '1 hour' agrees with other steps by chance; it still needs a step."""
    from plateflow.model.protocol import StructuredProtocol
    from plateflow.parse import parse_protocol
    from plateflow.validate.accounting import check_accounting

    protocol = parse_protocol(GOOD)
    number = int(line.split(".")[0])
    kept = [s for s in protocol.instrument if s.span is None or s.span.line != number + 1]
    assert len(kept) == len(protocol.instrument) - 1
    damaged = StructuredProtocol(**{**protocol.model_dump(), "instrument": []})
    damaged.instrument = kept
    findings, _ = check_accounting(GOOD, damaged)
    dropped = [f for f in findings if f.check == "source.sentence_dropped"]
    assert [f.location.line for f in dropped] == [number + 1]
    assert not check_accounting(GOOD, protocol)[0]


@pytest.mark.parametrize("heated", [
    "5. Incubate for 1 hour,\n37 on the heated plate.",
    "5. Incubate for 1 hour in the incubator.",
    "5. Place the plate on the heat block for 1 hour.",
])
def test_heating_without_a_temperature_is_not_verified(heated: str) -> None:
    text = GOOD.replace("5. Incubate for 1 hour at room temperature.", heated)
    outcome, checks, record = run(text)
    warm = any(s.op == "incubate" and s.temperature_c is not None
               and not hasattr(s.temperature_c, "label") and float(s.temperature_c) > 25
               for s in record.final.protocol.instrument)
    if not warm:
        assert outcome is not Outcome.VERIFIED
