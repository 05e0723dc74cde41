"""structured.txt says where each reservoir of its mapping stands on the run's deck: its
"Reservoir 2" is a position number, which an OT-2 script fills as "reagent reservoir A1"; a
person who reads only that file must find the place (as bom.txt and the script name it)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from plateflow.cli.main import app

runner = CliRunner()

PROTOCOL = """\
BCA assay
1. Add 25 µL of each standard or sample to its wells.
2. Add 200 µL of working reagent to each well.
3. Incubate 30 minutes at 37 °C.
4. Read the absorbance at 562 nm.
"""
LAYOUT = "well,role,level,concentration\nA1,standard,1,2000\nB1,standard,2,1000\n" \
         "A2,sample,,\nB2,sample,,\n"


@pytest.mark.parametrize(("platform", "place"), [
    ("opentrons-ot2", r"reagent reservoir A\d+"),
    ("bioforge", r"trough \d+"),
])
def test_structured_txt_names_each_reservoirs_place_on_the_deck(tmp_path: Path, platform,
                                                                place):
    (tmp_path / "p.txt").write_text(PROTOCOL, encoding="utf-8")
    (tmp_path / "l.csv").write_text(LAYOUT, encoding="utf-8")
    result = runner.invoke(app, ["translate", str(tmp_path / "p.txt"), "-l",
                                 str(tmp_path / "l.csv"), "-o", str(tmp_path / "out"),
                                 "--platform", platform, "--no-store", "-q"])
    assert result.exit_code == 0, result.output
    text = (tmp_path / "out" / "structured.txt").read_text(encoding="utf-8")
    number = re.search(r"- Reservoir (\d+): working reagent", text).group(1)
    assert re.search(rf"Reservoir {number}: {place} \(working reagent\)", text), text
    bom = (tmp_path / "out" / "bom.txt").read_text(encoding="utf-8")
    where = re.search(rf"Reservoir {number}: ({place})", text).group(1)
    assert re.search(rf"^\s*{number}\s+{where}\s+working reagent", bom, re.M), bom
