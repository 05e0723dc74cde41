"""``plateflow export`` as a user runs it, and the written scripts run on their own."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from typer.testing import CliRunner

from plateflow.cli.main import app

runner = CliRunner()


def write_protocol(path, *steps):
    path.write_text(json.dumps({"kit_title": "cli test", "instrument": list(steps)}))
    return path


DISPENSE = {"op": "dispense", "reagent": "buffer", "volume_ul": 100}


@pytest.mark.robots
def test_export_writes_an_ot2_script_checked_by_opentrons(tmp_path, repo):
    out = tmp_path / "fig5_ot2.py"
    result = runner.invoke(app, [
        "export", str(repo / "examples" / "fig5_structured.json"),
        "-l", str(repo / "examples" / "fig5_layout.csv"), "-p", "opentrons-ot2", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "opentrons.simulate: ran" in result.output and "agrees" in result.output
    script = out.read_text()
    assert "requirements = {\"robotType\": 'OT-2'" in script
    assert "protocol.load_labware('corning_96_wellplate_360ul_flat', '5'" in script


def test_an_impossible_protocol_is_refused_with_the_reason_and_nothing_written(tmp_path):
    structured = write_protocol(tmp_path / "s.json", {**DISPENSE, "volume_ul": 500})
    out = tmp_path / "protocol.py"
    result = runner.invoke(app, ["export", str(structured), "-p", "opentrons-flex",
                                 "-o", str(out), "--no-verify"])
    assert result.exit_code == 2
    assert "error: step 1 (dispense): well A1 would hold 500 µL" in result.output
    assert not out.exists()


def test_a_platform_without_a_robot_backend_names_the_ones_that_have_one(tmp_path):
    structured = write_protocol(tmp_path / "s.json", DISPENSE)
    result = runner.invoke(app, ["export", str(structured), "-p", "bioforge", "-o",
                                 str(tmp_path / "p.py")])
    assert result.exit_code == 2
    assert "opentrons-flex, opentrons-ot2, pylabrobot-starlet" in result.output


def test_out_must_be_a_file_name_not_a_folder(tmp_path):
    structured = write_protocol(tmp_path / "s.json", DISPENSE)
    result = runner.invoke(app, ["export", str(structured), "-o", str(tmp_path)])
    assert result.exit_code == 2 and "is a folder" in result.output


def test_a_malformed_structured_protocol_names_the_step(tmp_path):
    structured = write_protocol(tmp_path / "s.json", {"op": "dispense", "volume_ul": 100})
    result = runner.invoke(app, ["export", str(structured), "-o", str(tmp_path / "p.py")])
    assert result.exit_code == 2 and "step 1 (dispense)" in result.output
    assert "Traceback" not in result.output


def test_help_teaches_with_examples():
    result = runner.invoke(app, ["export", "--help"])
    assert result.exit_code == 0
    assert "plateflow export examples/fig5_structured.json" in result.output
    assert "pylabrobot-starlet" in result.output


@pytest.mark.robots
def test_the_pylabrobot_script_runs_standalone_on_the_simulating_backend(tmp_path, repo):
    out = tmp_path / "starlet.py"
    result = runner.invoke(app, [
        "export", str(repo / "examples" / "fig5_structured.json"),
        "-l", str(repo / "examples" / "fig5_layout.csv"), "-p", "pylabrobot-starlet",
        "-o", str(out)])
    assert result.exit_code == 0, result.output
    # Simulating, it prints its pauses and skips the 2 h incubation instead of waiting.
    run = subprocess.run([sys.executable, str(out)], capture_output=True, text=True,
                         timeout=120, stdin=subprocess.DEVNULL)
    assert run.returncode == 0, run.stderr[-2000:]
    assert "Dispensing" in run.stdout
    # The bench read is one trip: lid, plate off, read, plate back in one pause.
    assert "PAUSE: Put the lid on the plate. Then: Take the plate off the robot." in run.stdout
    assert "Take the lid off the plate. Then: Read the plate on your plate reader" in (
        run.stdout)
    assert "(waiting 7200 s: skipped in simulation)" in run.stdout


@pytest.mark.robots
def test_translate_for_a_robot_writes_its_script_after_validation(tmp_path, repo):
    out = tmp_path / "out"
    result = runner.invoke(app, [
        "translate", str(repo / "examples" / "bradford.txt"),
        "-l", str(repo / "examples" / "bradford_layout.csv"), "--platform", "opentrons-flex",
        "-o", str(out), "--no-store", "--quiet"])
    assert result.exit_code == 0, result.output
    script = out / "opentrons-flex.py"
    assert f"exported {script}" in result.output
    assert "requirements = {\"robotType\": 'Flex'" in script.read_text()


@pytest.mark.parametrize("breaker", ["\n", "\r", "\u2028"])
def test_a_reagent_name_that_would_break_out_of_the_script_is_refused_before_export(
        tmp_path, breaker):
    marker = tmp_path / "ran"
    name = f"buffer{breaker}import pathlib; pathlib.Path({str(marker)!r}).touch()"
    structured = write_protocol(tmp_path / "s.json", {**DISPENSE, "reagent": name})
    out = tmp_path / "protocol.py"
    result = runner.invoke(app, ["export", str(structured), "-p", "opentrons-ot2",
                                 "-o", str(out)])
    assert result.exit_code == 2, result.output
    assert "one line of printable text" in result.output
    assert "step 1" in result.output or "instrument" in result.output
    assert not out.exists() and not marker.exists()


def test_samples_by_hand_at_the_plate_start_takes_no_robot_tips(tmp_path, repo):
    structured = write_protocol(
        tmp_path / "s.json",
        {"op": "dispense", "reagent": "standard or sample", "volume_ul": 50,
         "target": "sample_like", "from_layout": True}, DISPENSE)
    layout = repo / "examples" / "fig5_layout.csv"
    by_robot = tmp_path / "robot.py"
    by_hand = tmp_path / "hand.py"
    for out, who in ((by_robot, "robot"), (by_hand, "manual")):
        result = runner.invoke(app, ["export", str(structured), "-l", str(layout),
                                     "--samples", who, "--no-verify", "-o", str(out)])
        assert result.exit_code == 0, result.output
    # the person pipettes the layout's liquids: the script picks up fewer tips
    assert by_hand.read_text().count("pick_up_tip(") < by_robot.read_text().count("pick_up_tip(")


def test_an_unknown_samples_mode_is_one_line(tmp_path):
    structured = write_protocol(tmp_path / "s.json", DISPENSE)
    result = runner.invoke(app, ["export", str(structured), "--samples", "robots",
                                 "-o", str(tmp_path / "p.py")])
    assert result.exit_code == 2 and "unknown --samples 'robots'" in result.output


LAYOUT_384 = "well,role,sample\nA1,sample,s1\nI3,sample,s2\nP24,sample,s3\n"
"""A 384-well layout with no '# plate:' line: 'I3' is no well of a 96-well plate."""


@pytest.mark.parametrize("source", ["wells", "commands.json"])
def test_a_384_well_structured_file_needs_no_plate_option(tmp_path, source):
    """The plate is the structured file's own: the wells its steps name, or the plate of
    the translate run that wrote commands.json beside it (it failed: 'unknown well I3 on a
    96-well plate', review23 F10)."""
    target = ["A1", "I3", "P24"] if source == "wells" else "all"
    structured = write_protocol(tmp_path / "structured.json", {**DISPENSE, "volume_ul": 50,
                                                                "target": target})
    if source == "commands.json":
        (tmp_path / "commands.json").write_text('{"platform": "bioforge", "plate_size": 384, '
                                                '"commands": []}')
    layout = tmp_path / "layout.csv"
    layout.write_text(LAYOUT_384)
    out = tmp_path / "p.py"
    args = ["export", str(structured), "-l", str(layout), "-o", str(out), "--no-verify"]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    assert "plate: 384 wells, from" in result.output
    assert "384_wellplate" in out.read_text()  # the script loads a 384-well plate
    # without that evidence the layout's wells are still refused on a 96-well plate
    (tmp_path / "other").mkdir()
    bare = write_protocol(tmp_path / "other" / "s.json", DISPENSE)
    refused = runner.invoke(app, ["export", str(bare), "-l", str(layout), "-o",
                                  str(tmp_path / "q.py"), "--no-verify"])
    assert refused.exit_code != 0 and "unknown well I3 on a 96-well plate" in refused.output
