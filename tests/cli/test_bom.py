"""The bill of materials a person loads from: full liquid names, calibrants from the highest
concentration down, then blanks, samples and controls, whatever their places on the plate."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from plateflow.cli.main import app

runner = CliRunner()

PROTOCOL = """\
Add 50 µL of each standard, blank, sample and control to the wells.
Incubate 1 hour at room temperature.
Wash 3 times with 300 µL wash buffer.
Add 100 µL of Biotin-conjugated anti-human interleukin detection antibody to each well.
Incubate 30 minutes at room temperature.
Wash 3 times with 300 µL wash buffer.
Add 100 µL of streptavidin-HRP to each well and incubate 20 minutes at room temperature.
Wash 3 times with 300 µL wash buffer.
Add 100 µL TMB substrate and incubate 15 minutes in the dark.
Add 50 µL stop solution.
Read the absorbance at 450 nm.
"""


def translate(tmp_path: Path, layout: str) -> tuple[list[dict], str]:
    (tmp_path / "p.txt").write_text(PROTOCOL, encoding="utf-8")
    (tmp_path / "l.csv").write_text(layout, encoding="utf-8")
    result = runner.invoke(app, ["translate", str(tmp_path / "p.txt"), "-l",
                                 str(tmp_path / "l.csv"), "-o", str(tmp_path / "out"),
                                 "--no-store", "-q", "--samples", "robot"])
    assert result.exit_code == 0, result.output
    bom = json.loads((tmp_path / "out" / "bom.json").read_text(encoding="utf-8"))
    text = (tmp_path / "out" / "bom.txt").read_text(encoding="utf-8")
    return bom["bill_of_materials"]["reservoirs"], text


def layout_liquids(reservoirs: list[dict]) -> list[str]:
    return [r["liquid"] for r in sorted(reservoirs, key=lambda r: r["position"])
            if r["liquid"].startswith(("calibrant", "blank", "sample", "control"))]


def test_samples_before_calibrants_on_the_plate_still_load_calibrants_first(tmp_path):
    # Row-wise plate order would interleave: S1, calibrant 3, S2, calibrant 1 ...
    layout = ("well,role,level,concentration,sample\n"
              "A1,sample,,,S1\nA2,calibrant,3,250,\nA3,sample,,,S2\nA4,calibrant,1,1000,\n"
              "B1,control,,,QC\nB2,blank,,,\nB3,calibrant,2,500,\n")
    reservoirs, _ = translate(tmp_path, layout)
    assert layout_liquids(reservoirs) == ["calibrant 1", "calibrant 2", "calibrant 3", "blank",
                                          "sample S1", "sample S2", "control QC"]


def test_calibrants_are_ordered_by_concentration_when_levels_disagree(tmp_path):
    layout = ("well,role,level,concentration\n"
              "A1,calibrant,1,10\nA2,calibrant,2,400\nA3,calibrant,3,80\nB1,sample,,\n")
    reservoirs, _ = translate(tmp_path, layout)
    assert layout_liquids(reservoirs)[:3] == ["calibrant 2", "calibrant 3", "calibrant 1"]


def test_long_liquid_names_are_printed_whole(tmp_path):
    _, text = translate(tmp_path, "well,role,sample\nA1,sample,S1\nA2,sample,S2\n")
    assert "Biotin-conjugated anti-human interleukin detection antibody" in text


def test_a_reagent_made_to_a_strength_says_it_in_the_bom(tmp_path):
    """The text's "(1:200)" and "diluted 1:1000 in PBS" reach the bill of materials."""
    protocol = ("Add 100 µL of capture antibody (2 µg/mL in PBS) to each well.\n"
                "Incubate overnight at 4 °C.\nWash 3 times with 300 µL wash buffer.\n"
                "Add 100 µL detection antibody diluted 1:1000 in PBS to each well.\n"
                "Incubate 1 hour at room temperature.\nWash 3 times with 300 µL wash buffer.\n"
                "Add 100 µL of streptavidin-HRP (1:200) to each well.\n"
                "Incubate 20 minutes at room temperature.\nWash 3 times with 300 µL wash buffer.\n"
                "Add 100 µL TMB substrate and incubate 15 minutes in the dark.\n"
                "Add 50 µL stop solution.\nRead the absorbance at 450 nm.\n")
    (tmp_path / "p.txt").write_text(protocol, encoding="utf-8")
    result = runner.invoke(app, ["translate", str(tmp_path / "p.txt"), "-o",
                                 str(tmp_path / "out"), "--no-store", "-q"])
    assert result.exit_code == 0, result.output
    text = (tmp_path / "out" / "bom.txt").read_text(encoding="utf-8")
    for line in ("capture antibody (2 µg/mL in PBS)", "streptavidin-HRP (1:200)",
                 "detection antibody (1:1000 in PBS)"):
        assert line in text
    structured = (tmp_path / "out" / "structured.txt").read_text(encoding="utf-8")
    assert "streptavidin-HRP (as stated: 1:200)" in structured
