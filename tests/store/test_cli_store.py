"""`--store URL`, `$PLATEFLOW_STORE` and `[store] url`: the CLI on either database."""

from __future__ import annotations

from pathlib import Path

import pytest
from records import make_record, save
from typer.testing import CliRunner

from plateflow.cli.main import app
from plateflow.store import RunStore, default_store_url

runner = CliRunner()
REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path / "home"))
    for key in ("PLATEFLOW_CONFIG", "PLATEFLOW_STORE"):
        monkeypatch.delenv(key, raising=False)
    return tmp_path / "home"


def invoke(*args: str):
    return runner.invoke(app, list(args), catch_exceptions=False)


def test_runs_list_show_and_approve_on_the_given_store(home, store_url: str) -> None:
    save(RunStore(store_url), make_record("20260601-090000-clirun"))
    listed = invoke("runs", "list", "--store", store_url)
    assert listed.exit_code == 0, listed.output
    assert "20260601-090000-clirun" in listed.stdout
    shown = invoke("runs", "show", "20260601-09", "--store", store_url)
    assert shown.exit_code == 0 and "20260601-090000-clirun" in shown.stdout
    approved = invoke("runs", "approve", "20260601-090000-clirun", "--by", "M. Chen",
                      "--store", store_url)
    assert approved.exit_code == 0, approved.output
    assert [a.approver for a in RunStore(store_url).approvals("20260601-090000-clirun")] == \
        ["M. Chen"]


def test_the_environment_then_the_config_choose_the_store(home, tmp_path, monkeypatch,
                                                          store_url: str) -> None:
    save(RunStore(store_url), make_record("20260602-090000-envrun"))
    config = tmp_path / "config.toml"
    config.write_text(f'[store]\nurl = "{store_url}"\n', encoding="utf-8")
    monkeypatch.setenv("PLATEFLOW_CONFIG", str(config))
    assert str(default_store_url()) == store_url
    by_config = invoke("runs", "list")
    assert by_config.exit_code == 0 and "20260602-090000-envrun" in by_config.stdout
    other = tmp_path / "other.sqlite"
    monkeypatch.setenv("PLATEFLOW_STORE", str(other))  # the environment beats the config
    assert default_store_url() == str(other)
    RunStore()
    assert other.exists()
    assert "20260602-090000-envrun" not in invoke("runs", "list").stdout
    # --store beats both
    assert "20260602-090000-envrun" in invoke("runs", "list", "--store", store_url).stdout


def test_translate_saves_into_a_store_url(home, tmp_path, store_url: str) -> None:
    out = tmp_path / "out"
    result = invoke("translate", str(REPO / "examples" / "bradford.txt"), "--layout",
                    str(REPO / "examples" / "bradford_layout.csv"), "--store", store_url,
                    "-o", str(out))
    assert result.exit_code == 0, result.output
    (summary,) = RunStore(store_url).list_runs()
    assert summary.passed and f"run {summary.id} saved in" in result.stdout
    assert RunStore(store_url).get_run(summary.id).protocol_name == "bradford.txt"


@pytest.mark.parametrize(("store", "words"), [
    ("mysql://lab@db/plateflow", "scheme 'mysql' is not supported"),
    ("ftp://files.example/runs.sqlite", "scheme 'ftp' is not supported"),
    ("sqlite://", "names no file"),
])
def test_a_store_url_that_cannot_work_is_one_line(home, store, words) -> None:
    result = invoke("runs", "list", "--store", store)
    assert result.exit_code != 0
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert len(lines) == 1 and words in lines[0] and "Traceback" not in result.output


def test_an_unreachable_server_is_named_without_its_password(home) -> None:
    pytest.importorskip("psycopg")
    result = invoke("runs", "list", "--store",
                    "postgresql://lab:hunter2@127.0.0.1:9/plateflow?connect_timeout=2")
    assert result.exit_code != 0 and "hunter2" not in result.output
    assert "postgresql://lab:***@127.0.0.1:9/plateflow" in result.output
    assert "check the server is running" in result.output
