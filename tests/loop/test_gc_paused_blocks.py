"""The cyclic collector is off inside validation, output writing, a stored run's read and
the CLI's translate (issue 15: its passes were ~20 % of a 1536-well run), and on again
after each, also when one fails."""

from __future__ import annotations

import gc
from pathlib import Path

import pytest
from typer.testing import CliRunner

import plateflow.validate.symbolic as symbolic
from plateflow.cli.main import app
from plateflow.loop import translate
from plateflow.loop.outputs import write_outputs
from plateflow.store import RunStore

REPO = Path(__file__).resolve().parents[2]
TEXT = ("Add 100 µL of sample to each well. Incubate for 1 hour at room temperature. "
        "Wash 3 times with 300 µL of wash buffer. Read the absorbance at 450 nm.")


@pytest.fixture(autouse=True)
def _collector_on():
    assert gc.isenabled()
    yield
    assert gc.isenabled()


def test_validation_runs_without_the_collector_and_restores_it(monkeypatch):
    seen = []
    real = symbolic.check_limits

    def spy(*args, **kwargs):
        seen.append(gc.isenabled())
        return real(*args, **kwargs)

    monkeypatch.setattr(symbolic, "check_limits", spy)
    record = translate(TEXT, store=None, attempts=1)
    assert seen == [False] and record.final is not None


def test_a_failing_validation_check_restores_the_collector(monkeypatch):
    def broken(*args, **kwargs):
        raise RuntimeError("a check that fails")

    monkeypatch.setattr(symbolic, "check_limits", broken)
    with pytest.raises(RuntimeError, match="a check that fails"):
        translate(TEXT, store=None, attempts=1)


def test_writing_outputs_and_reading_a_stored_run_restore_the_collector(tmp_path):
    store = RunStore(tmp_path / "runs.sqlite")
    record = translate(TEXT, store=store, attempts=1)
    written = write_outputs(record, tmp_path / "out")
    assert written.files and gc.isenabled()
    assert store.get_run(record.id).model_dump_json() == record.model_dump_json()
    blocked = tmp_path / "a-file"
    blocked.write_text("not a folder", encoding="utf-8")
    with pytest.raises(OSError):
        write_outputs(record, blocked / "out")


@pytest.mark.parametrize(("args", "code"), [
    (["translate", "{example}.txt", "-l", "{example}_layout.csv", "-o", "{out}", "-q",
      "--no-store"], 0),  # verified
    (["translate", "{text}", "-o", "{out}", "-q", "--no-store"], 1),  # refused
    (["translate", "{missing}", "--no-store"], 2),  # a one-line error
])
def test_the_cli_translate_restores_the_collector(tmp_path, args, code):
    protocol = tmp_path / "p.txt"
    protocol.write_text(TEXT, encoding="utf-8")
    values = {"text": str(protocol), "out": str(tmp_path / "out"),
              "missing": str(tmp_path / "none.txt"),
              "example": str(REPO / "examples" / "elisa_kit_manual")}
    result = CliRunner().invoke(app, [a.format(**values) for a in args])
    assert result.exit_code == code, result.output
    assert gc.isenabled()
