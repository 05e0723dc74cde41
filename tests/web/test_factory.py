"""The app factory several server processes start from (`serve --processes`, uvicorn)."""

from __future__ import annotations

import pytest

from plateflow.errors import InputError
from plateflow.web.factory import ENV, app_from_env, settings_env


def test_each_process_builds_the_app_serve_described(tmp_path, monkeypatch, store_url) -> None:
    monkeypatch.delenv("PLATEFLOW_CONFIG", raising=False)
    monkeypatch.setenv(ENV, settings_env(store_path=store_url, platform="bioforge",
                                         max_jobs=3, per_client=4, max_queue=9,
                                         allowed_hosts=["127.0.0.1"], models=None))
    app = app_from_env()
    assert app.state.settings.store_path == store_url and app.state.settings.max_jobs == 3
    jobs = app.state.jobs
    assert (jobs.max_workers, jobs.per_client, jobs.max_queue) == (3, 4, 9)
    assert jobs._store.dialect == ("postgresql" if "://" in store_url else "sqlite")
    jobs.shutdown()


@pytest.mark.parametrize(("raw", "words"), [
    ("{not json", "is not JSON"),
    ("[1, 2]", "must be a JSON object"),
    ('{"store_path": null, "port": 80}', "unknown settings ['port']"),
])
def test_a_bad_settings_variable_is_one_clear_error(monkeypatch, raw, words) -> None:
    monkeypatch.setenv(ENV, raw)
    with pytest.raises(InputError, match=words.replace("[", r"\[").replace("]", r"\]")):
        app_from_env()


def test_serve_refuses_to_pass_an_unknown_setting() -> None:
    with pytest.raises(ValueError, match="not create_app settings"):
        settings_env(port=80)
