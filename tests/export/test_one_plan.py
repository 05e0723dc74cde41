"""One plan: the reviewed command list is the one every export lowers.

``plateflow export --run ID`` lowers the stored run's sequence (same digest) and refuses
a run that is not released; an export from a structured protocol states its outcome in
the script header and refuses a REFUSED plan.  The header's pause line says what each
user intervention is for.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from plateflow.cli.main import app
from plateflow.export.report import pause_line
from plateflow.store import RunStore

runner = CliRunner()
DATA = Path(__file__).resolve().parents[1] / "llm" / "data"
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture
def home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path / "home"))
    monkeypatch.delenv("PLATEFLOW_CONFIG", raising=False)
    return tmp_path


def translate(home: Path, text: str, layout: Path) -> str:
    protocol = home / "p.txt"
    protocol.write_text(text, encoding="utf-8")
    result = runner.invoke(app, ["translate", str(protocol), "-l", str(layout), "-p",
                                 "opentrons-ot2", "-o", str(home / "out")])
    assert result.exit_code in (0, 3), result.output
    return RunStore(home / "home" / "runs.sqlite").list_runs()[0].id


def digest_of(script: Path) -> str:
    found = re.search(r"Plan digest: ([0-9a-f]{12})", script.read_text(encoding="utf-8"))
    assert found
    return found.group(1)


def test_export_run_lowers_the_stored_sequence_with_its_digest(home):
    run_id = translate(home, (DATA / "fig5_protocol.txt").read_text(encoding="utf-8"),
                       DATA / "fig5_layout.csv")
    record = RunStore(home / "home" / "runs.sqlite").get_run(run_id)
    out = home / "again.py"
    result = runner.invoke(app, ["export", "--run", run_id, "-o", str(out), "--no-verify"])
    assert result.exit_code == 0, result.output
    assert digest_of(out) == record.final.sequence.digest()
    assert f"Outcome: VERIFIED, run {run_id}." in out.read_text(encoding="utf-8")
    # the script translate wrote is the reviewed plan too
    assert digest_of(home / "out" / "opentrons-ot2.py") == record.final.sequence.digest()


def test_export_run_refuses_another_platform_and_an_unreleased_run(home):
    run_id = translate(home, (DATA / "fig5_protocol.txt").read_text(encoding="utf-8"),
                       DATA / "fig5_layout.csv")
    other = runner.invoke(app, ["export", "--run", run_id, "-p", "opentrons-flex", "-o",
                                str(home / "x.py"), "--no-verify"])
    assert other.exit_code != 0 and "reviewed for opentrons-ot2" in other.output
    store = RunStore(home / "home" / "runs.sqlite")
    record = store.get_run(run_id)
    record.passed, record.verification = False, None
    store.save_run(record)
    refused = runner.invoke(app, ["export", "--run", run_id, "-o", str(home / "y.py"),
                                  "--no-verify"])
    assert refused.exit_code != 0
    assert f"run {run_id} is REFUSED" in refused.output
    assert len(refused.output.strip().splitlines()) == 1
    assert not (home / "y.py").exists()


def test_a_structured_export_states_its_outcome_and_pauses(tmp_path):
    out = tmp_path / "fig5.py"
    result = runner.invoke(app, ["export", str(EXAMPLES / "fig5_structured.json"), "-l",
                                 str(EXAMPLES / "fig5_layout.csv"), "-o", str(out),
                                 "--no-verify"])
    assert result.exit_code == 0, result.output
    text = out.read_text(encoding="utf-8")
    # a hand-made structured file carries no run's outcome: the header says it is unknown
    # rather than "VERIFIED" (review23 F11 read that as the run's own)
    outcome = next(line for line in text.splitlines() if "Outcome:" in line)
    assert "Outcome: source run unknown, so NOT known to be verified: plateflow's checks " \
        "without the source text find no error or warning" in outcome
    assert "VERIFIED" not in outcome.replace("NOT known to be verified", "")
    assert re.search(r"The run pauses \d+ time\(s\) for the user \(.*lid at \d+ of them", text)


# A kinetic assay of our own whose start, on the OT-2, is longer than the read interval:
# NEEDS REVIEW, so translate writes it to out/unverified/.
KINETIC = ("Kinetic enzyme assay.\n1. Add 20 uL of enzyme to each well as in the layout.\n"
           "2. Incubate 10 min at 25 C.\n3. Add 10 uL of substrate to all wells as fast as "
           "possible.\n4. Immediately read fluorescence (excitation 358 nm, emission 455 nm) "
           "every 30 s for 10 min at 25 C.\n")


def _outcome_line(home: Path, structured: Path) -> str:
    out = home / "s.py"
    result = runner.invoke(app, ["export", str(structured), "-l", str(home / "layout.csv"),
                                 "-o", str(out), "--no-verify"])
    assert result.exit_code == 0, result.output
    return next(line for line in out.read_text(encoding="utf-8").splitlines()
                if "Outcome:" in line)


def test_a_structured_file_of_an_unverified_run_exports_as_not_verified(home):
    layout = home / "layout.csv"
    layout.write_text("well,role,sample\n" + "".join(
        f"{r}{c},sample,s{r}{c}\n" for r in "ABCDEFGH" for c in range(1, 13)), "utf-8")
    run_id = translate(home, KINETIC, layout)
    structured = home / "out" / "unverified" / "structured.json"
    assert structured.exists() and not (home / "out" / "structured.json").exists()
    line = _outcome_line(home, structured)
    assert f"Outcome: NOT VERIFIED: the source is run {run_id} (NEEDS REVIEW, run.json " \
        "beside the file), which was not released" in line
    assert f"plateflow runs approve {run_id}" in line
    # the same file moved out of its run's folder: the plan's own checks speak (its start
    # is longer than the read interval on this robot too), never VERIFIED
    alone = home / "alone.json"
    alone.write_text(structured.read_text("utf-8"), "utf-8")
    assert "Outcome: NEEDS REVIEW (1 warning; first: warning [plan.reaction_start]" in \
        _outcome_line(home, alone)


def test_a_structured_file_of_a_verified_run_names_that_run(home):
    layout = home / "layout.csv"
    layout.write_text((DATA / "fig5_layout.csv").read_text("utf-8"), "utf-8")
    run_id = translate(home, (DATA / "fig5_protocol.txt").read_text(encoding="utf-8"), layout)
    structured = home / "out" / "structured.json"
    if not structured.exists():
        pytest.skip("fig5 is not VERIFIED on the OT-2 at this commit")
    line = _outcome_line(home, structured)
    assert f"VERIFIED (plateflow's checks without the source text); the source is run " \
        f"{run_id} (VERIFIED, run.json beside the file)" in line


def test_a_structured_export_of_a_refused_plan_writes_nothing(tmp_path):
    structured = tmp_path / "s.json"
    # A read of washed, empty wells measures nothing: the generic assay checks refuse it.
    structured.write_text('{"instrument": [{"op": "dispense", "reagent": "dye", "volume_ul": '
                          '100}, {"op": "wash", "volume_ul": 200}, {"op": "read", '
                          '"wavelength_nm": 450}]}')
    out = tmp_path / "x.py"
    result = runner.invoke(app, ["export", str(structured), "-o", str(out), "--no-verify"])
    assert result.exit_code != 0
    assert "refuse this plan, so no script is written: REFUSED" in result.output
    assert not out.exists()


@pytest.mark.parametrize("pauses, expected", [
    ([], "The run does not pause for the user."),
    (["Put the lid on the plate.", "Take the lid off the plate. Then: Read the plate on your "
      "plate reader: absorbance at 450 nm."],
     "The run pauses 2 time(s) for the user (lid at 2 of them, read at 1 of them)."),
    (["Load TMB into reagent reservoir A2 (position 3) now", "Move the plate to: bench."],
     "The run pauses 2 time(s) for the user (reagent load at 1 of them, plate move at 1 of "
     "them)."),
])
def test_the_pause_line_counts_each_kind(pauses, expected):
    assert pause_line(pauses) == expected


def test_the_pause_line_counts_plate_moves_by_hand():
    assert pause_line(["Put the lid on the plate."], ["Take the plate off the robot."]) == (
        "The run pauses 2 time(s) for the user (plate move by hand at 1 of them, lid at 1 of "
        "them).")
