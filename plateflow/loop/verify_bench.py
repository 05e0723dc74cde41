"""Verify-bench: how often does the verifier let a wrong translation through?

Runs the offline translation (:func:`plateflow.loop.translate`) over a folder of
benchmark cases (``NAME.txt`` + ``NAME.json``, an optional ``NAME_layout.csv``),
scores each translation with the benchmark score and sets it beside the run's
outcome.  The two figures that matter:

* *verified but wrong*: runs marked VERIFIED whose score is below ``threshold``
  (the goal is none: a VERIFIED run can go to a robot);
* *right but refused*: runs that score 1.0 and are REFUSED (kept low: a verifier
  that refuses everything is useless), each with its first reason.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from plateflow.model.outcome import Outcome

THRESHOLD = 0.95


@dataclass
class BenchCase:
    """One case's outcome, score and the findings that decided it."""

    case: str
    outcome: Outcome
    score: float
    reasons: list[str] = field(default_factory=list)
    excluded: bool = False


@dataclass
class BenchResult:
    """All cases of one folder, with the two headline figures."""

    folder: str
    cases: list[BenchCase]
    threshold: float = THRESHOLD

    @property
    def verified_wrong(self) -> list[BenchCase]:
        return [c for c in self.cases
                if c.outcome is Outcome.VERIFIED and c.score < self.threshold]

    @property
    def right_refused(self) -> list[BenchCase]:
        return [c for c in self.cases
                if c.outcome is Outcome.REFUSED and c.score >= 1.0 and not c.excluded]

    def count(self, outcome: Outcome) -> int:
        return sum(1 for c in self.cases if c.outcome is outcome)


def run_case(case, platform) -> BenchCase:  # noqa: ANN001 - evaluation Case, Platform
    """Translate one case offline (one attempt, no store) and score its final attempt."""
    from plateflow.evaluation.score import score_case
    from plateflow.loop.engine import translate
    from plateflow.loop.outcome import record_outcome
    from plateflow.parse import to_bench

    record = translate(case.text, case.layout, platform, attempts=1)
    final = record.final
    protocol = final.protocol if final is not None else None
    predicted = to_bench(protocol) if protocol is not None else {"instrument": []}
    score = score_case(case.expected, predicted, case=case.id).score
    outcome = record_outcome(record)
    reasons: list[str] = []
    if final is not None:
        wanted = "error" if outcome is Outcome.REFUSED else "warning"
        reasons = [f.line() for f in final.findings if f.severity == wanted]
        if not reasons and final.error:
            reasons = [final.error]
    return BenchCase(case=case.id, outcome=outcome, score=score, reasons=reasons,
                     excluded=case.excluded)


def run_bench(folder: Path, platform: str = "bioforge") -> BenchResult:
    """Every case of ``folder`` (EXCLUDE-marked ones included: an empty run is right)."""
    from plateflow.evaluation.cases import load_cases
    from plateflow.model.platform import load_platform

    robot = load_platform(platform)
    cases = load_cases(Path(folder), include_excluded=True)
    return BenchResult(folder=str(folder), cases=[run_case(c, robot) for c in cases])


def render(result: BenchResult, *, reasons: int = 1) -> str:
    """The per-case table and the two figures, as plain text."""
    lines = [f"{result.folder}: {len(result.cases)} cases"]
    width = max((len(c.case) for c in result.cases), default=4)
    for c in result.cases:
        mark = "  (negative example: nothing to run)" if c.excluded else ""
        lines.append(f"  {c.case:<{width}}  {c.outcome.label:<12}  {c.score:5.3f}{mark}")
        for reason in c.reasons[:reasons]:
            lines.append(f"  {'':<{width}}    {reason[:160]}")
    counts = ", ".join(f"{o.label} {result.count(o)}" for o in Outcome)
    lines.append(f"  outcomes: {counts}")
    wrong = result.verified_wrong
    lines.append(f"  VERIFIED with score < {result.threshold}: {len(wrong)}"
                 + (f" ({', '.join(c.case for c in wrong)})" if wrong else ""))
    refused = result.right_refused
    lines.append(f"  score 1.0 but REFUSED (negative examples aside): {len(refused)}")
    for c in refused:
        lines.append(f"    {c.case}: {c.reasons[0][:160] if c.reasons else '?'}")
    return "\n".join(lines)
