"""A defect of the rules parser on one sentence is one line naming that line, never a
traceback (the reader once raised a TypeError on "LPS to the standard and control wells").

The defect is provoked by a stand-in reader stage that raises for sentences containing a
marker word (labelled: no real parser bug is needed to test the guard); the message names
the source line and the failure, the exit code is 70 (an internal error), and nothing is
written.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from plateflow.cli.main import app
from plateflow.errors import ParserDefect
from plateflow.parse.parser import parse_protocol
from plateflow.parse.sentence_reader import SentenceReader

runner = CliRunner()
TEXT = ("Test assay\n\n1. Add 100 µL of sample to each well.\n"
        "2. Add 50 µL of conjugate to the WIDGET wells.\n3. Read the plate at 450 nm.\n")


@pytest.fixture
def broken_reader(monkeypatch: pytest.MonkeyPatch) -> None:
    read = SentenceReader.read

    def stand_in(self, sentence):  # a stand-in defect, not a model or a real rule
        if "WIDGET" in sentence.raw:
            raise TypeError("unhashable type: 'WellSelection'")
        return read(self, sentence)

    monkeypatch.setattr(SentenceReader, "read", stand_in)


def test_the_parser_names_the_line_it_failed_on(broken_reader):
    with pytest.raises(ParserDefect) as caught:
        parse_protocol(TEXT)
    message = str(caught.value)
    assert "line 4" in message and "WIDGET wells" in message and "TypeError" in message
    assert isinstance(caught.value.__cause__, TypeError)


def _run(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, *args: str):
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path / "home"))
    protocol = tmp_path / "p.txt"
    protocol.write_text(TEXT, encoding="utf-8")
    return runner.invoke(app, [args[0], str(protocol), *args[1:]])


def test_parse_prints_one_line_and_writes_nothing(broken_reader, tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch):
    out = tmp_path / "structured.json"
    result = _run(tmp_path, monkeypatch, "parse", "-o", str(out))
    assert result.exit_code == 70, result.output
    assert "Traceback" not in result.output
    errors = [line for line in result.output.splitlines() if line.startswith("error:")]
    assert len(errors) == 1 and "line 4" in errors[0] and "report" in errors[0], result.output
    assert not out.exists()


def test_translate_refuses_the_run_and_names_the_line(broken_reader, tmp_path: Path,
                                                      monkeypatch: pytest.MonkeyPatch):
    # A failed parse is a refused run (exit 1), stopped at once: three attempts of the same
    # rules would fail the same way; nothing is released.
    out = tmp_path / "out"
    result = _run(tmp_path, monkeypatch, "translate", "-o", str(out))
    assert result.exit_code == 1, result.output
    assert "Traceback" not in result.output and "REFUSED" in result.output
    assert "stopped: the rules parser failed on line 4" in result.output
    assert "attempt 2" not in result.output
    assert not (out / "commands.txt").exists()
