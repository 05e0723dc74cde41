"""The sandbox child: ``python -m plateflow.export.sandbox_child KIND``.

Reads a script on standard input, imports the vendor's simulator, raises the fence
(resource limits and an audit hook that cannot be removed once added), runs the
script, and writes ``answer.json`` into its scratch folder: ``{"ok": true, "events":
[...]}`` or ``{"ok": false, "error": "..."}``.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import sys
from typing import Any

_BLOCKED = frozenset({
    "socket.connect", "socket.bind", "socket.sendto", "socket.sendmsg", "socket.getaddrinfo",
    "subprocess.Popen", "os.system", "os.exec", "os.posix_spawn", "os.spawn", "os.fork",
    "os.forkpty", "pty.spawn", "os.kill", "os.killpg", "webbrowser.open",
})
"""Audit events a robot-script simulation never needs: network, new processes, signals."""

_PATH_EVENTS = frozenset({
    "os.remove", "os.rename", "os.rmdir", "os.mkdir", "os.chmod", "os.chown", "os.link",
    "os.symlink", "os.truncate", "os.utime", "shutil.rmtree", "shutil.move", "shutil.copyfile",
})
"""Audit events that change the file system; allowed only inside the fenced folders."""

_WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_APPEND | os.O_TRUNC


def _inside(path: Any, roots: tuple[str, ...]) -> bool:
    if isinstance(path, int):  # an already open descriptor
        return True
    if isinstance(path, bytes):
        path = os.fsdecode(path)
    real = os.path.realpath(os.fspath(path))
    return any(real == root or real.startswith(root + os.sep) for root in roots)


def fence(roots: tuple[str, ...]) -> None:
    """Limit this process for the rest of its life (an audit hook cannot be removed)."""
    try:
        import resource

        resource.setrlimit(resource.RLIMIT_CPU, (240, 240))
        resource.setrlimit(resource.RLIMIT_FSIZE, (64 << 20, 64 << 20))
    except (ImportError, ValueError, OSError):  # not on this OS: the hook still holds
        pass
    real_roots = tuple(os.path.realpath(root) for root in roots)

    def hook(event: str, args: tuple[Any, ...]) -> None:
        if event in _BLOCKED:
            raise PermissionError(f"the simulation sandbox refuses {event}")
        if event == "open":
            path, mode, flags = (tuple(args) + (None, None))[:3]
            writing = (isinstance(mode, str) and any(c in mode for c in "wax+")) or (
                isinstance(flags, int) and flags & _WRITE_FLAGS)
            if writing and path is not None and not _inside(path, real_roots):
                raise PermissionError(f"the simulation sandbox refuses writing {path!r}")
        elif event in _PATH_EVENTS:
            for path in args[:2]:
                if isinstance(path, str | bytes | os.PathLike) and not _inside(path, real_roots):
                    raise PermissionError(f"the simulation sandbox refuses {event} on {path!r}")

    sys.addaudithook(hook)


def _events(kind: str, script: str) -> list[Any]:
    if kind == "opentrons":
        from plateflow.export import opentrons

        module = opentrons.simulate_module()
        roots = (os.environ["PLATEFLOW_SANDBOX_SCRATCH"], os.environ["OT_API_CONFIG_DIR"])
        fence(roots)
        return opentrons.run_and_collect(module, script)
    if kind == "pylabrobot":
        from plateflow.export import pylabrobot

        pylabrobot.import_simulator()
        fence((os.environ["PLATEFLOW_SANDBOX_SCRATCH"],))
        return pylabrobot.run_and_collect(script)
    raise ValueError(f"no simulator for backend kind {kind!r}")


def main() -> None:
    """Entry point: simulate the script on standard input, answer in answer.json."""
    from plateflow.errors import PlateflowError

    scratch = os.environ["PLATEFLOW_SANDBOX_SCRATCH"]
    kind = sys.argv[1] if len(sys.argv) > 1 else ""
    script = sys.stdin.read()
    answer: dict[str, Any]
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(
                io.StringIO()):
            answer = {"ok": True, "events": _events(kind, script)}
    except PlateflowError as exc:
        answer = {"ok": False, "error": str(exc)}
    except Exception as exc:  # the simulator's own refusal, or the fence
        answer = {"ok": False, "error": f"{type(exc).__name__}: {str(exc)[:600]}"}
    with open(os.path.join(scratch, "answer.json"), "w", encoding="utf-8") as handle:
        json.dump(answer, handle)


if __name__ == "__main__":
    main()
