"""The verification outcome of a plan exported from a structured protocol.

``plateflow export structured.json`` has no source text, so the checks that compare
against it (coverage, accounting) cannot run, nor can the assay family be recognised;
the others do, as in ``translate``: step and command order, the simulator's verdict, the
generic assay checks and the layout.
The script header states the outcome; a REFUSED plan is not written.
"""

from __future__ import annotations

from plateflow.export.plan import Plan
from plateflow.model.outcome import Outcome
from plateflow.model.render import render_tagged
from plateflow.validate.findings import Verdict
from plateflow.validate.subject import Subject
from plateflow.validate.symbolic import SymbolicValidator


def judge(plan: Plan) -> Verdict:
    """The symbolic checks that need no source text, on the plan as it will be lowered."""
    # The assay family cannot be recognised without the source: the generic one's checks
    # (read after liquid, read last, wavelength for the chemistry, ranges) apply.
    validator = SymbolicValidator(plan.platform, reference=lambda _text: None, assay="generic")
    subject = Subject(text=render_tagged(plan.protocol), layout=plan.layout,
                      protocol=plan.protocol, sequence=plan.sequence,
                      simulation=plan.simulation, platform=plan.platform)
    verdict = validator.validate(subject)
    # The rendered text is no source: what it would say about sentences is about itself.
    kept = [f for f in verdict.findings if not (f.check or "").startswith("source.")]
    return Verdict.from_findings(kept, verdict.validators[0] if verdict.validators else
                                 "symbolic", verdict.notes)


def outcome_line(verdict: Verdict) -> tuple[Outcome, str]:
    """(outcome, ``NEEDS REVIEW (2 warnings: ...)``) for the header and the console."""
    outcome = Outcome.from_severities(f.severity for f in verdict.findings)
    if outcome is Outcome.VERIFIED:
        # (a reviewer read this as the translate run's status: say what it does not cover)
        return outcome, (f"{outcome.label} (plateflow's checks without the source text; a "
                         "translate run's warnings still to acknowledge are not in a structured "
                         "file: 'plateflow export --run ID' states that run's own outcome)")
    worst = verdict.errors or verdict.warnings
    count = len(worst)
    kind = "error" if verdict.errors else "warning"
    return outcome, (f"{outcome.label} ({count} {kind}{'s' if count > 1 else ''}; first: "
                     f"{worst[0].line()})")
