"""File input and output shared by the library and the CLI.

Result files are written so that a crash never leaves a half-written one behind; input
JSON is parsed so that hostile or broken input is refused with one clear reason.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from glob import escape as glob_escape
from pathlib import Path
from typing import Any


@contextmanager
def atomic_output(path: Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path`` in one step.

    On any error the temporary file is removed and ``path`` is left as it was.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    _sweep_stale(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.{os.getpid()}.",
                               suffix=".tmp")
    os.close(fd)
    try:
        yield Path(tmp)
        # mkstemp creates the file 0600; give the result the permissions a plain write would.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # exists, but is another user's
        return True
    return True


def _sweep_stale(path: Path) -> None:
    """Remove temporary files a killed writer of ``path`` left (their pid is gone).

    A process killed between writing its temporary file and renaming it (kill -9, a
    power cut) cannot clean up; the next writer of the same file does, so a result
    folder never keeps ``.NAME.PID.XXXX.tmp`` leftovers.
    """
    prefix = f".{path.name}."
    for leftover in path.parent.glob(f"{glob_escape(prefix)}*.tmp"):
        pid_text = leftover.name[len(prefix):].split(".", 1)[0]
        if pid_text.isdigit() and int(pid_text) != os.getpid() and not _alive(int(pid_text)):
            leftover.unlink(missing_ok=True)


def write_atomic(path: Path, text: str | bytes) -> None:
    """Write UTF-8 text (or bytes already encoded) to ``path`` atomically (see
    :func:`atomic_output`)."""
    with atomic_output(Path(path)) as tmp:
        if isinstance(text, bytes):
            tmp.write_bytes(text)
        else:
            tmp.write_text(text, encoding="utf-8")


MAX_JSON_DEPTH = 64
"""Deepest nesting accepted in an input JSON file (plateflow's own files nest < 10 deep);
deeper input would exhaust Python's recursion limit instead of being refused clearly."""


class JSONInputError(ValueError):
    """Input JSON that plateflow refuses; the message says where and why (no file name)."""


def loads_strict(text: str, max_depth: int = MAX_JSON_DEPTH) -> Any:
    """Parse JSON input, refusing what would break or poison a run.

    Refused, each with a :class:`JSONInputError` naming the line where JSON gives one:
    invalid JSON, nesting deeper than ``max_depth``, ``NaN``/``Infinity`` and numbers too
    large for a float (``1e400``), which Python's json would otherwise accept as infinite.
    Nesting is checked after parsing (json's own recursion guard stops a pathological file
    first), so plateflow's multi-megabyte command files pay no extra scan.
    """
    def constant(name: str) -> float:
        raise JSONInputError(f"{name} is not a number plateflow accepts (give a finite value)")

    def finite(token: str) -> float:
        value = float(token)
        if not math.isfinite(value):
            raise JSONInputError(f"the number {token[:40]} is too large to be a quantity")
        return value

    def whole(token: str) -> int:
        if len(token.lstrip("-")) > 18:
            raise JSONInputError(f"the number {token[:40]} is too large to be a quantity")
        return int(token)

    try:
        data = json.loads(text, parse_constant=constant, parse_float=finite, parse_int=whole)
    except json.JSONDecodeError as exc:
        raise JSONInputError(f"not valid JSON: line {exc.lineno}: {exc.msg}") from None
    except RecursionError:
        raise JSONInputError(f"it nests deeper than {max_depth} levels") from None
    if _depth(data, max_depth) > max_depth:
        raise JSONInputError(f"it nests deeper than {max_depth} levels")
    return data


def _depth(data: Any, limit: int) -> int:
    """Nesting depth of parsed JSON, stopping once it passes ``limit`` (no recursion)."""
    deepest = 0
    stack = [(data, 1)]
    while stack:
        item, level = stack.pop()
        if isinstance(item, dict):
            item = list(item.values())
        if isinstance(item, list):
            deepest = max(deepest, level)
            if deepest > limit:
                return deepest
            stack.extend((child, level + 1) for child in item
                         if isinstance(child, dict | list))
    return deepest
