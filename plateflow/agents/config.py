"""Model-call configuration: sampling parameters, client policy, prices and API keys.

Everything that must be identical across models in a sweep (temperature, top-p, max
tokens, seed, timeout, retries, backoff, rate limit) is configuration, read from one
TOML file, never from per-model code.  The file is, in order of precedence: the path
given to :func:`load_config`, ``$PLATEFLOW_CONFIG``, ``$PLATEFLOW_HOME/config.toml``,
``~/.plateflow/config.toml``; without one the defaults below apply.

Example::

    [call]
    temperature = 0.0
    top_p = 1.0
    max_tokens = 4096
    seed = 7

    [client]
    timeout_s = 45         # read timeout: longest wait for the server's answer
    connect_timeout_s = 5  # an unreachable server is given up on this fast
    budget_s = 55          # the whole call, retries included, never takes longer
                           # (default 55; all tries in full if timeout_s/retries is set)
    retries = 2            # extra tries after the first, on timeouts, 429 and 5xx
    backoff_s = 2.0        # first wait; doubles each retry, capped by backoff_max_s
    backoff_max_s = 30
    min_interval_s = 1.0   # rate limit: at least this long between calls to one endpoint
    schema_repairs = 2     # times a reply failing the schema is sent back to the model

    [keys]                 # optional; the environment wins (OPENAI_API_KEY, ANTHROPIC_API_KEY)
    openai = "sk-..."
    openai_compatible = "..."                       # sent only to this URL:
    openai_compatible_url = "http://127.0.0.1:8080/v1"

    [server]               # plateflow serve: the only model specs the web app accepts
    models = ["openai:gpt-4.1", "openai-compatible:http://127.0.0.1:8080/v1#qwen2.5"]

    [prices."openai:gpt-4.1"]   # USD per million tokens, for cost estimates
    input = 2.0
    output = 8.0

API keys come from the environment (``OPENAI_API_KEY``, ``ANTHROPIC_API_KEY``,
``OPENAI_COMPATIBLE_API_KEY``) or the ``[keys]`` table, never from the command line.
They are held as secrets: no dump, repr or log of a config shows them, and every key
handed out is remembered by :mod:`plateflow.agents.redact` so no error text carries it.
A key for an OpenAI-compatible server is bound to one URL (``OPENAI_COMPATIBLE_BASE_URL``
or ``[keys] openai_compatible_url``): a spec naming any other URL is sent no key.
"""

from __future__ import annotations

import os
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field, SecretStr, ValidationError

from plateflow.agents.redact import remember_secret
from plateflow.errors import InputError, problem_message
from plateflow.model.empty import empty_dict, empty_list


class CallParams(BaseModel):
    """Sampling parameters sent with every model call (``None`` = do not send)."""

    model_config = ConfigDict(extra="forbid")

    temperature: float | None = Field(default=0.0, ge=0, le=2)
    top_p: float | None = Field(default=1.0, gt=0, le=1)
    max_tokens: int = Field(default=4096, ge=1)
    seed: int | None = 0


DEFAULT_BUDGET_S = 55.0
"""A model call (all its tries) gives up within this by default: under a minute."""


class ClientPolicy(BaseModel):
    """How calls are made: timeout, bounded retries with backoff, rate limit, repairs."""

    model_config = ConfigDict(extra="forbid")

    timeout_s: float = Field(default=45.0, gt=0, description="Read timeout (seconds).")
    connect_timeout_s: float = Field(default=5.0, gt=0, description="Connect timeout.")
    budget_s: float | None = Field(default=None, gt=0, description=(
        "Most seconds one model call may take, all its retries included: a server that "
        "never answers is given up on within this. Default: 55 s, or all the tries in "
        "full when timeout_s or retries is set."))
    retries: int = Field(default=2, ge=0, le=10)
    backoff_s: float = Field(default=2.0, ge=0)
    backoff_max_s: float = Field(default=30.0, ge=0)
    min_interval_s: float = Field(default=0.0, ge=0)
    schema_repairs: int = Field(default=2, ge=0, le=5)

    @property
    def call_budget_s(self) -> float:
        """The budget in force: ``budget_s`` if given; else 55 s with the default timeouts,
        or every configured try in full when ``timeout_s`` or ``retries`` was set (an
        operator who asks for 4 tries of 240 s gets them)."""
        if self.budget_s is not None:
            return self.budget_s
        if self.model_fields_set & {"timeout_s", "connect_timeout_s", "retries"}:
            waits = sum(min(self.backoff_s * 2 ** n, self.backoff_max_s)
                        for n in range(self.retries))
            return (self.retries + 1) * (self.timeout_s + self.connect_timeout_s) + waits
        return DEFAULT_BUDGET_S


class Price(BaseModel):
    """USD per million tokens."""

    # defer_build: an offline translate never validates this model; it is built on first
    # use, not at import (issue 15)
    model_config = ConfigDict(extra="forbid", defer_build=True)

    input: float = Field(ge=0)
    output: float = Field(ge=0)


class Keys(BaseModel):
    model_config = ConfigDict(extra="forbid")

    openai: SecretStr | None = None
    anthropic: SecretStr | None = None
    openai_compatible: SecretStr | None = None
    openai_compatible_url: str | None = Field(
        default=None, description="The one URL the openai_compatible key is sent to.")


class ServerSettings(BaseModel):
    """``[server]``: what ``plateflow serve`` offers and admits (see plateflow.web)."""

    model_config = ConfigDict(extra="forbid")

    models: list[str] = Field(default_factory=empty_list, description=(
        "Model specs the web app accepts for parser and validator ('rules' always)."))
    max_queue: int | None = Field(default=None, ge=0, le=1000)
    per_client: int | None = Field(default=None, ge=1, le=100)


class StoreSettings(BaseModel):
    """``[store]``: where runs are kept (read by :mod:`plateflow.store.location`)."""

    model_config = ConfigDict(extra="forbid")

    url: str | None = Field(default=None, description=(
        "Run store: a SQLite path, sqlite:///PATH or postgresql://USER@HOST/DB."))


_KEY_ENV = {
    "openai": "OPENAI_API_KEY",
    "anthropic": "ANTHROPIC_API_KEY",
    "openai-compatible": "OPENAI_COMPATIBLE_API_KEY",
}
_COMPATIBLE_URL_ENV = "OPENAI_COMPATIBLE_BASE_URL"


def _same_url(a: str | None, b: str | None) -> bool:
    """Two base URLs name the same endpoint (case of scheme and host, trailing slash)."""
    if not a or not b:
        return False
    from urllib.parse import urlsplit

    pa, pb = urlsplit(a.strip()), urlsplit(b.strip())
    return (pa.scheme.lower(), (pa.netloc or "").lower(), pa.path.rstrip("/")) == \
        (pb.scheme.lower(), (pb.netloc or "").lower(), pb.path.rstrip("/"))


class AgentConfig(BaseModel):
    """The whole configuration; :meth:`public` is what provenance records."""

    model_config = ConfigDict(extra="forbid")

    call: CallParams = Field(default_factory=CallParams)
    client: ClientPolicy = Field(default_factory=ClientPolicy)
    prices: dict[str, Price] = Field(default_factory=empty_dict)
    server: ServerSettings = Field(default_factory=ServerSettings, exclude=True)
    store: StoreSettings = Field(default_factory=StoreSettings, exclude=True)
    keys: Keys = Field(default_factory=Keys, exclude=True, repr=False)
    source: str = Field(default="defaults", description="The file this came from.")

    def api_key(self, kind: str, base_url: str | None = None) -> str | None:
        """The key for a provider kind: environment first, then the config file.

        For ``openai-compatible`` the key is returned only when ``base_url`` is the URL
        the key is bound to (a request-chosen URL never receives it); see
        :meth:`key_url`.
        """
        key = self._raw_key(kind)
        if key and kind == "openai-compatible" and not _same_url(base_url, self.key_url()):
            return None
        remember_secret(key)
        return key

    def has_key(self, kind: str) -> bool:
        """Whether a key for ``kind`` is configured at all (the key itself stays here)."""
        key = self._raw_key(kind)
        remember_secret(key)
        return bool(key)

    def key_url(self) -> str | None:
        """The URL the OpenAI-compatible key is bound to, if any."""
        url = os.environ.get(_COMPATIBLE_URL_ENV, "").strip() or self.keys.openai_compatible_url
        return url.strip() if url else None

    def _raw_key(self, kind: str) -> str | None:
        env = _KEY_ENV.get(kind)
        if env and os.environ.get(env, "").strip():
            return os.environ[env].strip()
        secret = getattr(self.keys, kind.replace("-", "_"), None)
        return secret.get_secret_value() if isinstance(secret, SecretStr) else None

    def price(self, spec: str) -> Price | None:
        return self.prices.get(spec)

    def public(self) -> dict:
        """Call parameters and policy for the run record (no keys)."""
        return {
            "call": self.call.model_dump(),
            "client": self.client.model_dump(),
            "source": self.source,
        }


def config_path(explicit: str | Path | None = None) -> Path | None:
    """The config file that applies, or ``None`` when only defaults apply."""
    if explicit:
        return Path(explicit)
    if os.environ.get("PLATEFLOW_CONFIG"):
        return Path(os.environ["PLATEFLOW_CONFIG"])
    if os.environ.get("PLATEFLOW_HOME"):
        candidate = Path(os.environ["PLATEFLOW_HOME"]) / "config.toml"
        return candidate if candidate.exists() else None
    candidate = Path.home() / ".plateflow" / "config.toml"
    return candidate if candidate.exists() else None


def load_config(path: str | Path | None = None) -> AgentConfig:
    """Read the configuration; raises :class:`InputError` naming the bad key or line."""
    file = config_path(path)
    if file is None:
        return AgentConfig()
    if not file.is_file():
        raise InputError(f"config file {file} does not exist (check --config or $PLATEFLOW_CONFIG)")
    import tomllib  # only where there is a file: its patterns cost every other start

    try:
        data = tomllib.loads(file.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"config file {file} is not valid TOML: {exc}") from None
    except UnicodeDecodeError:
        raise InputError(f"config file {file} is not UTF-8 text") from None
    try:
        return AgentConfig.model_validate({**data, "source": str(file)})
    except ValidationError as exc:
        problem = exc.errors()[0]
        where = ".".join(str(p) for p in problem["loc"])
        # Never echo the offending value: it may be a key.
        raise InputError(f"config file {file}: [{where}] {problem_message(problem)}") from None
