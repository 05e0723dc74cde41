"""Bad input on the command line: one line naming the place and the fix, exit 2, nothing
half-written, and for an unusable output path no work done at all."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from plateflow.cli.main import app

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
STRUCTURED = EXAMPLES / "fig5_structured.json"
LAYOUT = EXAMPLES / "fig5_layout.csv"
PROTOCOL = EXAMPLES / "elisa_kit_manual.txt"

runner = CliRunner()


def run(*args: str | Path):
    return runner.invoke(app, [str(a) for a in args])


def assert_one_line_error(result, *words: str) -> str:
    """Exit 2, no traceback, exactly one 'error:' line, containing every one of ``words``."""
    assert result.exit_code == 2, result.output
    assert result.exception is None or isinstance(result.exception, SystemExit), \
        repr(result.exception)
    assert "Traceback" not in result.output
    errors = [line for line in result.output.splitlines() if line.startswith("error:")]
    assert len(errors) == 1, result.output
    for word in words:
        assert word in errors[0], errors[0]
    return errors[0]


def structured_with(**changes) -> dict:
    data = json.loads(STRUCTURED.read_text(encoding="utf-8"))
    data["instrument"][1].update(changes)
    return data


@pytest.mark.parametrize(("body", "words"), [
    ("[" * 50_000 + "]" * 50_000, ["nests deeper"]),
    ('{"instrument": ' + "[" * 100 + "]" * 100 + "}", ["nests deeper"]),
    (json.dumps(structured_with(volume_ul=float("nan"))), ["NaN", "finite"]),
    (json.dumps(structured_with(volume_ul=float("inf"))), ["Infinity"]),
    (json.dumps(structured_with()).replace('"volume_ul": 300.0', '"volume_ul": 1e400'),
     ["1e400", "too large"]),
    ("{\"instrument\": [", ["not valid JSON", "line 1"]),
])
def test_a_broken_structured_protocol_is_one_line(tmp_path, body, words):
    path = tmp_path / "structured.json"
    path.write_text(body, encoding="utf-8")
    out = tmp_path / "out"
    result = run("compile", path, "-l", LAYOUT, "-o", out)
    assert_one_line_error(result, str(path), *words)
    assert not out.exists()


@pytest.mark.parametrize("value", ["NaN", "Infinity", "-Infinity", "1e999"])
def test_a_command_file_with_a_non_finite_number_is_one_line(tmp_path, value):
    compiled = tmp_path / "compiled"
    assert run("compile", STRUCTURED, "-l", LAYOUT, "-o", compiled).exit_code == 0
    text = (compiled / "commands.json").read_text(encoding="utf-8")
    assert '"volume_ul": 300.0' in text
    broken = tmp_path / "commands.json"
    broken.write_text(text.replace('"volume_ul": 300.0', f'"volume_ul": {value}', 1))
    assert_one_line_error(run("simulate", broken), "command sequence")


@pytest.mark.parametrize(("csv_text", "words"), [
    ("well,role,level\nA1,calibrant,1e400\n", ["line 2", "level", "finite"]),
    ("well,role,concentration\nA1,calibrant,inf\n", ["line 2", "concentration", "finite"]),
    ("well,role,concentration\nA1,calibrant,nan\n", ["line 2", "finite"]),
    ("well,role,level\nA1,calibrant,99999999999\n", ["line 2", "too large"]),
    ("well,role,sample\nA1,sample,S1\nA2,sample,\"S2\nA3,sample,S3\n", ["line 3", "quote"]),
    ("well,role,sample\nA1,sample,\"S1\nA2\",sample,S2\n", ["line 2", "quote", "line 3"]),
    ("well,role,sample\nA1,sample," + "x" * 140_000 + "\n", ["line 2", "longer than"]),
    ("well,role\nA1,sample\nA13,sample\n", ["line 3", "A13", "96-well", "--plate 384"]),
    ("well,role,role\nA1,sample,blank\n", ["line 1", "twice"]),
    ("# plate: 100\nwell,role\nA1,sample\n", ["line 1", "plate 100"]),
])
def test_a_broken_layout_names_the_line(tmp_path, csv_text, words):
    layout = tmp_path / "layout.csv"
    layout.write_text(csv_text, encoding="utf-8")
    out = tmp_path / "out"
    assert_one_line_error(run("compile", STRUCTURED, "-l", layout, "-o", out), *words)
    assert not out.exists()


def test_a_layout_in_an_unknown_encoding_or_a_folder_is_one_line(tmp_path):
    layout = tmp_path / "layout.csv"
    layout.write_bytes("well,role,sample\nA1,sample,Prüfung\n".encode("utf-16"))
    assert_one_line_error(run("compile", STRUCTURED, "-l", layout, "-o", tmp_path / "o"),
                          "layout")
    assert_one_line_error(run("compile", STRUCTURED, "-l", tmp_path, "-o", tmp_path / "o"),
                          "is a folder")
    assert_one_line_error(run("translate", PROTOCOL, "-l", tmp_path, "-o", tmp_path / "o",
                              "--no-store", "-q"), "is a folder")


def test_translate_refuses_an_output_file_before_running(tmp_path):
    taken = tmp_path / "results.txt"
    taken.write_text("keep me", encoding="utf-8")
    store = tmp_path / "runs.sqlite"
    result = run("translate", PROTOCOL, "-l", EXAMPLES / "elisa_kit_manual_layout.csv",
                 "-o", taken, "--store", store, "-q")
    assert_one_line_error(result, "--out", "is a file")
    assert taken.read_text(encoding="utf-8") == "keep me"
    assert not store.exists(), "the run started (and was stored) before --out was checked"
    assert "attempt" not in result.output


def test_compile_refuses_an_output_file_before_compiling(tmp_path):
    taken = tmp_path / "out.txt"
    taken.write_text("keep me", encoding="utf-8")
    result = run("compile", STRUCTURED, "-l", LAYOUT, "-o", taken)
    assert_one_line_error(result, "is a file")
    assert "compiled" not in result.output and taken.read_text() == "keep me"


def test_export_refuses_a_folder_as_the_script(tmp_path):
    assert_one_line_error(run("export", STRUCTURED, "-l", LAYOUT, "-o", tmp_path,
                              "--no-verify"), "is a folder")


def test_a_plate_size_that_does_not_exist_is_one_line(tmp_path):
    assert_one_line_error(run("translate", PROTOCOL, "--plate", "100", "-o", tmp_path / "o",
                              "--no-store", "-q"), "--plate 100")


def test_translate_takes_a_bigger_plate_only_when_told(tmp_path):
    layout = tmp_path / "l.csv"
    layout.write_text("well,role,sample\nA1,sample,S1\nP24,sample,S2\n", encoding="utf-8")
    text = tmp_path / "p.txt"
    text.write_text("Add 50 µL of sample to each well.\nIncubate 30 minutes at room "
                    "temperature.\nRead the absorbance at 450 nm.\n", encoding="utf-8")
    refused = run("translate", text, "-l", layout, "-o", tmp_path / "a", "--no-store", "-q")
    assert_one_line_error(refused, "line 3", "P24")
    told = run("translate", text, "-l", layout, "--plate", "384", "-o", tmp_path / "b",
               "--no-store", "-q")
    assert told.exit_code == 0, told.output
    commands = json.loads((tmp_path / "b" / "commands.json").read_text(encoding="utf-8"))
    assert commands["plate_size"] == 384


def test_a_reads_file_in_an_unknown_encoding_is_one_line(tmp_path):
    pytest.importorskip("numpy", reason="plateflow analyze needs the analysis extra")
    pytest.importorskip("scipy", reason="plateflow analyze needs the analysis extra")
    reads = tmp_path / "reads.csv"
    # 0x81 and 0x8d are undefined in Windows-1252 as well as invalid UTF-8.
    reads.write_bytes(b",1,2\nA,0.1\x81,0.2\x8d\n")
    layout = tmp_path / "l.csv"
    layout.write_text("well,role\nA1,sample\nA2,sample\n", encoding="utf-8")
    assert_one_line_error(run("analyze", reads, "-l", layout), "reads file", "UTF-8")


@pytest.mark.parametrize("sentence", [
    "Incubate for {n} minutes at 37 °C.",
    "Add {n} µL of sample to each well.",
])
def test_a_number_too_large_for_a_float_is_refused_and_never_written(tmp_path, sentence):
    text = tmp_path / "p.txt"
    text.write_text("Add 50 µL of sample to each well.\n" + sentence.format(n="9" * 400)
                    + "\nRead the absorbance at 450 nm.\n", encoding="utf-8")
    result = run("translate", text, "-o", tmp_path / "out", "--no-store", "-q", "-n", "1")
    assert result.exit_code == 1, result.output
    assert "not a finite number" in result.output
    for written in (tmp_path / "out").rglob("*.json"):
        body = written.read_text(encoding="utf-8")
        assert "Infinity" not in body and "NaN" not in body, written.name


def test_a_nul_byte_anywhere_in_the_protocol_is_one_line(tmp_path):
    # Past the first 8 kB too: the run store (PostgreSQL text above all) cannot hold NUL.
    text = PROTOCOL.read_text(encoding="utf-8")
    protocol = tmp_path / "protocol.txt"
    protocol.write_bytes((text + "\n" + "Note: keep the plate covered. " * 400 + "\x00").encode())
    assert_one_line_error(run("translate", protocol, "-o", tmp_path / "o", "--no-store", "-q"),
                          "binary")
    assert not (tmp_path / "o").exists()
