"""``plateflow export``'s two sources of a plan: a stored run, or a structured protocol.

* ``--run ID``: the run's reviewed plan as the store holds it (protocol, layout and the
  command list, so the script carries the reviewed digest), only for a VERIFIED run or a
  NEEDS REVIEW run whose warnings were acknowledged at approval;
* a structured protocol: planned for the robot, then judged by plateflow's checks that
  need no source text; a REFUSED plan is not written, the outcome is in the header.
"""

from __future__ import annotations

from pathlib import Path

from plateflow.errors import InputError
from plateflow.export.plan import Plan
from plateflow.model.commands import CommandSequence
from plateflow.model.layout import PlateLayout
from plateflow.model.protocol import StructuredProtocol


def stored_plan(run_id: str, store: Path | None, platform: str | None
                ) -> tuple[StructuredProtocol, PlateLayout, CommandSequence, str, str]:
    """(protocol, layout, sequence, platform id, outcome line) of a releasable stored run."""
    from plateflow.cli.cmd_runs import _open
    from plateflow.loop.outcome import record_outcome, releasable

    record = _open(store).get_run(run_id)
    outcome = record_outcome(record)
    final = record.final
    if not releasable(record):
        raise InputError(
            f"run {record.id} is {outcome.label}: only a VERIFIED run, or a NEEDS REVIEW run "
            "whose warnings were acknowledged ('plateflow runs approve ID --by NAME "
            "--acknowledge-warnings'), is exported to a robot")
    if final is None or final.protocol is None or final.sequence is None:
        raise InputError(f"run {record.id} has no stored structured protocol and command "
                         "list (a direct-mapping run): translate it with the rule mapping")
    if platform is not None and platform != record.platform:
        raise InputError(f"run {record.id} was planned and reviewed for {record.platform}, "
                         f"not {platform}: leave out --platform, or translate it again for "
                         f"{platform}")
    line = outcome.label + (" (warnings acknowledged at approval)" if record.acknowledged
                            else "") + f", run {record.id}"
    return final.protocol, record.layout, final.sequence, record.platform, line


def judged(plan: Plan) -> str:
    """The outcome line of a plan from a structured protocol; refuses a REFUSED plan."""
    from plateflow.errors import SimulationError
    from plateflow.export.verdict import judge, outcome_line
    from plateflow.model.outcome import Outcome

    outcome, line = outcome_line(judge(plan))
    if outcome is Outcome.REFUSED:
        raise SimulationError(f"plateflow's checks refuse this plan, so no script is written: "
                              f"{line}")
    return line
