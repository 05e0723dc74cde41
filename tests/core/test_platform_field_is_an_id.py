"""The ``platform`` field of a commands.json is an id to look up, never a file to open
(issue 12 point 6): ``plateflow simulate`` reads no path named inside the file."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from plateflow.cli.main import app

runner = CliRunner()


@pytest.fixture
def commands(tmp_path, examples_dir):
    out = tmp_path / "out"
    result = runner.invoke(app, ["compile", str(examples_dir / "fig5_structured.json"),
                                 "--layout", str(examples_dir / "fig5_layout.csv"),
                                 "-o", str(out)])
    assert result.exit_code == 0, result.output
    return out / "commands.json"


@pytest.mark.parametrize("where", ["absolute", "relative", "system"])
def test_a_path_in_the_platform_field_is_not_opened(commands, tmp_path, repo, where,
                                                     monkeypatch):
    # A valid platform file: were the field opened as a path, the simulation would run.
    robot = tmp_path / "robot.yaml"
    robot.write_text((repo / "plateflow" / "platforms" / "bioforge.yaml").read_text())
    monkeypatch.chdir(tmp_path)
    field = {"absolute": str(robot), "relative": "robot.yaml",
             "system": "../../../../../../etc/passwd"}[where]
    data = json.loads(commands.read_text())
    data["platform"] = field
    hostile = tmp_path / "hostile.json"
    hostile.write_text(json.dumps(data))
    result = runner.invoke(app, ["simulate", str(hostile)])
    assert result.exit_code == 2, result.output
    assert "not bundled" in result.output and "--platform" in result.output
    assert "Traceback" not in result.output and "root:" not in result.output


