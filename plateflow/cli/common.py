"""Helpers shared by the CLI commands: error handling, input reading, output writing.

Kept light on purpose: every command module imports this at start, so nothing here
imports pydantic models, pint or an optional extra at module level.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, TypeVar

import typer

from plateflow.errors import InputError, PlateflowError
from plateflow.fileio import JSONInputError, loads_strict, write_atomic

__all__ = ["check_out_file", "check_out_folder", "guarded", "load_json_text", "needs_extra",
           "open_store", "read_text_file", "store_note", "write_atomic"]

F = TypeVar("F", bound=Callable[..., Any])

MAX_INPUT_BYTES = 1_000_000
"""Protocol texts above this size are refused (a kit manual is a few kB)."""

STORE_HELP = ("Run store: a SQLite file, sqlite:///PATH or postgresql://USER@HOST/DB. Default: "
              "$PLATEFLOW_STORE, else [store] url in the config file, else "
              "$PLATEFLOW_HOME/runs.sqlite, else ~/.plateflow/runs.sqlite, which every "
              "checkout and user session on this machine shares.")

EXTRA_OF_MODULE = {
    "numpy": "analysis", "scipy": "analysis", "matplotlib": "analysis", "openpyxl": "analysis",
    "fastapi": "web", "uvicorn": "web", "multipart": "web", "starlette": "web",
    "openai": "llm", "anthropic": "llm", "httpx": "llm", "httpx2": "llm",
    "opentrons": "robots", "pylabrobot": "robots", "llama_cpp": "llamacpp",
    "argon2": "lab",
}
"""Top-level module -> the pyproject extra that installs it (for one-line errors)."""


def guarded(func: F) -> F:
    """Turn a PlateflowError into a one-line message on stderr and a non-zero exit."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except PlateflowError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(code=exc.exit_code) from None
        except RecursionError:
            # Deeply nested input that slipped past the depth checks: still one line.
            typer.echo("error: the input nests too deeply to be read (is it a plateflow file?)",
                       err=True)
            raise typer.Exit(code=2) from None
        except KeyboardInterrupt:
            typer.echo("interrupted", err=True)
            raise typer.Exit(code=130) from None

    return wrapper  # type: ignore[return-value]


def missing_extra_message(exc: ModuleNotFoundError, what: str) -> str | None:
    """The one line for a missing optional dependency, or None when ``exc`` is not one."""
    top = (exc.name or "").split(".")[0]
    extra = EXTRA_OF_MODULE.get(top)
    if extra is None:
        return None
    return (f"{what} needs the '{extra}' extra ({top} is not installed): "
            f"pip install 'plateflow[{extra}]'")


@contextmanager
def needs_extra(what: str) -> Iterator[None]:
    """Turn a missing optional dependency raised inside the block into one clear line.

    ``what`` names the feature (``"plateflow analyze"``); the message names the extra to
    install.  A missing module that belongs to no extra is a bug and is re-raised.
    """
    try:
        yield
    except ModuleNotFoundError as exc:
        message = missing_extra_message(exc, what)
        if message is None:
            raise
        raise InputError(message) from None


def read_text_file(path: Path, what: str = "protocol", limit: int = MAX_INPUT_BYTES) -> str:
    """Read a UTF-8 text file, refusing missing, empty, binary or oversized input clearly."""
    if str(path) == "-":
        data = sys.stdin.buffer.read(limit + 1)
    else:
        if not path.exists():
            raise InputError(f"{what} file {path} does not exist")
        if path.is_dir():
            raise InputError(f"{path} is a folder, not a {what} file")
        size = path.stat().st_size
        if size > limit:
            raise InputError(
                f"{what} file {path} is {size / 1e6:.1f} MB; the limit is {limit / 1e6:.1f} MB "
                "(a protocol is a few kB: pass the protocol section only)"
            )
        try:
            data = path.read_bytes()
        except OSError as exc:
            raise InputError(f"cannot read {what} file {path}: {exc.strerror}") from None
    if len(data) > limit:
        raise InputError(f"{what} input is larger than {limit / 1e6:.1f} MB")
    if b"\x00" in data:  # anywhere: PostgreSQL text cannot hold NUL either
        raise InputError(f"{what} file {path} is binary, not text (save it as plain UTF-8 text)")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(
            f"{what} file {path} is not UTF-8 text (byte {exc.start}): re-save it as UTF-8"
        ) from None
    if not text.strip():
        raise InputError(f"{what} file {path} is empty")
    return text


def load_json_text(text: str, what: str, path: Path | str) -> Any:
    """Parse JSON input strictly (see :func:`plateflow.fileio.loads_strict`): one InputError
    naming the file for invalid JSON, NaN/Infinity, overflowing numbers or deep nesting."""
    try:
        return loads_strict(text)
    except JSONInputError as exc:
        raise InputError(f"{what} {path}: {exc}") from None


def check_out_folder(out: Path) -> None:
    """Refuse an output folder that cannot be one, before any work is done."""
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out} is a file, not a folder: give a folder name "
                         f"(e.g. {out.with_suffix('')}-out/)")
    parent = out if out.exists() else next((p for p in out.parents if p.exists()), Path("."))
    if not parent.is_dir():
        raise InputError(f"--out {out}: {parent} is a file, not a folder")


def check_out_file(out: Path, example: str = "protocol.py") -> None:
    """Refuse an output file path that is a folder or lies under a file, before any work."""
    if out.exists() and out.is_dir():
        raise InputError(f"--out {out} is a folder: give the file's name, e.g. {out / example}")
    parent = next((p for p in out.parents if p.exists()), Path("."))
    if not parent.is_dir():
        raise InputError(f"--out {out}: {parent} is a file, not a folder")


def store_note(path: str | Path | None) -> str:
    """One line saying which run store a command uses and how to choose another."""
    import os

    from plateflow.store import default_store_path
    from plateflow.store.backend import parse_store_url
    from plateflow.store.location import configured_store_url

    if path is not None:
        return f"run store: {parse_store_url(path).display} (--store)"
    configured = configured_store_url()
    if configured is not None:
        return f"run store: {parse_store_url(configured[0]).display} ({configured[1]})"
    if os.environ.get("PLATEFLOW_HOME"):
        return f"run store: {default_store_path()} ($PLATEFLOW_HOME)"
    return (f"run store: {default_store_path()} (the default, shared on this machine; "
            "set PLATEFLOW_STORE or PLATEFLOW_HOME, or pass --store, for another)")


def open_store(path: str | Path | None, quiet: bool = False):
    """Open the run store, printing its path once (on stderr) unless ``quiet``."""
    from plateflow.store import RunStore

    store = RunStore(path)
    if not quiet:
        typer.echo(store_note(path), err=True)
    return store
