"""Missing optional extras, start-up cost and the run store's whereabouts.

A command whose extra is not installed prints one line naming it (never a traceback);
``plateflow --help`` loads no command module; a translation on a robot without a backend
loads neither pint nor the export package; every run says which store it uses.
"""

from __future__ import annotations

import inspect
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from plateflow.cli.main import COMMANDS, app

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
BUNDLED = REPO / "benchmarks" / "elisa"


def plateflow(*args: str | Path, block: tuple[str, ...] = (), env: dict | None = None,
              code: str = "") -> subprocess.CompletedProcess:
    """Run the CLI in a fresh interpreter, with ``block`` modules made unimportable."""
    script = ("import sys\n"
              f"for name in {list(block)!r}:\n    sys.modules[name] = None\n"
              "from plateflow.cli.main import app\n"
              "try:\n    app(sys.argv[1:])\n"
              f"finally:\n    {code or 'pass'}\n")
    return subprocess.run([sys.executable, "-c", script, *map(str, args)], cwd=REPO,
                          capture_output=True, text=True, timeout=300,
                          env={**os.environ, **(env or {})})


def assert_names_the_extra(result: subprocess.CompletedProcess, extra: str) -> None:
    assert result.returncode == 2, result.stdout + result.stderr
    assert "Traceback" not in result.stderr
    errors = [line for line in result.stderr.splitlines() if line.startswith("error:")]
    assert len(errors) == 1, result.stderr
    assert f"plateflow[{extra}]" in errors[0]


def test_analyze_without_the_analysis_extra_is_one_line(tmp_path):
    layout = tmp_path / "l.csv"
    layout.write_text("well,role\nA1,sample\n", encoding="utf-8")
    reads = tmp_path / "reads.csv"
    reads.write_text(",1\nA,0.5\n", encoding="utf-8")
    result = plateflow("analyze", reads, "-l", layout, block=("numpy", "scipy", "matplotlib"))
    assert_names_the_extra(result, "analysis")
    assert "numpy" in result.stderr or "matplotlib" in result.stderr


def test_eval_and_report_without_matplotlib_are_one_line_but_no_report_runs(tmp_path):
    home = {"PLATEFLOW_HOME": str(tmp_path / "home")}
    out = tmp_path / "eval"
    refused = plateflow("eval", BUNDLED, "--case", "dispense-dye-qc", "-n", "1", "-q",
                        "--out", out, block=("matplotlib",), env=home)
    assert_names_the_extra(refused, "analysis")
    assert "--no-report" in refused.stderr and not out.exists()
    done = plateflow("eval", BUNDLED, "--case", "dispense-dye-qc", "-n", "1", "-q",
                     "--out", out, "--no-report", block=("matplotlib",), env=home)
    assert done.returncode == 0, done.stderr
    assert json.loads((out / "results.json").read_text(encoding="utf-8"))["rows"]
    assert_names_the_extra(plateflow("report", out, block=("matplotlib",)), "analysis")


def test_help_loads_no_command_module():
    result = plateflow("--help", code=(
        "print('LOADED', sorted(m for m in sys.modules if m.startswith('plateflow.cli.cmd_') "
        "or m in ('pint', 'pydantic', 'rich.markdown')), file=sys.stderr)"))
    assert result.returncode == 0, result.stderr
    assert "LOADED []" in result.stderr
    for name in COMMANDS:
        assert name in result.stdout


def test_the_help_table_matches_every_commands_own_docstring():
    group = typer.main.get_command(app)
    for name, (_, line) in COMMANDS.items():
        command = group.get_command(None, name)
        assert command is not None, name
        first = " ".join(inspect.cleandoc(command.help or "").split("\n\n")[0].split())
        assert first == line, (name, first, line)


def test_an_unknown_command_is_the_usual_one_line():
    result = CliRunner().invoke(app, ["translat"])
    assert result.exit_code == 2 and "No such command" in result.output


def test_translate_on_the_reference_robot_loads_neither_pint_nor_export(tmp_path):
    result = plateflow(
        "translate", EXAMPLES / "elisa_kit_manual.txt", "-l",
        EXAMPLES / "elisa_kit_manual_layout.csv", "-o", tmp_path / "out", "-q",
        "--store", tmp_path / "runs.sqlite",
        code="print('LOADED', sorted(m for m in sys.modules if m in ('pint', "
             "'plateflow.export', 'plateflow.web', 'numpy')), file=sys.stderr)")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "PASSED" in result.stdout
    assert "LOADED []" in result.stderr


def test_help_says_where_runs_are_stored():
    result = CliRunner().invoke(app, ["--help"])
    assert "~/.plateflow/runs.sqlite" in result.output and "PLATEFLOW_HOME" in result.output
    for name in ("translate", "eval", "analyze", "serve"):
        text = CliRunner().invoke(app, [name, "--help"]).output
        assert "PLATEFLOW_HOME" in text, name


@pytest.mark.parametrize("how", ["env", "option"])
def test_translate_uses_and_prints_the_store_it_was_given(tmp_path, how, monkeypatch):
    chosen = tmp_path / "mine" / "runs.sqlite"
    monkeypatch.delenv("PLATEFLOW_HOME", raising=False)
    extra: list[str] = []
    if how == "env":
        monkeypatch.setenv("PLATEFLOW_HOME", str(chosen.parent))
    else:
        monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path / "not-this-one"))
        extra = ["--store", str(chosen)]
    result = CliRunner().invoke(app, [
        "translate", str(EXAMPLES / "elisa_kit_manual.txt"), "-l",
        str(EXAMPLES / "elisa_kit_manual_layout.csv"), "-o", str(tmp_path / "out"), "-q",
        *extra])
    assert result.exit_code == 0, result.output
    assert chosen.exists()
    assert not (tmp_path / "not-this-one" / "runs.sqlite").exists()
    assert result.output.count(str(chosen)) == 1
