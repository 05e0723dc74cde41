"""The platform contract: what a robot backend provides, and what an export returns.

A platform is a YAML file (``plateflow/platforms/<id>.yaml``): the compiler's view of
the robot (heads, tips, reservoir positions, module limits, slots) plus a ``backend``
section in the robot software's own names.  The five compiler tiers run unchanged on
that file; a backend adds only what differs between robots:

* :meth:`RobotBackend.render`: spell the lowered actions in the robot's language;
* :meth:`RobotBackend.replay`: run the written script on the robot software's own
  simulator and rebuild the per-well ledger from what that simulator reports.

:func:`build_export` is the whole path every backend shares: compile and simulate
(:mod:`plateflow.export.plan`), lower (:mod:`plateflow.export.lowering`), render, and
optionally replay and cross-check the ledgers.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from plateflow.errors import PlatformError
from plateflow.export.actions import Lowered
from plateflow.export.emit import audit
from plateflow.export.ledger import compare_ledgers
from plateflow.export.lowering import lower
from plateflow.export.plan import Plan, plan_from_sequence, prepare
from plateflow.export.report import deck_lines, load_lines
from plateflow.model.commands import CommandSequence
from plateflow.model.layout import PlateLayout
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import WellLedger


@dataclass
class Replay:
    """A script run on the robot software's own simulator."""

    simulator: str
    ledger: dict[str, WellLedger]
    log_lines: int
    differences: list[str] = field(default_factory=list)

    @property
    def agrees(self) -> bool:
        return not self.differences


class RobotBackend(ABC):
    """One kind of robot software (Opentrons, PyLabRobot) that plateflow can write for."""

    kind: str
    """The ``backend.kind`` of the platform files this backend serves."""
    suffix: str = ".py"
    imports: tuple[str, ...] = ()
    """The only modules a script of this backend may import (checked by ``emit.audit``)."""

    @abstractmethod
    def render(self, plan: Plan, lowered: Lowered, levels: dict[tuple[str, str], float]
               ) -> str:
        """The script text for the robot."""

    @abstractmethod
    def replay(self, script: str, plan: Plan) -> Replay:
        """Run ``script`` on the robot software's simulator; raise SimulationError if it fails."""


@dataclass
class ExportResult:
    """Everything one export produced, before (or after) it is written to disk."""

    platform_id: str
    backend: str
    script: str
    plan: Plan
    lowered: Lowered
    levels: dict[tuple[str, str], float]
    replay: Replay | None = None

    @property
    def warnings(self) -> list[str]:
        return self.lowered.warnings

    def deck(self) -> list[str]:
        return deck_lines(self.plan, self.lowered)

    def loads(self) -> list[str]:
        return load_lines(self.plan, self.levels)


_BACKENDS: dict[str, RobotBackend] = {}


def register(backend: RobotBackend) -> RobotBackend:
    """Make ``backend`` the writer for platform files of its ``kind``."""
    _BACKENDS[backend.kind] = backend
    return backend


def backend_for(kind: str) -> RobotBackend:
    if kind not in _BACKENDS:
        raise PlatformError(f"no robot backend writes for platform kind {kind!r} "
                            f"(known: {', '.join(sorted(_BACKENDS))})")
    return _BACKENDS[kind]


def build_export(protocol: StructuredProtocol, layout: PlateLayout, platform: str | Path, *,
                 tip_policy: str = "per-liquid", verify: bool = False,
                 sequence: CommandSequence | None = None, samples: str = "auto",
                 outcome: str | Callable[[Plan], str] = "") -> ExportResult:
    """Compile, simulate, lower and render for a robot; with ``verify``, also replay.

    With ``sequence`` (a stored run's reviewed commands) nothing is re-planned: that
    sequence is lowered, so the script carries its digest.  ``samples``: who dispenses the
    layout's standards and samples ("auto", "robot" or "manual").  ``outcome`` is the
    verification outcome the header states, or a function of the plan that gives it
    (and may raise to refuse the plan before anything is rendered).  Raises a
    PlateflowError (naming the step or command) when plateflow's simulator, the robot's
    limits, or, with ``verify``, the robot's own simulator refuse the run.
    """
    plan = (plan_from_sequence(protocol, layout, platform, sequence) if sequence is not None
            else prepare(protocol, layout, platform, tip_policy=tip_policy, samples=samples))
    plan.outcome = outcome(plan) if callable(outcome) else outcome
    lowered, levels = lower(plan)
    writer = backend_for(plan.backend.kind)
    script = writer.render(plan, lowered, levels)
    audit(script, imports=writer.imports, where=f"the {plan.platform.id} script")
    result = ExportResult(platform_id=plan.platform.id, backend=plan.backend.kind,
                          script=script, plan=plan, lowered=lowered, levels=levels)
    if verify:
        replay = writer.replay(script, plan)
        replay.differences = compare_ledgers(plan.simulation.wells, replay.ledger,
                                             name=replay.simulator)
        result.replay = replay
    return result
