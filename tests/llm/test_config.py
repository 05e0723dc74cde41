"""Configuration: TOML file, precedence, keys from the environment, keys never shown."""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.agents.config import AgentConfig, load_config
from plateflow.errors import InputError

SECRET = "sk-test-must-never-appear-0123456789"


def _write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def test_defaults_without_a_file(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.delenv("PLATEFLOW_CONFIG", raising=False)
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path))  # no config.toml there
    config = load_config()
    assert config.source == "defaults"
    assert config.call.temperature == 0.0 and config.client.retries == 2
    # A server that never answers is given up on in under a minute, all tries included.
    assert config.client.call_budget_s < 60 and config.client.connect_timeout_s <= 5


def test_file_values_and_precedence(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    _write(home / "config.toml", "[call]\nseed = 1\n")
    env_file = _write(tmp_path / "env.toml", "[call]\nseed = 2\ntemperature = 0.7\n"
                      "[client]\nretries = 5\nmin_interval_s = 0.5\n"
                      '[prices."openai:gpt-4.1"]\ninput = 2.0\noutput = 8.0\n')
    explicit = _write(tmp_path / "explicit.toml", "[call]\nseed = 3\n")
    monkeypatch.setenv("PLATEFLOW_HOME", str(home))
    monkeypatch.delenv("PLATEFLOW_CONFIG", raising=False)
    assert load_config().call.seed == 1
    monkeypatch.setenv("PLATEFLOW_CONFIG", str(env_file))
    config = load_config()
    assert (config.call.seed, config.call.temperature, config.client.retries) == (2, 0.7, 5)
    assert config.price("openai:gpt-4.1").output == 8.0  # type: ignore[union-attr]
    assert load_config(explicit).call.seed == 3


@pytest.mark.parametrize(("text", "hint"), [
    ("[call\nseed=1", "not valid TOML"),
    ("[call]\ntemperature = 9\n", "call.temperature"),
    ("[client]\nretries = -1\n", "client.retries"),
    ("[calls]\nseed = 1\n", "calls"),
])
def test_bad_config_names_the_key(tmp_path: Path, text: str, hint: str) -> None:
    with pytest.raises(InputError) as info:
        load_config(_write(tmp_path / "c.toml", text))
    assert hint in str(info.value)


def test_missing_explicit_file(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="does not exist"):
        load_config(tmp_path / "nope.toml")


def test_keys_environment_first_and_never_shown(monkeypatch: pytest.MonkeyPatch,
                                                tmp_path: Path) -> None:
    config = load_config(_write(tmp_path / "k.toml", f'[keys]\nopenai = "{SECRET}"\n'))
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    assert config.api_key("openai") == SECRET
    for shown in (repr(config), str(config), config.model_dump_json(), str(config.public())):
        assert SECRET not in shown
    monkeypatch.setenv("OPENAI_API_KEY", "from-env")
    assert config.api_key("openai") == "from-env"
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)
    assert AgentConfig().api_key("anthropic") is None


def test_bad_key_value_is_not_echoed(tmp_path: Path) -> None:
    with pytest.raises(InputError) as info:
        load_config(_write(tmp_path / "k.toml", f'[keys]\nopenai = ["{SECRET}"]\n'))
    assert SECRET not in str(info.value)
