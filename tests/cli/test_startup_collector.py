"""The ``plateflow`` command starts without the cyclic collector (issue 15): imports and
argument parsing make objects that live as long as the process, and a translate's own
objects are frozen when it ends, so no collection scans them.  The collector is as it
was for the command's own code and after the call."""

from __future__ import annotations

import gc
import os
import subprocess
import sys
from pathlib import Path

import pytest

from plateflow.cli.main import app

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"

PROBE = """
import gc, sys
from plateflow.cli.main import app
seen = []
import plateflow.cli.common as common
guarded = common.guarded
def probing(func):
    inner = guarded(func)
    def run(*a, **k):
        seen.append(gc.isenabled())
        return inner(*a, **k)
    import functools
    return functools.wraps(func)(run)
common.guarded = probing
try:
    app(sys.argv[1:])
finally:
    print("COLLECTOR", seen, gc.isenabled(), gc.get_freeze_count() > 10000, file=sys.stderr)
"""


def run(*args: str | Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", PROBE, *map(str, args)], cwd=REPO,
                          capture_output=True, text=True, timeout=300, env=dict(os.environ))


@pytest.mark.parametrize("command", ["runs", "translate"])
def test_a_command_runs_with_the_collector_on_and_leaves_it_on(tmp_path, command):
    args = (["translate", EXAMPLES / "bca.txt", "-l", EXAMPLES / "bca_layout.csv", "-q",
             "-o", tmp_path / "out"] if command == "translate" else ["runs", "list"])
    result = run(*args, "--store", tmp_path / "runs.sqlite")
    # translate succeeds; 'runs list' of a store not made yet is a one-line error (exit 2)
    assert result.returncode == (0 if command == "translate" else 2), result.stderr
    line = next(s for s in result.stderr.splitlines() if s.startswith("COLLECTOR"))
    # the command's own code starts with the collector on (translate then pauses it), it
    # is on afterwards, and the start-up's objects were frozen
    assert line == "COLLECTOR [True] True True", line


def test_a_call_in_process_restores_the_collector():
    for enabled in (True, False):
        (gc.enable if enabled else gc.disable)()
        try:
            with pytest.raises(SystemExit):
                app(["--help"])
            assert gc.isenabled() is enabled
            with pytest.raises(SystemExit):
                app(["translate", "--no-such-option"])  # a usage error before the command
            assert gc.isenabled() is enabled
        finally:
            gc.enable()
            gc.unfreeze()


def test_a_translate_in_process_freezes_nothing(tmp_path):
    # only the command line's own call ends its process with the command; a test's or an
    # embedding program's objects stay within the collector's reach
    from typer.testing import CliRunner

    gc.unfreeze()
    result = CliRunner().invoke(app, [
        "translate", str(EXAMPLES / "bca.txt"), "-l", str(EXAMPLES / "bca_layout.csv"), "-q",
        "-o", str(tmp_path / "out"), "--no-store"])
    assert result.exit_code == 0, result.output
    assert gc.isenabled() and gc.get_freeze_count() == 0
