"""CLI: plateflow users add/list/token/settings: the accounts of a shared web server."""

from __future__ import annotations

import getpass
import sys

import typer

from plateflow.cli.common import guarded
from plateflow.cli.main import app

users_app = typer.Typer(
    name="users",
    help=(
        "Manage the accounts of a shared plateflow server: add, list, API tokens.\n\n"
        "Examples:\n\n"
        "  plateflow users add ada --role admin          # the first admin (asks a password)\n\n"
        "  plateflow users add ben --role reviewer --password-stdin < pw.txt\n\n"
        "  plateflow users token ci-bot --label nightly   # printed once, stored hashed\n\n"
        "  plateflow users list\n\n"
        "  plateflow users disable ben                   # sessions end, tokens stop\n\n"
        "Roles: author (translate, edit), reviewer (also approve, reject, revoke), admin "
        "(also users and settings). The accounts live in the run store (--store PATH, "
        "else $PLATEFLOW_HOME/runs.sqlite, else ~/.plateflow/runs.sqlite): start "
        "'plateflow serve --host 0.0.0.0' with the same store. See docs/deploy.md."
    ),
    no_args_is_help=True,
)
app.add_typer(users_app, name="users")

STORE_HELP = "Run store holding the accounts (the one 'plateflow serve --store' uses)."


def _store(path: str | None):
    from plateflow.store import RunStore

    return RunStore(path)


def _cli_actor() -> str:
    try:
        return f"cli:{getpass.getuser()}"
    except (KeyError, OSError):  # no name for this uid (a container)
        return "cli"


def _read_password(name: str, from_stdin: bool) -> str:
    from plateflow.errors import InputError

    if from_stdin:
        password = sys.stdin.readline().rstrip("\r\n")
    else:
        if not sys.stdin.isatty():
            raise InputError("no terminal to ask the password on: pass --password-stdin and "
                             "send it on standard input")
        password = getpass.getpass(f"password for {name}: ")
        if getpass.getpass("again: ") != password:
            raise InputError("the two passwords differ: nothing was saved")
    return password


@users_app.command("add")
@guarded
def add_user(
    name: str = typer.Argument(..., help="Account name (letters, digits, . _ @ -)."),
    role: str = typer.Option("author", "--role", "-r", help="author, reviewer or admin."),
    password_stdin: bool = typer.Option(False, "--password-stdin",
                                        help="Read the password from standard input's first "
                                        "line instead of asking twice."),
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
) -> None:
    """Add an account (the password is kept as an argon2id hash).

    Example: plateflow users add ada --role admin
    """
    from plateflow.store import accounts, audit

    runs = _store(store)
    accounts.check_name(name)
    accounts.check_role(role)
    user = accounts.add_user(runs, name, role, _read_password(name, password_stdin),
                             by=_cli_actor())
    audit.record(runs, "user_add", _cli_actor(), user.name, f"role {user.role}")
    typer.echo(f"account {user.name} ({user.role}) added to {runs.location}")


@users_app.command("list")
@guarded
def list_users(
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
    as_json: bool = typer.Option(False, "--json", help="JSON lines instead of a table."),
) -> None:
    """List the accounts with their role and live API tokens.

    Example: plateflow users list --json
    """
    from plateflow.store import accounts

    runs = _store(store)
    users = accounts.list_users(runs)
    if as_json:
        for user in users:
            typer.echo(user.model_dump_json())
        return
    if not users:
        typer.echo(f"no accounts in {runs.location}: add the first admin with "
                   "'plateflow users add NAME --role admin'")
        return
    typer.echo(f"{'name':<20} {'role':<9} {'tokens':>6}  created")
    for user in users:
        state = " (disabled)" if user.disabled else ""
        typer.echo(f"{user.name:<20} {user.role:<9} {accounts.token_count(runs, user.name):>6}"
                   f"  {user.created_at} by {user.created_by or '-'}{state}")


@users_app.command("token")
@guarded
def add_token(
    name: str = typer.Argument(..., help="The account the token acts as."),
    label: str = typer.Option("", "--label", help="What the token is for (shown in lists)."),
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
) -> None:
    """Make an API token for scripts: printed once, stored as its hash.

    Use it as the header 'Authorization: Bearer TOKEN'.
    Example: plateflow users token ci-bot --label nightly
    """
    from plateflow.store import accounts, audit

    runs = _store(store)
    token = accounts.add_token(runs, name, label)
    audit.record(runs, "token_add", _cli_actor(), name, label)
    typer.echo(token)
    typer.echo(f"(API token of {name}: shown only now; send it as 'Authorization: Bearer "
               "...')", err=True)


@users_app.command("disable")
@guarded
def disable_user(
    name: str = typer.Argument(..., help="The account to disable."),
    enable: bool = typer.Option(False, "--enable", help="Enable it again instead."),
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
) -> None:
    """Disable an account (its sessions end now, its tokens stop working), or --enable it.

    Example: plateflow users disable ben
    """
    from plateflow.store import accounts, audit

    runs = _store(store)
    accounts.set_disabled(runs, name, not enable)
    audit.record(runs, "user_enable" if enable else "user_disable", _cli_actor(), name)
    typer.echo(f"account {name} {'enabled' if enable else 'disabled'}")


@users_app.command("revoke-tokens")
@guarded
def revoke_tokens(
    name: str = typer.Argument(..., help="The account whose API tokens stop working."),
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
) -> None:
    """Revoke every API token of an account (make a new one with 'users token').

    Example: plateflow users revoke-tokens ci-bot
    """
    from plateflow.store import accounts, audit

    runs = _store(store)
    count = accounts.revoke_tokens(runs, name)
    audit.record(runs, "token_revoke", _cli_actor(), name, f"{count} token(s)")
    typer.echo(f"{count} API token(s) of {name} revoked")


@users_app.command("settings")
@guarded
def settings(
    self_approval: bool | None = typer.Option(
        None, "--self-approval/--no-self-approval",
        help="Whether the author of a run may approve it (default: no)."),
    store: str | None = typer.Option(None, "--store", help=STORE_HELP),
) -> None:
    """Show or change the server's account settings.

    Example: plateflow users settings --no-self-approval
    """
    from plateflow.store import accounts, audit

    runs = _store(store)
    if self_approval is not None:
        accounts.set_self_approval(runs, self_approval)
        audit.record(runs, "settings", _cli_actor(), "self_approval",
                     "on" if self_approval else "off")
    allowed = accounts.self_approval_allowed(runs)
    typer.echo(f"self-approval: {'allowed' if allowed else 'not allowed'}")
