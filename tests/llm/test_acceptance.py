"""Acceptance on the bundled examples: offline first pass; a Fig. 6 style correction."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from llm_scripted import ScriptedProvider
from typer.testing import CliRunner

from plateflow.agents.parser_agent import LLMParser
from plateflow.cli.main import app
from plateflow.loop import translate
from plateflow.model.layout_io import read_layout
from plateflow.parse import parse_protocol

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.mark.parametrize("name", ["elisa_kit_manual"])
def test_examples_pass_offline_on_the_first_attempt(name: str, tmp_path: Path,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path / "home"))
    out = tmp_path / "out"
    result = CliRunner().invoke(app, [
        "translate", str(EXAMPLES / f"{name}.txt"),
        "--layout", str(EXAMPLES / f"{name}_layout.csv"), "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "VERIFIED (1st pass)" in result.stdout
    assert json.loads((out / "run.json").read_text())["verified"] is True


def test_a_missing_stop_solution_is_caught_and_restored(platform) -> None:
    """The paper's Fig. 6 example: attempt 1 lacks a step and has a wrong value."""
    text = (EXAMPLES / "elisa_kit_manual.txt").read_text(encoding="utf-8")
    layout = read_layout(EXAMPLES / "elisa_kit_manual_layout.csv")
    truth = parse_protocol(text).model_dump(mode="json")
    flawed = json.loads(json.dumps(truth))
    dispenses = [i for i, s in enumerate(flawed["instrument"]) if s["op"] == "dispense"]
    last = dispenses[-1]  # the stop solution, added right before the read
    removed = flawed["instrument"].pop(last)
    incubations = [s for s in flawed["instrument"] if s["op"] == "incubate"]
    incubations[0]["duration_s"] = 60.0
    agent = LLMParser(ScriptedProvider([flawed, truth], model="scripted-parser"), platform)
    record = translate(text, layout, platform, parser=agent)
    assert record.outcome == "2nd pass"
    errors = [f for f in record.attempts[0].findings if f.severity == "error"]
    assert {f.criterion for f in errors} == {"completeness", "parameter_accuracy"}
    missing = next(f for f in errors if f.criterion == "completeness")
    assert "dispense" in missing.message and f"{removed['volume_ul']:g} µL" in missing.message
    assert "duration_s" in record.attempts[1].feedback
