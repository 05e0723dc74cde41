"""Issue 15 point 3: pydantic's "Value error, " prefix never reaches a user.

A validator's own message already says what is wrong; the one formatter
(:func:`plateflow.errors.problem_message`) drops the prefix for every place that turns a
pydantic error into text: structured protocols and command files, platform files,
layout JSON, model replies.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from pydantic import BaseModel, ValidationError, field_validator
from typer.testing import CliRunner

from plateflow.agents.parser_agent import schema_problem
from plateflow.cli.main import app
from plateflow.errors import LayoutError, PlatformError, problem_message
from plateflow.model.layout_io import parse_layout_json
from plateflow.model.platform import load_platform

REPO = Path(__file__).resolve().parents[2]
runner = CliRunner()


class _Named(BaseModel):
    name: str

    @field_validator("name")
    @classmethod
    def _short(cls, value: str) -> str:
        if len(value) > 3:
            raise ValueError("the name is longer than 3 characters")
        assert value != "bad", "the name is 'bad'"
        return value


@pytest.mark.parametrize("value, expected", [
    ("long name", "the name is longer than 3 characters"),
    ("bad", "the name is 'bad'"),
])
def test_the_prefix_is_dropped_and_the_message_kept(value: str, expected: str) -> None:
    with pytest.raises(ValidationError) as caught:
        _Named(name=value)
    problem = caught.value.errors()[0]
    assert problem["msg"] != expected  # pydantic adds its prefix ...
    # ... which users never see (an assertion's text also quotes the failed expression)
    assert problem_message(problem).startswith(expected)
    assert expected in schema_problem(caught.value) and "error," not in schema_problem(
        caught.value)


def test_a_message_without_prefix_is_unchanged() -> None:
    assert problem_message({"msg": "Input should be greater than 0"}) == \
        "Input should be greater than 0"
    assert problem_message({}) == "invalid value"


def _cli(*args) -> str:
    result = runner.invoke(app, [str(a) for a in args])
    assert result.exit_code == 2, result.output
    return result.output


@pytest.mark.parametrize("reagent", ["a\u0007b", "line\nbreak", "para\u2029graph"])
def test_a_structured_protocol_error_names_the_step_without_the_prefix(tmp_path,
                                                                       reagent: str) -> None:
    path = tmp_path / "structured.json"
    path.write_text(json.dumps({"instrument": [
        {"op": "dispense", "reagent": "buffer", "volume_ul": 50},
        {"op": "dispense", "reagent": reagent, "volume_ul": 50}]}), encoding="utf-8")
    output = _cli("compile", path, "-o", tmp_path / "commands.json")
    assert "step 2" in output and "reagent" in output
    assert "Value error" not in output


def test_a_platform_file_error_has_no_prefix(tmp_path) -> None:
    text = (REPO / "plateflow" / "platforms" / "bioforge.yaml").read_text("utf-8")
    broken = text.replace("wash_position: 1 ", "wash_position: 99 ")
    assert broken != text
    path = tmp_path / "robot.yaml"
    path.write_text(broken, encoding="utf-8")
    with pytest.raises(PlatformError) as caught:
        load_platform(str(path))
    message = str(caught.value)
    assert "wash_position" in message and "Value error" not in message


def test_a_layout_json_error_has_no_prefix() -> None:
    data = {"plate": {"size": 96}, "wells": [{"well": "A1", "role": "sample"},
                                             {"well": "a1", "role": "blank"}]}
    try:
        parse_layout_json(json.dumps(data))
    except LayoutError as exc:
        assert "duplicate well A1" in str(exc) and "Value error" not in str(exc)
    else:
        raise AssertionError("a duplicate well must be refused")
