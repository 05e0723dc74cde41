"""The translate and runs commands, run in process through the real CLI."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest
from llm_http_fakes import FakeChatServer
from typer.testing import CliRunner

from plateflow.cli.main import app
from plateflow.store import RunStore

runner = CliRunner()


@pytest.fixture
def env(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path / "home"))
    monkeypatch.delenv("PLATEFLOW_CONFIG", raising=False)
    config = tmp_path / "config.toml"
    config.write_text("[client]\nretries = 1\nbackoff_s = 0\nschema_repairs = 1\n")
    return tmp_path


def invoke(*args: str):
    return runner.invoke(app, list(args), catch_exceptions=False)


def files(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir() if p.is_file()}


def test_offline_translate_writes_verified_outputs(env, fig5_text) -> None:
    protocol = env / "p.txt"
    protocol.write_text(fig5_text)
    layout = Path(__file__).parent / "data" / "fig5_layout.csv"
    out = env / "out"
    result = invoke("translate", str(protocol), "--layout", str(layout), "-o", str(out))
    assert result.exit_code == 0, result.output
    assert "VERIFIED (1st pass)" in result.stdout
    assert {"structured.json", "structured.txt", "commands.json", "commands.txt",
            "validation.json", "bom.json", "bom.txt", "run.json"} <= files(out)
    assert not (out / "unverified").exists()
    manifest = json.loads((out / "run.json").read_text())
    assert manifest["verified"] is True and manifest["outcome"] == "1st pass"
    trace = (out / "commands.txt").read_text()
    assert "VERIFIED" in trace and "Rule assignment" in trace and "2.3 wash" in trace
    assert "<INSTRUMENT>" in (out / "structured.txt").read_text()
    assert "Position  Where" in (out / "bom.txt").read_text()
    # the run is in the default store ($PLATEFLOW_HOME)
    runs = RunStore(env / "home" / "runs.sqlite").list_runs()
    assert [r.id for r in runs] == [manifest["run_id"]]


def test_a_failing_run_is_written_as_not_verified(env, fig5_text) -> None:
    out = env / "out"
    out.mkdir()
    (out / "commands.json").write_text("{}")  # left over from an earlier verified run
    protocol = env / "p.txt"
    protocol.write_text(fig5_text.replace("Add 100 µL", "Add 500 µL"))  # > a 360 µL well
    result = invoke("translate", str(protocol), "-o", str(out), "--no-store")
    assert result.exit_code == 1
    assert "NOT VERIFIED" in result.stdout and "360" in result.stdout
    assert not (out / "commands.json").exists()  # nothing unverified looks releasable
    unverified = out / "unverified"
    assert {"NOT_VERIFIED.txt", "validation.json", "run.json"} <= files(unverified)
    report = json.loads((unverified / "validation.json").read_text())
    assert report["passed"] is False and report["attempts"][0]["failed_stage"] == "compile"


def test_llm_parser_over_http_corrects_itself(env, fig5_text, fig5_truth) -> None:
    flawed = copy.deepcopy(fig5_truth)
    flawed["instrument"][3]["duration_s"] = 600
    protocol = env / "p.txt"
    protocol.write_text(fig5_text)
    store = env / "runs.sqlite"
    with FakeChatServer([flawed, fig5_truth]) as server:
        result = invoke("translate", str(protocol), "--parser",
                        f"openai-compatible:{server.url}#scripted", "--config",
                        str(env / "config.toml"), "--store", str(store), "-o",
                        str(env / "out"))
        bodies = server.bodies
    assert result.exit_code == 0, result.output
    assert "VERIFIED (2nd pass)" in result.stdout and "duration_s" in result.stdout
    assert len(bodies) == 2 and "<review>" in bodies[1]["messages"][-1]["content"]
    run_id = RunStore(store).list_runs()[0].id

    listed = invoke("runs", "list", "--store", str(store))
    assert run_id in listed.stdout and "2nd pass" in listed.stdout
    shown = invoke("runs", "show", run_id[:12], "--store", str(store), "--calls")
    assert shown.exit_code == 0 and "snapshot=scripted-server" in shown.stdout
    assert "set duration_s to 7200" in shown.stdout and "call parse" in shown.stdout
    as_json = json.loads(invoke("runs", "show", run_id, "--store", str(store),
                                "--json").stdout)
    assert as_json["outcome"] == "2nd pass" and len(as_json["attempts"]) == 2
    again = env / "again"
    exported = invoke("runs", "export", run_id, "--store", str(store), "-o", str(again))
    assert exported.exit_code == 0
    assert json.loads((again / "commands.json").read_text()) == \
        json.loads((env / "out" / "commands.json").read_text())
    assert json.loads((again / "record.json").read_text())["id"] == run_id
    approved = invoke("runs", "approve", run_id, "--by", "J. Doe", "--store", str(store))
    assert "approved by J. Doe" in approved.stdout


@pytest.mark.parametrize(("args", "message"), [
    (["--parser", "gpt-4"], "unknown model spec"),
    (["--attempts", "0"], "between 1 and 10"),
    (["--mapping", "magic"], "rules or direct"),
    (["--parser", "openai-compatible:{url}#m", "--validator",
      "openai-compatible:{url}#m"], "same model as the parser"),
    (["--platform", "no-such-robot"], "unknown platform"),
])
def test_bad_options_fail_with_a_message(env, fig5_text, args, message) -> None:
    protocol = env / "p.txt"
    protocol.write_text(fig5_text)
    with FakeChatServer([]) as server:  # reachable, so the option check is what refuses
        result = invoke("translate", str(protocol), "--no-store",
                        *[a.format(url=server.url) for a in args])
    assert result.exit_code == 2 and message in result.output
    assert "Traceback" not in result.output


def test_bad_input_files(env) -> None:
    empty = env / "empty.txt"
    empty.write_text("  \n")
    assert "is empty" in invoke("translate", str(empty), "--no-store").output
    binary = env / "b.txt"
    binary.write_bytes(b"\x00\x01\x02")
    assert "binary" in invoke("translate", str(binary), "--no-store").output
    missing = invoke("translate", str(env / "none.txt"), "--no-store")
    assert missing.exit_code == 2 and "does not exist" in missing.output
    nothing = env / "n.txt"
    nothing.write_text("The weather is nice today and the cat sleeps.")
    result = invoke("translate", str(nothing), "--no-store", "-o", str(env / "o"))
    assert result.exit_code == 1 and "NOT VERIFIED" in result.stdout
    assert "Traceback" not in result.output


def test_runs_commands_on_a_missing_store_or_run(env) -> None:
    result = invoke("runs", "list", "--store", str(env / "nope.sqlite"))
    assert result.exit_code == 2 and "does not exist" in result.output
    store = env / "runs.sqlite"
    RunStore(store)
    assert "no runs yet" in invoke("runs", "list", "--store", str(store)).stdout
    shown = invoke("runs", "show", "zzz", "--store", str(store))
    assert shown.exit_code == 2 and "no run 'zzz'" in shown.output
