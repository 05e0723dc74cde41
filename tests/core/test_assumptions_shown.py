"""Assumed defaults are visible (listing, CLI, simulate summary, validator notes); layout and
reservoir fixes of the core follow-up."""

from __future__ import annotations

import json

import pytest
import yaml
from typer.testing import CliRunner

from plateflow.cli.main import app
from plateflow.compile import compile_protocol, format_assumptions, format_listing, rule_table
from plateflow.errors import LayoutError, PlatformError
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.model.layout_io import parse_layout_csv, read_layout
from plateflow.model.platform import PLATFORM_DIR, load_platform
from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    ReadStep,
    ShakeStep,
    StructuredProtocol,
    WashStep,
)
from plateflow.simulate import simulate
from plateflow.simulate.summary import format_summary
from plateflow.validate.subject import Subject
from plateflow.validate.symbolic import SymbolicValidator

runner = CliRunner()

PROTOCOL = StructuredProtocol(instrument=[
    DispenseStep(reagent="detection antibody", volume_ul=100),
    IncubateStep(duration_s=3600, temperature_c=37),
    WashStep(repeats=3),
    DispenseStep(reagent="developer", volume_ul=100),
    ShakeStep(),
    ReadStep(wavelength_nm=450),
])

WASH_LINE = "step 3 wash: volume not stated, used the platform default 300 µL"


def two_wells() -> PlateLayout:
    return PlateLayout(plate=PlateFormat(size=96), wells=[
        WellAssignment(well=w, role=WellRole.SAMPLE) for w in ("A1", "A2")])


@pytest.fixture
def sequence(bioforge):
    return compile_protocol(PROTOCOL, two_wells(), bioforge)


def test_the_listing_starts_with_the_assumptions_and_the_table_marks_them(sequence):
    listing = format_listing(PROTOCOL, sequence)
    head = listing.split("\n[1] ")[0]
    assert head.startswith("Assumptions: 4 values the protocol does not state")
    assert WASH_LINE in head
    assert "step 5 shake: speed not stated, used the platform default 500 rpm" in head
    assert "step 2 incubate: lid not stated" in head
    rows = {r.step: r.parameters for r in rule_table(PROTOCOL, sequence)}
    assert "vol=300 µL (default)" in rows[2]
    assert rows[4] == "rpm=500 (default), time=30s (default)"
    assert "(default)" not in rows[0] + rows[3] + rows[5]


def test_no_assumption_no_block(bioforge):
    stated = StructuredProtocol(instrument=[WashStep(repeats=1, volume_ul=200)])
    sequence = compile_protocol(stated, two_wells(), bioforge)
    assert format_assumptions(sequence) == ""
    assert "Assumptions" not in format_listing(stated, sequence)


def test_compile_cli_prints_them_and_simulate_repeats_them(tmp_path):
    structured = tmp_path / "s.json"
    structured.write_text(PROTOCOL.model_dump_json(), encoding="utf-8")
    layout = tmp_path / "layout.csv"
    layout.write_text("well,role\nA1,sample\nA2,sample\n", encoding="utf-8")
    out = tmp_path / "out"
    result = runner.invoke(app, ["compile", str(structured), "-l", str(layout), "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert WASH_LINE in result.output
    assert WASH_LINE in (out / "commands.txt").read_text(encoding="utf-8")
    saved = json.loads((out / "commands.json").read_text(encoding="utf-8"))
    assert [a["parameter"] for a in saved["assumptions"]] == [
        "covered", "volume_ul", "speed_rpm", "duration_s"]
    shown = runner.invoke(app, ["simulate", str(out / "commands.json")])
    assert shown.exit_code == 0, shown.output
    assert "Assumed platform defaults (4):" in shown.output and WASH_LINE in shown.output


def test_simulate_summary_without_assumptions_has_no_such_section(bioforge):
    stated = StructuredProtocol(instrument=[WashStep(repeats=1, volume_ul=200)])
    sequence = compile_protocol(stated, two_wells(), bioforge)
    assert "Assumed" not in format_summary(simulate(sequence, bioforge), sequence)


def test_the_symbolic_validator_notes_assumptions_and_never_fails_on_them(bioforge):
    text = ("Add 100 µL of colour developer to each well. Shake the plate. "
            "Incubate for 15 minutes. Read the absorbance at 450 nm.")
    from plateflow.parse import parse_protocol

    protocol = parse_protocol(text)
    layout = two_wells()
    sequence = compile_protocol(protocol, layout, bioforge)
    assert sequence.assumptions, "the text leaves technique out: defaults must be used"
    validator = SymbolicValidator(bioforge)

    def verdict(seq):
        return validator.validate(Subject(text=text, layout=layout, protocol=protocol,
                                          sequence=seq, simulation=simulate(seq, bioforge)))

    noted = verdict(sequence)
    bare = verdict(sequence.model_copy(update={"assumptions": []}))
    assert [n for n in noted.notes if n.startswith("assumption (platform default): ")] == [
        f"assumption (platform default): {a.message}" for a in sequence.assumptions]
    assert noted.passed == bare.passed
    assert noted.findings == bare.findings


# --- layout and reservoir fixes --------------------------------------------------------------

@pytest.mark.parametrize("text", ["well,role\n", "well,role,level\n\n , \n", "\ufeffwell,role"])
def test_a_header_only_layout_is_an_error(text):
    with pytest.raises(LayoutError, match="the layout lists no wells"):
        parse_layout_csv(text)


def test_a_header_only_layout_file_fails_the_compile_cli_cleanly(tmp_path, examples_dir):
    layout = tmp_path / "empty.csv"
    layout.write_text("well,role,level,concentration,sample,replicate\n", encoding="utf-8")
    with pytest.raises(LayoutError):
        read_layout(layout)
    result = runner.invoke(app, ["compile", str(examples_dir / "fig5_structured.json"),
                                 "-l", str(layout), "-o", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert "lists no wells" in result.output and "Traceback" not in result.output
    assert not (tmp_path / "out" / "commands.json").exists()


def _platform(tmp_path, **reservoir):
    data = yaml.safe_load((PLATFORM_DIR / "bioforge.yaml").read_text(encoding="utf-8"))
    data["id"] = "moved"
    data["reservoir"].update(reservoir)
    path = tmp_path / "moved.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return load_platform(path)


def test_reservoir_coordinates_come_from_the_platform_data(tmp_path, bioforge):
    assert bioforge.reservoir_xy(1) == (160, 120)  # main/reagent_reservoir, the default slot
    moved = _platform(tmp_path, slot={"deck": "main", "slot": "magnet"})
    assert moved.reservoir_xy(1) == (160, 20)
    assert moved.reservoir_xy(7) == (160 + 18, 20 + 18)  # row 2, column 2 of a 5-wide grid


@pytest.mark.parametrize(("slot", "words"), [
    ({"deck": "main", "slot": "nowhere"}, "no slot main/nowhere"),
    ({"deck": "analyzer", "slot": "lid_holder"}, "the liquid handler pipettes on deck 'main'"),
])
def test_a_reservoir_slot_that_cannot_serve_is_refused(tmp_path, slot, words):
    with pytest.raises(PlatformError, match=words):
        _platform(tmp_path, slot=slot)
