"""plateflow eval / report as a user runs them: resume after SIGKILL, dev-set score, errors."""

from __future__ import annotations

import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from plateflow.evaluation.sweep import ARTIFACT
from plateflow.store import RunStore

# the entry point itself (python -m plateflow.cli.main would load main.py twice)
CLI = [sys.executable, "-c", "from plateflow.cli.main import app; app()"]
EVAL = [*CLI, "eval"]


def _eval_keys(store_path: Path) -> dict[str, list[str]]:
    """Combination key -> ids of the runs carrying an eval artifact for it."""
    if not store_path.exists():
        return {}
    store = RunStore(store_path)
    keys: dict[str, list[str]] = {}
    for run in store.list_runs(limit=100_000):
        for artifact in store.artifacts(run.id, ARTIFACT):
            keys.setdefault(artifact.data["key"], []).append(run.id)
    return keys


def test_sigkill_halfway_then_rerun_finishes_without_recomputing(bundled: Path,
                                                                  tmp_path: Path):
    pytest.importorskip("matplotlib", reason="the report needs pip install -e '.[analysis]'")
    store_path, out = tmp_path / "runs.sqlite", tmp_path / "out"
    args = [*EVAL, str(bundled), "--parser", "rules", "--validator", "rules", "--store",
            str(store_path), "--out", str(out), "--quiet"]
    total = len(list(bundled.glob("*.txt")))
    process = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    finished: dict[str, list[str]] = {}
    try:
        while time.monotonic() < deadline and process.poll() is None:
            finished = _eval_keys(store_path)
            if len(finished) >= 3:
                break
            time.sleep(0.02)
        assert process.poll() is None, "the sweep ended before it could be killed"
        os.kill(process.pid, signal.SIGKILL)
    finally:
        process.wait(timeout=30)
    assert process.returncode == -signal.SIGKILL
    finished = _eval_keys(store_path)  # what was stored when it died
    assert 3 <= len(finished) < total
    assert not (out / "results.json").exists()  # killed before writing anything half-done

    rerun = subprocess.run(args[:-1], capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr
    assert f"{len(finished)} already done" in rerun.stderr
    after = _eval_keys(store_path)
    assert len(after) == total
    for key, runs in finished.items():
        assert after[key] == runs, f"{key} was computed again"
    # no finished case got a second run at all
    store = RunStore(store_path)
    for key in finished:
        case_id = key.split("|")[2]
        text = (bundled / f"{case_id}.txt").read_text(encoding="utf-8-sig")
        digest = hashlib.sha256(text.encode("utf-8")).hexdigest()
        assert len(store.list_runs(limit=100, protocol_sha256=digest)) == 1
    results = json.loads((out / "results.json").read_text())
    assert len(results["rows"]) == total
    for name in ("report.md", "report.html", "fig7_accuracy_per_attempt.png",
                 "fig8_pass_decomposition.png", "fig9_accuracy_latency.png"):
        assert (out / name).stat().st_size > 0


def test_format_score_on_dev_set_matches_plateflow_score(shared_dev: Path, tmp_path: Path):
    out = tmp_path / "out"
    run = subprocess.run([*EVAL, str(shared_dev), "--parser", "rules", "--validator", "rules",
                          "--store", str(tmp_path / "runs.sqlite"), "--out", str(out), "-q",
                          "--no-report"], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    rows = json.loads((out / "results.json").read_text())["rows"]
    ours = {r["case"]: r["attempts"][0]["accuracy"]["format_score"] for r in rows}
    score = subprocess.run([*CLI, "score",
                            str(shared_dev), "--parser", "rules", "--json"],
                           capture_output=True, text=True, timeout=600)
    assert score.returncode == 0, score.stderr
    theirs = {c["case"]: c["score"] for c in json.loads(score.stdout)["cases"]}
    assert ours and set(ours) <= set(theirs)
    for case, value in ours.items():
        assert value == pytest.approx(theirs[case], abs=1e-9), case
    mean = sum(ours.values()) / len(ours)
    assert mean == pytest.approx(sum(theirs[c] for c in ours) / len(ours), abs=1e-9)


@pytest.mark.parametrize(("extra", "message"), [
    (["--parser", "bogus:"], "spec"),
    (["--attempts", "0"], "--attempts"),
    (["--case", "no-such-case"], "unknown case id"),
    (["--mapping", "direct"], "direct"),
])
def test_bad_arguments_give_one_line_errors(bundled: Path, tmp_path: Path, extra, message):
    run = subprocess.run([*EVAL, str(bundled), "--store", str(tmp_path / "s.sqlite"),
                          "--out", str(tmp_path / "o"), *extra],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode != 0
    assert "Traceback" not in run.stderr
    assert message in run.stderr


def test_missing_folders_are_clear_errors(tmp_path: Path):
    run = subprocess.run([*EVAL, str(tmp_path / "nowhere")], capture_output=True, text=True,
                         timeout=120)
    assert run.returncode != 0 and "does not exist" in run.stderr
    report = subprocess.run([*CLI, "report",
                             str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert report.returncode != 0 and "results.json" in report.stderr
    assert "Traceback" not in report.stderr
