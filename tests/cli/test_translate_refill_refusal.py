"""A run whose reagent would need a refill inside its addition is refused by translate.

When every reservoir column is taken, a substrate larger than one 15 mL column runs out
between its first and last well; the export would stop there for a refill while the
first columns develop.  ``plateflow translate`` checks the plan it verifies the way the
export lowers it, so such a run is REFUSED (exit 1) with one line naming the step, the
liquid, its channel and what to change, never VERIFIED and then refused at the script.
The same text with a column left free is VERIFIED, its substrate spread over two columns.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from plateflow.cli.main import app

runner = CliRunner()


def _text(additives: int, substrate: str, volume: int, wording: int) -> str:
    """``additives`` one-column additions (each a reservoir column), then a timed
    development of ``volume`` µL of ``substrate`` over the whole plate."""
    adds = {
        0: "Add 20 uL of additive {n} to the wells of column {n}.",
        1: "Pipette 25 µL of supplement {n} into column {n}.",
        2: "Dispense 15 ul of modifier {n} into each well of column {n}.",
    }[wording]
    lines = ["Additive screen over a full plate", "", "Procedure"]
    lines += [f"{n}. " + adds.format(n=n) for n in range(1, additives + 1)]
    develop = {
        0: [f"Add {volume} uL of {substrate} to every well.",
            "Incubate for 15 minutes at room temperature.",
            "Add 50 uL of stop solution to every well.", "Read the absorbance at 450 nm."],
        1: [f"Pipette {volume} µL {substrate} into all wells and develop 20 min in the dark.",
            "Stop the reaction with 50 µL of stop solution per well.",
            "Measure absorbance at 450 nm."],
        2: [f"Dispense {volume} ul of {substrate} into all 96 wells; incubate 10 min.",
            "Then add 50 ul of 1 M sulfuric acid to each well.", "Read OD at 492 nm."],
    }[wording]
    lines += [f"{additives + i + 1}. {line}" for i, line in enumerate(develop)]
    return "\n".join(lines) + "\n"


def _translate(tmp_path: Path, text: str, platform: str) -> tuple[int, str]:
    (tmp_path / "p.txt").write_text(text, encoding="utf-8")
    result = runner.invoke(app, ["translate", str(tmp_path / "p.txt"), "-o",
                                 str(tmp_path / "out"), "--no-store", "--platform", platform])
    return result.exit_code, result.output


CASES = [  # (wording, substrate, µL): 19.2, 24 and 26.88 mL, each over one 14 mL fill
    (0, "TMB substrate", 200),
    (1, "TMB solution", 250),
    (2, "OPD substrate", 280),
]


@pytest.mark.parametrize("platform", ["opentrons-ot2", "opentrons-flex"])
@pytest.mark.parametrize(("wording", "substrate", "volume"), CASES)
def test_a_refill_inside_the_timed_addition_is_refused_by_translate(
        tmp_path, platform, wording, substrate, volume):
    code, output = _translate(tmp_path, _text(10, substrate, volume, wording), platform)
    assert code == 1, output
    assert "VERIFIED (" not in output.replace("NOT VERIFIED", "")
    step = 11
    lines = [line for line in output.splitlines()
             if f"step {step} (dispense): {substrate} in reagent reservoir " in line]
    assert lines, output
    line = lines[-1]
    assert f"draws {volume * 96 / 1000:g} mL" in line and "14 mL" in line
    assert "develops" in line and "fewer wells" in line and "free a channel" in line
    assert "REFUSED" in output
    assert not (tmp_path / "out" / f"{platform}.py").exists()  # no script released


@pytest.mark.parametrize(("wording", "substrate", "volume"), CASES)
def test_the_same_run_with_a_free_column_is_verified_on_two_channels(
        tmp_path, wording, substrate, volume):
    code, output = _translate(tmp_path, _text(8, substrate, volume, wording), "opentrons-ot2")
    assert code == 0, output
    assert f"{substrate}: the run draws {volume * 96 / 1000:g} mL" in output
    assert (tmp_path / "out" / "opentrons-ot2.py").exists()


def test_the_reference_robot_refuses_a_buffer_past_its_troughs_at_translate(tmp_path):
    """The reference robot never pauses for a refill: a buffer larger than a trough with
    no trough left is refused by translate, naming the step and the trough."""
    lines = ["Blocking screen", "", "Procedure"]
    lines += [f"Add 20 uL of additive {n} to the wells of column {n}." for n in range(1, 13)]
    for _ in range(3):
        lines += ["Add 300 uL of blocking buffer to every well.", "Incubate for 10 minutes.",
                  "Wash the plate 3 times with 300 uL wash buffer."]
    lines += ["Add 100 uL of TMB substrate to every well.", "Incubate 15 minutes.",
              "Add 50 uL stop solution to every well. Read at 450 nm."]
    code, output = _translate(tmp_path, "\n".join(lines) + "\n", "bioforge")
    assert code == 1, output
    assert "REFUSED" in output
    assert any("(dispense): reservoir 14 (trough 14, blocking buffer) would have to hold"
               in line and "no free position" in line for line in output.splitlines())
