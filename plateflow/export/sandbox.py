"""Run a generated robot script on its vendor's simulator in a separate, fenced process.

Verifying an export means running it (``opentrons.simulate`` executes the protocol
file; a PyLabRobot script is Python that drives the simulating backend).  That never
happens inside the plateflow process: :func:`run_script` starts a fresh Python with a
scratch folder as its home and working directory, an environment that holds no keys
or proxies, CPU-time and file-size limits, and an audit hook
(:mod:`plateflow.export.sandbox_child`) that refuses network connections, new
processes and writes outside the scratch and simulator-config folders.  What comes
back is plain JSON (the liquid events the simulator saw), never live objects.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
from typing import Any

from plateflow.errors import SimulationError

TIMEOUT_S = 300.0
"""Wall-clock limit for one simulation (a 1536-well plan takes well under a minute)."""

_KEEP_ENV = ("PATH", "LANG", "LC_ALL", "TZ", "SYSTEMROOT", "OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")
"""Environment variables the child may see: nothing that holds a key, a token or a proxy."""


def config_dir() -> str:
    """Where the vendors' simulators keep their configuration between runs.

    Opentrons writes its config folder on first import (seconds of work); keeping it
    outside ``~/.opentrons`` and reusing it spares every export that cost.
    """
    home = os.environ.get("PLATEFLOW_HOME") or os.path.join(tempfile.gettempdir(),
                                                            "plateflow-opentrons")
    path = os.environ.get("OT_API_CONFIG_DIR") or os.path.join(home, "opentrons")
    os.makedirs(path, exist_ok=True)
    return path


def run_script(kind: str, script: str, *, timeout_s: float = TIMEOUT_S) -> dict[str, Any]:
    """Simulate ``script`` with backend ``kind`` in a child process; its JSON answer.

    Raises SimulationError with the simulator's own message when it refuses the
    script, or when the child dies, overruns its time or breaks the fence.
    """
    scratch = tempfile.mkdtemp(prefix="plateflow-sandbox-")
    try:
        env = {name: os.environ[name] for name in _KEEP_ENV if name in os.environ}
        env.update({
            "HOME": scratch, "TMPDIR": scratch, "PYTHONDONTWRITEBYTECODE": "1",
            "PYTHONPATH": os.pathsep.join(p for p in sys.path if p),
            "OT_API_CONFIG_DIR": config_dir(), "PLATEFLOW_SANDBOX_SCRATCH": scratch,
            "PYTHONIOENCODING": "utf-8",
        })
        try:
            done = subprocess.run(
                [sys.executable, "-m", "plateflow.export.sandbox_child", kind],
                input=script, capture_output=True, text=True, encoding="utf-8", cwd=scratch,
                env=env, timeout=timeout_s, check=False)
        except subprocess.TimeoutExpired:
            raise SimulationError(f"the {kind} simulation ran past {timeout_s:g} s and was "
                                  "stopped") from None
        answer_path = os.path.join(scratch, "answer.json")
        if not os.path.exists(answer_path):
            tail = (done.stderr or "").strip().splitlines()[-3:]
            raise SimulationError(f"the {kind} simulation process ended (exit "
                                  f"{done.returncode}) without an answer: "
                                  f"{' / '.join(tail)[:500] or 'no message'}")
        with open(answer_path, encoding="utf-8") as handle:
            answer = json.load(handle)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    if not answer.get("ok"):
        raise SimulationError(str(answer.get("error") or f"the {kind} simulation failed"))
    return answer
