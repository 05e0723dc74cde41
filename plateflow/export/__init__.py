"""Robot backends: the same structured protocol as an Opentrons or PyLabRobot script.

``export_protocol(protocol, layout, platform_id, out_path)`` compiles the protocol with
plateflow's rule compiler for that robot's platform file, lets plateflow's simulator
reject what cannot run (with the reason, before anything is written), lowers the
commands onto the robot's deck and writes its script atomically.
:data:`EXPORT_PLATFORMS` lists the bundled robots.  See ``docs/platforms.md``.
"""

from __future__ import annotations

from pathlib import Path

from plateflow.export import opentrons as _opentrons  # noqa: F401 - registers the backend
from plateflow.export import pylabrobot as _pylabrobot  # noqa: F401 - registers the backend
from plateflow.export.contract import ExportResult, Replay, RobotBackend, build_export
from plateflow.export.ledger import compare_ledgers
from plateflow.export.plan import export_platforms
from plateflow.fileio import write_atomic
from plateflow.model.commands import CommandSequence
from plateflow.model.layout import PlateLayout
from plateflow.model.protocol import StructuredProtocol

EXPORT_PLATFORMS: tuple[str, ...] = ("opentrons-ot2", "opentrons-flex", "pylabrobot-starlet")
"""Bundled platform ids with a robot backend (any platform YAML with a backend works too)."""


def export_protocol(protocol: StructuredProtocol, layout: PlateLayout, platform_id: str | Path,
                    out_path: str | Path, *, tip_policy: str = "per-liquid",
                    verify: bool = False, sequence: CommandSequence | None = None,
                    outcome: str = "") -> Path:
    """Write the robot script for ``protocol`` on ``layout`` to ``out_path``; return the path.

    ``platform_id`` is one of :data:`EXPORT_PLATFORMS` or a platform YAML path.  Raises a
    :class:`~plateflow.errors.PlateflowError` (and writes nothing) when the run cannot
    be done; with ``verify`` the script must also pass the robot's own simulator and
    its per-well ledger must agree with plateflow's.  With ``sequence`` (a reviewed run's
    commands) that plan is lowered as it is, not planned again; ``outcome`` goes into the
    script header.
    """
    result = build_export(protocol, layout, platform_id, tip_policy=tip_policy, verify=verify,
                          sequence=sequence, outcome=outcome)
    if result.replay is not None and not result.replay.agrees:
        from plateflow.errors import SimulationError

        raise SimulationError(
            f"{result.replay.simulator} and plateflow disagree on the wells: "
            + "; ".join(result.replay.differences[:3]))
    path = Path(out_path)
    write_atomic(path, result.script)
    return path


from plateflow.export.release import register_hooks  # noqa: E402 - after EXPORT_PLATFORMS

register_hooks(EXPORT_PLATFORMS)

__all__ = [
    "EXPORT_PLATFORMS", "ExportResult", "Replay", "RobotBackend", "build_export",
    "compare_ledgers", "export_platforms", "export_protocol",
]
