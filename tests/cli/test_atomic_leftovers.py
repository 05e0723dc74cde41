"""A writer killed mid-write leaves no temporary file behind for good.

``atomic_output`` writes beside the result and renames; a process killed with SIGKILL
between the two cannot clean up. The next write of the same file removes what a dead
process left, and never what a live one is still writing.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys

from plateflow.fileio import write_atomic

CHILD = """
import sys, time
from pathlib import Path
from plateflow.fileio import atomic_output
with atomic_output(Path(sys.argv[1])) as tmp:
    tmp.write_text("half")
    print("ready", flush=True)
    time.sleep(60)
"""


def test_the_next_write_removes_what_a_killed_writer_left(tmp_path):
    target = tmp_path / "results.json"
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(target)],
                             stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "ready"
    os.kill(child.pid, signal.SIGKILL)
    child.wait(timeout=30)
    assert [p.name for p in tmp_path.iterdir()][0].endswith(".tmp")  # the leftover
    write_atomic(target, "whole")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results.json"]
    assert target.read_text() == "whole"


def test_a_live_writers_temporary_file_is_left_alone(tmp_path):
    target = tmp_path / "results.json"
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(target)],
                             stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "ready"
        write_atomic(target, "mine")
        names = sorted(p.name for p in tmp_path.iterdir())
        assert "results.json" in names and any(n.endswith(".tmp") for n in names)
    finally:
        child.kill()
        child.wait(timeout=30)
