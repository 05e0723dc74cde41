"""`plateflow score DIR`: a case whose layout does not read is that case's error row, as a
parse error is; the set's other cases are scored and the exit code is the same."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from plateflow.errors import InputError
from plateflow.evaluation.cases import load_cases
from plateflow.evaluation.score import score_dir
from plateflow.parse import to_bench
from plateflow.parsers import get_parser

CLI = [sys.executable, "-c", "from plateflow.cli.main import app; app()"]
TEXT = "Add 100 µL of TMB substrate to each well.\nIncubate 15 min at room temperature.\n"
EXPECTED = {"id": "", "instrument": [
    {"op": "dispense", "volume_ul": 100, "reagent": ["tmb substrate"]},
    {"op": "incubate", "duration_s": 900, "temperature_c": "RT"}]}


def _case(folder: Path, name: str, layout: str | None, text: str = TEXT) -> None:
    (folder / f"{name}.txt").write_text(text, encoding="utf-8")
    (folder / f"{name}.json").write_text(json.dumps({**EXPECTED, "id": name}), encoding="utf-8")
    if layout is not None:
        (folder / f"{name}_layout.csv").write_text(layout, encoding="utf-8")


@pytest.fixture
def cases(tmp_path: Path) -> Path:
    _case(tmp_path, "a_good", "well,role,level,concentration,sample\nA1,standard,1,10 uM,\n")
    _case(tmp_path, "b_bad_layout", "well,role\nA1,frog\n")
    _case(tmp_path, "c_good", None)
    return tmp_path


def test_a_broken_layout_is_its_cases_error_and_the_others_are_scored(cases: Path):
    parse = get_parser("rules")
    summary = score_dir(cases, lambda text: to_bench(parse(text)))
    rows = {c.case: c for c in summary.cases}
    assert list(rows) == ["a_good", "b_bad_layout", "c_good"]
    assert rows["a_good"].score == rows["c_good"].score == 1.0
    bad = rows["b_bad_layout"]
    assert bad.score == 0 and bad.c == 0 and bad.t == rows["a_good"].t
    assert bad.error is not None and bad.error.startswith("LayoutError: layout b_bad_layout")
    assert "line 2: unknown role 'frog'" in bad.error


def test_other_readers_of_a_case_still_refuse_its_broken_layout(cases: Path):
    with pytest.raises(InputError, match="unknown role 'frog'"):
        load_cases(cases)


def test_the_cli_prints_the_error_row_and_exits_as_for_a_parse_error(cases: Path):
    broken = subprocess.run([*CLI, "score", str(cases)], capture_output=True, text=True,
                            timeout=120)
    assert "b_bad_layout  0.000" in broken.stdout and "error: LayoutError" in broken.stdout
    assert broken.stdout.splitlines()[-1] == "mean score 0.667 over 3 cases, 2 exact"
    # A text the parser refuses gives its row too, with the same exit code (0).
    (cases / "b_bad_layout_layout.csv").unlink()
    (cases / "b_bad_layout.txt").write_text("nothing to do here\n", encoding="utf-8")
    parse_error = subprocess.run([*CLI, "score", str(cases)], capture_output=True, text=True,
                                 timeout=120)
    assert "error: InputError" in parse_error.stdout
    assert broken.returncode == parse_error.returncode == 0
