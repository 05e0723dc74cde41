"""End to end: a resazurin assay on a plate seeded the day before is VERIFIED, not refused.

The run starts from the seeded plate (cells in 100 µL medium in B2-G11): structured.txt,
the bill of materials and the commands all say so, and removing the medium is the first
plate step.  Without the seeding sentence the same removal is refused with its fix.
"""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from plateflow.cli.main import app

runner = CliRunner()
DATA = Path(__file__).resolve().parents[1] / "core" / "data" / "cell"


def _translate(tmp_path: Path, text: str) -> tuple[int, Path, str]:
    (tmp_path / "p.txt").write_text(text, encoding="utf-8")
    result = runner.invoke(app, ["translate", str(tmp_path / "p.txt"), "-l",
                                 str(DATA / "resazurin_layout.csv"), "-o",
                                 str(tmp_path / "out"), "--no-store", "-q"])
    return result.exit_code, tmp_path / "out", result.output


def test_a_resazurin_assay_on_seeded_cells_is_verified(tmp_path):
    code, out, output = _translate(tmp_path, (DATA / "resazurin.txt").read_text("utf-8"))
    assert code == 0, output
    structured = (out / "structured.txt").read_text(encoding="utf-8")
    assert "[2] Plate setup (user)\n- The plate already holds 100 µL/well of complete medium " \
           "over the seeded HepG2 cells in wells B2, B3" in structured
    protocol = json.loads((out / "structured.json").read_text(encoding="utf-8"))
    assert protocol["plate_start"][0]["volume_ul"] == 100
    assert protocol["instrument"][0]["op"] == "remove"
    bom = (out / "bom.txt").read_text(encoding="utf-8")
    assert "100 µL/well complete medium (on HepG2 cells): B2 ... G11 (60 wells)" in bom
    commands = json.loads((out / "commands.json").read_text(encoding="utf-8"))
    assert len(commands["preloaded"]) == 60
    assert "plate start" in (out / "commands.txt").read_text(encoding="utf-8")
    assert "assumption (plate start)" in output


def test_a_removal_from_a_well_the_seeding_left_empty_is_refused_with_its_fix(tmp_path):
    seeded = (DATA / "resazurin.txt").read_text("utf-8").replace("in wells B2-G11.",
                                                                 "in wells B3-G11.")
    code, _, output = _translate(tmp_path, seeded)
    assert code == 1, output
    assert "step 1 (remove): well B2 holds no liquid at the start" in output
    assert "add this well to the plate start" in output
