"""After ``plateflow translate`` verified a run for a robot platform, write its robot script.

The loop (:mod:`plateflow.loop.release`) looks hooks up by platform id; this module
registers one per bundled robot.  The script is checked on the robot software's own
simulator when that software is installed (the ``robots`` extra).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path
from typing import Any

ROBOT_SOFTWARE = {"opentrons": "opentrons", "pylabrobot": "pylabrobot"}
"""Backend kind -> the Python package its replay needs."""


def _hook(platform_id: str):
    def write(record: Any, out_dir: Path) -> list[Path]:
        from plateflow.export import export_protocol
        from plateflow.export.plan import load_export_platform

        final = record.final
        if final is None or final.protocol is None:
            return []
        backend = load_export_platform(platform_id).backend
        assert backend is not None
        verify = importlib.util.find_spec(ROBOT_SOFTWARE[backend.kind]) is not None
        # The reviewed commands themselves, not a new plan: the script carries the run's
        # digest, volumes and positions (a run of another platform is planned anew).
        sequence = final.sequence if (final.sequence is not None
                                      and final.sequence.platform == platform_id) else None
        path = export_protocol(final.protocol, record.layout, platform_id,
                               Path(out_dir) / f"{platform_id}.py",
                               tip_policy=record.tip_policy, verify=verify, sequence=sequence,
                               outcome=_outcome(record))
        return [path]
    return write


def _outcome(record: Any) -> str:
    from plateflow.loop.outcome import record_outcome

    return f"{record_outcome(record).label}, run {record.id}"


def register_hooks(platform_ids: tuple[str, ...]) -> None:
    """Register the export for each robot platform with the loop, if the loop is there."""
    try:
        from plateflow.loop.release import register_release_hook
    except ImportError:  # an install without the loop still exports from the CLI
        return
    for platform_id in platform_ids:
        register_release_hook(platform_id, _hook(platform_id))
