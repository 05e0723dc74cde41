"""The first hour: README's commands are the ones CI runs, and nothing a user reads points
outside the repository; the benchmark format is documented here, op by op."""

from __future__ import annotations

import re
from pathlib import Path

from typer.testing import CliRunner

from plateflow.cli.main import app
from plateflow.evaluation.cases import FORMAT_PARAMS

REPO = Path(__file__).resolve().parents[2]


def readme_block(after: str) -> str:
    text = (REPO / "README.md").read_text(encoding="utf-8")
    start = text.index(after)
    block = re.search(r"```bash\n(.*?)\n```", text[start:], re.S)
    assert block, after
    return block.group(1).strip()


def test_ci_runs_exactly_the_readme_test_command():
    command = readme_block("**Run the tests**")
    assert command.startswith("pip install -e '.[dev]' && ")
    assert "python -m pytest -q" in command
    ci = [line.strip() for line in (REPO / ".ci" / "run").read_text().splitlines()
          if line.strip() and not line.lstrip().startswith("#")]
    assert ci[-1] == command


def test_the_long_fuzzing_is_registered_and_left_out_by_default():
    text = (REPO / "pyproject.toml").read_text(encoding="utf-8")
    assert re.search(r'^\s*"long: ', text, re.M)
    assert "-m 'not long'" in text


def test_nothing_a_user_reads_points_outside_the_repository():
    runner = CliRunner()
    texts = {"README.md": (REPO / "README.md").read_text(encoding="utf-8")}
    for doc in (REPO / "docs").glob("*.md"):
        texts[f"docs/{doc.name}"] = doc.read_text(encoding="utf-8")
    for command in ("score", "eval", "parse"):
        texts[f"{command} --help"] = runner.invoke(app, [command, "--help"]).output
    for name, text in texts.items():
        assert "../shared" not in text, name
        assert "FORMAT.md" not in text, name


def test_the_benchmark_format_is_documented_op_by_op():
    doc = (REPO / "docs" / "benchmark-format.md").read_text(encoding="utf-8")
    for op, params in FORMAT_PARAMS.items():
        row = next((line for line in doc.splitlines() if line.startswith(f"| `{op}` |")), None)
        assert row is not None, op
        for param in params:
            assert f"`{param}`" in row, (op, param)
    for term in ("**T**", "**C**", "**P**", "max(C - P, 0) / T", "EXCLUDE"):
        assert term in doc
