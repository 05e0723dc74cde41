"""plateflow compile / simulate from the command line: outputs, summaries, clean failures."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from plateflow.cli.main import app
from plateflow.model.commands import CommandSequence

runner = CliRunner()


def run(*args: str):
    return runner.invoke(app, list(args))


@pytest.fixture
def compiled(tmp_path, examples_dir):
    out = tmp_path / "out"
    result = run("compile", str(examples_dir / "fig5_structured.json"),
                 "--layout", str(examples_dir / "fig5_layout.csv"), "--wash-policy", "seed",
                 "-o", str(out))
    assert result.exit_code == 0, result.output
    return out, result


def test_compile_writes_the_sequence_and_the_listing(compiled):
    out, result = compiled
    sequence = CommandSequence.model_validate_json((out / "commands.json").read_text())
    assert len(sequence.commands) == 135 and sequence.reservoirs == {
        1: "Wash Buffer", 2: "Detection Antibody"}
    raw = json.loads((out / "commands.json").read_text())
    assert set(raw["commands"][0]) >= {"module", "op", "step", "rule"}
    listing = (out / "commands.txt").read_text()
    assert "[2] wash (86 commands)" in listing
    assert "TRANS(source=analyzer/sample_plate, dest=analyzer/plate_reader) [plate_loader]" \
        in listing
    assert "Rule assignment" in listing and "repeat=4, vol=300 µL, reservoir=1" in listing
    assert "135 commands" in result.output and "1: Wash Buffer" in result.output


def test_simulate_prints_the_run_summary(compiled):
    out, _ = compiled
    result = run("simulate", str(out / "commands.json"))
    assert result.exit_code == 0, result.output
    assert "OK: all 135 commands" in result.output
    assert "Wells touched: 11 of a 96-well plate" in result.output
    assert "Detection Antibody" in result.output and "3.10 mL" in result.output
    assert "Tips: 15" in result.output and "Estimated run time: 2 h" in result.output


def test_simulate_json_has_the_ledger(compiled):
    out, _ = compiled
    result = run("simulate", str(out / "commands.json"), "--json")
    data = json.loads(result.output)
    assert data["ok"] and data["wells"]["A1"]["entries"][0]["liquid"] == "previous solution"


def test_a_broken_sequence_is_rejected_with_exit_1(compiled):
    out, _ = compiled
    data = json.loads((out / "commands.json").read_text())
    del data["commands"][1]  # the first INSTALL
    broken = out / "broken.json"
    broken.write_text(json.dumps(data))
    result = run("simulate", str(broken))
    assert result.exit_code == 1
    # the second command, numbered from 1 as commands.txt numbers it
    assert "rejected: command 2 (ASPIRATE, step 1)" in result.output
    assert "without a tip" in result.output
    assert "Traceback" not in result.output


def test_compile_without_layout_says_it_uses_the_default(tmp_path, examples_dir):
    result = run("compile", str(examples_dir / "fig5_structured.json"), "-o", str(tmp_path))
    assert result.exit_code == 0, result.output
    assert "default layout" in result.output and "96 wells" in result.output


@pytest.mark.parametrize(("content", "words"), [
    ("", "is empty"),
    ("{not json", "not valid JSON"),
    ('{"instrument": [{"op": "dispense", "reagent": "x", "volume_ul": "lots"}]}',
     "step 1 (dispense): volume_ul"),
    ('{"instrument": [{"op": "boil"}]}', "step 1 (boil): Input tag 'boil'"),
    ('{"instrument": [{"op": "incubate", "temperature_c": 37}]}',
     "step 1 (incubate): no incubation duration"),
])
def test_bad_structured_input_gives_one_line_and_no_traceback(tmp_path, content, words):
    path = tmp_path / "s.json"
    path.write_text(content)
    result = run("compile", str(path), "-o", str(tmp_path / "out"))
    assert result.exit_code == 2
    assert words in result.output, result.output
    assert "Traceback" not in result.output
    assert len(result.output.strip().splitlines()) <= 2
    assert not (tmp_path / "out" / "commands.json").exists()


def test_bad_layout_and_platform_and_policy(tmp_path, examples_dir):
    structured = str(examples_dir / "fig5_structured.json")
    layout = tmp_path / "l.csv"
    layout.write_text("well,role\nA1,sample\nA13,sample\n")
    result = run("compile", structured, "-l", str(layout), "--plate", "96", "-o", str(tmp_path))
    assert result.exit_code == 2, result.output
    assert "line 3: unknown well A13 on a 96-well plate" in result.output
    # Without --plate the plate is still 96 wells: A13 is an error naming the line, and the
    # message says how to ask for a bigger plate (never a silent switch to 384).
    result = run("compile", structured, "-l", str(layout), "-o", str(tmp_path))
    assert result.exit_code == 2, result.output
    assert "line 3: unknown well A13 on a 96-well plate" in result.output
    assert "--plate 384" in result.output
    result = run("compile", structured, "--platform", "nosuchbot", "-o", str(tmp_path))
    assert result.exit_code == 2 and "unknown platform 'nosuchbot'" in result.output
    result = run("compile", structured, "--tip-policy", "sometimes", "-o", str(tmp_path))
    assert result.exit_code == 2 and "unknown tip policy" in result.output


def test_bad_command_files(tmp_path):
    missing = run("simulate", str(tmp_path / "none.json"))
    assert missing.exit_code == 2 and "does not exist" in missing.output
    bad = tmp_path / "bad.json"
    bad.write_text('{"platform": "bioforge", "commands": [{"op": "ASPIRATE", "volume_ul": -1,'
                   ' "source": {"kind": "waste"}}]}')
    result = run("simulate", str(bad))
    assert result.exit_code == 2 and "command 0 (ASPIRATE): volume_ul" in result.output


def test_help_teaches_with_examples():
    for command in ("compile", "simulate"):
        result = run(command, "--help")
        assert result.exit_code == 0 and "Examples" in result.output


def test_simulating_for_an_unbundled_platform_asks_for_its_file(compiled):
    out, _ = compiled
    data = json.loads((out / "commands.json").read_text())
    data["platform"] = "my-lab-robot"
    path = out / "other.json"
    path.write_text(json.dumps(data))
    result = run("simulate", str(path))
    assert result.exit_code == 2 and "pass --platform with its YAML file" in result.output
    assert run("simulate", str(path), "--platform", "bioforge").exit_code == 0
