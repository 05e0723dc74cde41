"""CLI: plateflow serve — the web app (protocol chat, plate-layout editor, review, runs)."""

from __future__ import annotations

import ipaddress
import socket
from pathlib import Path

import typer

from plateflow.cli.common import guarded
from plateflow.cli.main import app
from plateflow.errors import InputError

LOOPBACK_NAMES = ["127.0.0.1", "localhost", "::1", "[::1]"]


def _is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def _free_port(host: str) -> int:
    # Pick the port here so the URL printed below is the real one.
    family = socket.AF_INET6 if ":" in host.strip("[]") else socket.AF_INET
    with socket.socket(family) as sock:
        sock.bind((host.strip("[]"), 0))
        return int(sock.getsockname()[1])


KEEP_ALIVE_S = 75
"""Seconds uvicorn keeps an idle connection open (longer than any client's or proxy's)."""


@app.command()
@guarded
def serve(
    host: str = typer.Option("127.0.0.1", help="Address to bind; any but loopback needs "
                             "accounts (login, roles): see 'plateflow users'."),
    port: int = typer.Option(8000, min=0, max=65535, help="TCP port (0 picks a free one)."),
    store: str | None = typer.Option(None, "--store", help="Run store: a SQLite file or "
                                      "postgresql://USER@HOST/DB (default: $PLATEFLOW_STORE, "
                                      "[store] url, $PLATEFLOW_HOME/runs.sqlite)."),
    platform: str = typer.Option("bioforge", help="Platform id or YAML file for the compiler."),
    model: list[str] = typer.Option(
        [], "--model", "-m", help="A model spec the page may use as parser or validator "
        "(repeat for more). Only these (and rules) are accepted. Default: "
        "$PLATEFLOW_SERVE_MODELS (comma-separated), then [server] models in the config "
        "file, then openai:gpt-4.1 / anthropic:claude-sonnet-4-6 if their key is set."),
    workers: int = typer.Option(2, "--workers", min=1, max=32,
                                help="Translations run at once per server process (one "
                                "worker process each)."),
    processes: int = typer.Option(1, "--processes", min=1, max=32,
                                  help="Server processes (uvicorn workers) sharing the store; "
                                  "more than 1 wants a PostgreSQL store (see docs/deploy.md)."),
    max_queue: int | None = typer.Option(None, "--max-queue", min=0, max=1000,
                                         help="Translations that may wait (default 8); "
                                         "more get HTTP 503."),
    per_client: int | None = typer.Option(None, "--per-client", min=1, max=100,
                                          help="Unfinished translations per client address "
                                          "(default 2); more get HTTP 429."),
    config: Path | None = typer.Option(None, "--config", help="Model config (TOML). Default: "
                                       "$PLATEFLOW_CONFIG or ~/.plateflow/config.toml."),
    log_level: str = typer.Option("warning", help="uvicorn log level."),
    accounts: bool | None = typer.Option(
        None, "--accounts/--no-accounts", help="Require login (accounts of the run store). "
        "Default: on for any address but loopback, where it cannot be turned off."),
    cookie_secure: bool | None = typer.Option(
        None, "--cookie-secure/--no-cookie-secure", help="Secure flag of the login cookies. "
        "Default: on when the request came over https (behind a TLS proxy, run with "
        "--forwarded-allow-ips so the scheme is known, or pass --cookie-secure)."),
    forwarded_allow_ips: str | None = typer.Option(
        None, "--forwarded-allow-ips", help="The TLS proxy's address whose X-Forwarded-Proto "
        "and -For headers are trusted (uvicorn's option of the same name)."),
) -> None:
    """Start the web app: paste a protocol, lay out the plate, review and approve.

    Examples:

      plateflow serve                      # http://127.0.0.1:8000, offline parser/validator

      plateflow serve --port 8080 --store runs.sqlite

      plateflow serve -m openai:gpt-4.1 -m openai-compatible:http://127.0.0.1:8080/v1#qwen2.5

      plateflow serve --processes 4 --store postgresql://plateflow@db.lab/plateflow

    Everything runs locally; API keys for LLM parsers are read from this server's
    environment (OPENAI_API_KEY, ANTHROPIC_API_KEY) and never sent to the page. A
    request can only name a model from the allow-list (--model). See docs/security.md.
    """
    try:
        import uvicorn

        from plateflow.web.app import create_app
    except ImportError as exc:
        raise InputError(
            f"the web app needs its extras ({exc.name} is missing): pip install 'plateflow[web]'"
        ) from None
    allowed = LOOPBACK_NAMES if _is_loopback(host) else None
    if allowed is None and accounts is False:
        raise InputError(f"binding {host} without accounts would let anyone who reaches it "
                         "approve runs: drop --no-accounts (see 'plateflow users --help')")
    with_accounts = accounts if accounts is not None else allowed is None
    if with_accounts:
        _check_first_admin(host, store)
    from plateflow.agents.config import load_config

    application = create_app(store_path=store, platform=platform, allowed_hosts=allowed,
                             models=model or None, max_jobs=workers, max_queue=max_queue,
                             per_client=per_client, config=load_config(config),
                             accounts=with_accounts, cookie_secure=cookie_secure)
    offered = application.state.settings.models
    typer.echo(f"models offered: {', '.join(offered)}", err=True)
    if port == 0:
        port = _free_port(host)
    typer.echo(f"plateflow web app on http://{host}:{port} "
               f"({'accounts: sign in at /login' if with_accounts else 'single user'}; "
               "Ctrl+C to stop)", err=True)
    proxy = {"proxy_headers": True, "forwarded_allow_ips": forwarded_allow_ips} \
        if forwarded_allow_ips else {}
    # Idle keep-alive connections outlive the clients' and proxies' own (httpx 5 s, nginx
    # 60 s): the side that waits longer never closes a connection a request is being sent
    # on (uvicorn's 5 s default equals httpx's and raced under load: "Server disconnected").
    proxy["timeout_keep_alive"] = KEEP_ALIVE_S
    if processes == 1:
        uvicorn.run(application, host=host, port=port, log_level=log_level, **proxy)
        return
    import os

    from plateflow.store import default_store_url
    from plateflow.store.backend import parse_store_url
    from plateflow.web.factory import ENV, settings_env

    if parse_store_url(store or default_store_url()).dialect == "sqlite":
        typer.echo(f"note: {processes} server processes share one SQLite file; their writes "
                   "queue on its lock (a PostgreSQL store scales further)", err=True)
    # Each process builds its own app (uvicorn imports the factory in every worker).
    os.environ[ENV] = settings_env(
        config=str(config) if config else None, store_path=store, platform=platform,
        allowed_hosts=allowed, models=model or None, max_jobs=workers, max_queue=max_queue,
        per_client=per_client, accounts=with_accounts, cookie_secure=cookie_secure)
    uvicorn.run("plateflow.web.factory:app_from_env", factory=True, workers=processes,
                host=host, port=port, log_level=log_level, **proxy)


def _check_first_admin(host: str, store: str | None) -> None:
    """Refuse to serve with accounts while the store has no admin (nobody could sign in)."""
    from plateflow.store import RunStore
    from plateflow.store.accounts import has_admin

    runs = RunStore(store)
    if not has_admin(runs):
        where = f" --store {store}" if store else ""
        raise InputError(f"serving on {host} needs accounts and {runs.target.display} has no "
                         f"admin: create the first one with 'plateflow users add NAME --role "
                         f"admin{where}', then start again")
