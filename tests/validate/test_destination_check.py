"""The destination check: a step whose sentence names some wells must not reach them all,
whichever parser made it (here a careless one that aims every dispense at all wells)."""

from __future__ import annotations

from typing import Any

import pytest
from verify_cases import run

from plateflow.agents.parser_agent import ParseOutcome, RulesParser
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.model.layout_io import parse_layout_csv
from plateflow.model.outcome import Outcome
from plateflow.model.protocol import DispenseStep, StructuredProtocol


class CarelessParser(RulesParser):
    """The rules parser, then every reservoir dispense widened to all wells."""

    name = "careless"

    def parse(self, text: str, layout: PlateLayout, **kw: Any) -> ParseOutcome:
        protocol: StructuredProtocol = super().parse(text, layout, **kw).protocol
        for step in protocol.instrument:
            if isinstance(step, DispenseStep) and not step.from_layout:
                step.target = "all"
        return ParseOutcome(protocol=protocol)


LAYOUT = ("well,role,level,sample,group\n"
          "A1,calibrant,1,,\nA2,calibrant,1,,\nB1,calibrant,2,,\nB2,calibrant,2,,\n"
          "C1,control,,,B0\nC2,control,,,B0\nD1,blank,,,NSB\nD2,blank,,,NSB\n"
          "E1,sample,,U1,\nE2,sample,,U1,\nF1,sample,,U2,\nF2,sample,,U2,\n")

# A competitive assay of our own: NSB wells get buffer, not the binding antibody.
TEXT = """Competitive EIA for a small-molecule hormone on anti-rabbit IgG coated strips.
1. Add 60 µL of {buffer_line}
2. Add 40 µL of each calibrator, the zero standard and each unknown to the designated wells.
3. Add 40 µL of hormone-peroxidase tracer to each well.
4. Add 40 µL of rabbit antiserum {antiserum_line}
5. Incubate for 2 hours at room temperature on a plate shaker at 500 rpm.
6. Wash the wells 3 times with 300 µL of wash buffer.
7. Add 150 µL of TMB substrate to each well.
8. Incubate for 20 minutes at room temperature in the dark.
9. Add 50 µL of stop solution to each well.
10. Read the absorbance at 450 nm.
"""
BUFFERS = ["dilution buffer into the NSB wells.",
           "dilution buffer to the non-specific binding wells.",
           "dilution buffer in each of the NSB wells."]
ANTISERA = ["to every well except the NSB wells.",
            "to all wells but the NSB wells.",
            "to the calibrator, B0 and unknown wells."]


def _text(buffer_line: str, antiserum_line: str) -> str:
    return TEXT.format(buffer_line=buffer_line, antiserum_line=antiserum_line)


def _added(record, step: int) -> set[str]:
    return {w for w, ledger in record.final.simulation.wells.items()
            if any(e.kind == "add" and e.step == step for e in ledger.entries)}


@pytest.mark.parametrize("buffer_line, antiserum_line", list(zip(BUFFERS, ANTISERA,
                                                                   strict=True)))
def test_the_rules_parser_sends_each_liquid_to_the_wells_named(buffer_line, antiserum_line):
    outcome, checks, record = run(_text(buffer_line, antiserum_line), parse_layout_csv(LAYOUT))
    assert _added(record, 0) == {"D1", "D2"}
    assert _added(record, 1) == {"A1", "A2", "B1", "B2", "C1", "C2", "E1", "E2", "F1", "F2"}
    assert _added(record, 3) == _added(record, 1)  # the NSB wells get no antiserum
    assert outcome is Outcome.VERIFIED, checks


@pytest.mark.parametrize("buffer_line", BUFFERS)
def test_a_careless_parse_that_fills_every_well_is_refused_naming_step_phrase_wells(
        buffer_line):
    outcome, checks, record = run(_text(buffer_line, ANTISERA[0]), parse_layout_csv(LAYOUT),
                                  parser=CarelessParser())
    assert outcome is Outcome.REFUSED and "layout.destination" in checks
    finding = next(f for f in record.final.findings
                   if f.check == "layout.destination" and f.location.step == 0)
    assert finding.severity == "error" and buffer_line.split(" the ")[-1].rstrip(".") \
        in finding.message
    assert "D1" not in finding.location.wells and "A1" in finding.location.wells


@pytest.mark.parametrize("sentence", [
    "3. Add 40 µL of tracer to wells A1-C2.",
    "3. Add 40 µL of tracer to rows A and B.",
    "3. Add 40 µL of tracer into column 1.",
])
def test_explicit_wells_rows_and_columns_are_restricted_destinations(sentence):
    text = _text(BUFFERS[0], ANTISERA[0]).replace(
        "3. Add 40 µL of hormone-peroxidase tracer to each well.", sentence)
    outcome, checks, record = run(text, parse_layout_csv(LAYOUT), parser=CarelessParser())
    assert outcome is Outcome.REFUSED
    steps = {f.location.step for f in record.final.findings if f.check == "layout.destination"}
    assert 2 in steps


@pytest.mark.parametrize("sentence", [
    "7. Add 150 µL of TMB substrate to all wells, including the NSB wells.",
    "7. Add 150 µL of TMB substrate to every well.",
    "7. Add 150 µL of TMB substrate to the wells.",
])
def test_every_well_named_as_every_well_is_no_finding(sentence):
    text = _text(BUFFERS[0], ANTISERA[0]).replace(
        "7. Add 150 µL of TMB substrate to each well.", sentence)
    _, _, record = run(text, parse_layout_csv(LAYOUT))
    assert not [f for f in record.final.findings
                if f.check == "layout.destination" and f.location.step == 6]


def test_a_group_the_layout_does_not_have_is_a_doubt_for_a_person():
    layout = PlateLayout(wells=[WellAssignment(well="A1", role=WellRole.CALIBRANT),
                                WellAssignment(well="B1", role=WellRole.SAMPLE),
                                WellAssignment(well="C1", role=WellRole.CONTROL)])
    text = ("1. Add 100 µL of standard or sample to each well.\n"
            "2. Add 50 µL of enhancer to the HPC wells.\n3. Read the absorbance at 450 nm.\n")
    outcome, checks, record = run(text, layout, parser=CarelessParser())
    finding = next(f for f in record.final.findings if f.check == "layout.destination")
    assert finding.severity == "warning" and "HPC" in finding.message
    assert outcome is not Outcome.VERIFIED



LAYOUT_NAMES = ("well,role,level,concentration,sample,replicate\nA1,sample,,,cmpd1,1\n"
                "A2,sample,,,cmpd1,2\nB1,control,,,vehicle,1\nB2,control,,,vehicle,2\n")


@pytest.mark.parametrize("sentence", [
    "2. Add 20 µL of DMSO buffer to the vehicle wells.",
    "2. Pipette 20 µL of DMSO buffer into the vehicle wells only.",
    "2. Add 20 µL DMSO buffer in each vehicle well.",
])
def test_a_name_the_layout_has_is_a_destination(sentence):
    """'to the vehicle wells' is a sample name of the layout, not a word of the lexicon: a
    step that reaches every well is not what the text says (it verified: DMSO buffer into
    the compound wells too)."""
    text = ("Cell assay\n\n1. Add 20 µL of compound to every well except the vehicle wells.\n"
            f"{sentence}\n3. Incubate 30 min at 37 °C.\n4. Read absorbance at 450 nm.\n")
    outcome, checks, record = run(text, parse_layout_csv(LAYOUT_NAMES))
    assert _added(record, 0) == {"A1", "A2"}  # the exclusion of a name the lexicon lacks
    if outcome is Outcome.VERIFIED:
        assert _added(record, 1) == {"B1", "B2"}
    else:
        found = [f for f in record.final.findings
                 if f.check in ("layout.destination", "layout.only")]  # ("... wells only")
        assert found and found[0].location.step == 1 and "vehicle" in found[0].message


def _layout_384(columns: range) -> PlateLayout:
    """Samples in every row A-P of ``columns`` of a 384-well plate (16 rows x 24)."""
    return PlateLayout(plate=PlateFormat(size=384), wells=[
        WellAssignment(well=f"{row}{column}", role=WellRole.SAMPLE, sample=f"S{column}")
        for row in "ABCDEFGHIJKLMNOP" for column in columns])


TEXT_384 = ("Enzyme assay in a 384-well black plate.\n"
            "1. Add 10 µL of sample to each well as in the layout.\n"
            "2. Add 10 µL of detection reagent {where}.\n"
            "3. Incubate for 30 minutes at room temperature.\n"
            "4. Read fluorescence (excitation 485 nm, emission 535 nm).\n")


def test_columns_of_a_384_well_plate_are_read_on_that_plate():
    """'columns 3-24' of a 384-well layout is 352 wells (16 rows x 22), not the 96-well
    reading's 80: a step that reaches exactly them is what the sentence says (it was
    refused as naming 80 wells)."""
    layout = _layout_384(range(3, 25))
    outcome, checks, record = run(TEXT_384.format(where="to columns 3-24"), layout)
    assert len(_added(record, 1)) == 352
    assert "layout.destination" not in checks, record.final.findings
    assert outcome is Outcome.VERIFIED, checks


def test_columns_of_a_384_well_plate_still_restrict_a_step_that_reaches_more():
    """The other side of the same reading: 'columns 3-12' of that plate is 160 wells, and a
    step widened to every used well (columns 3-24) is refused, naming the 160."""
    layout = _layout_384(range(3, 25))
    outcome, _, record = run(TEXT_384.format(where="to columns 3-12"), layout,
                             parser=CarelessParser())
    finding = next(f for f in record.final.findings
                   if f.check == "layout.destination" and f.location.step == 1)
    assert outcome is Outcome.REFUSED and finding.severity == "error"
    assert "(160 well(s))" in finding.message and "P13" in finding.location.wells
