"""Result types of the benchmark score (FORMAT.md v1): one case, a set of cases.

Computed by :mod:`plateflow.evaluation.score`; shared by ``plateflow score``, the
evaluation harness and reports, so they are defined once, here.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from plateflow.model.empty import empty_dict, empty_list


class OpMisses(BaseModel):
    """What one operation lost in a case: unmatched steps and unsatisfied parameters."""

    model_config = ConfigDict(extra="forbid")

    missing: int = Field(default=0, description="Expected steps of this op left unpaired.")
    extra: int = Field(default=0, description="Predicted steps of this op left unpaired.")
    params: dict[str, int] = Field(
        default_factory=empty_dict,
        description="Paired steps whose expected parameter the prediction did not satisfy.")

    @property
    def total(self) -> int:
        return self.missing + self.extra + sum(self.params.values())


class CaseScore(BaseModel):
    """The FORMAT.md score of one case: ``max(C - P, 0) / T``."""

    model_config = ConfigDict(extra="forbid")

    case: str = ""
    t: float = Field(description="Total credit the expected steps are worth.")
    c: float = Field(description="Credit earned by the aligned pairs.")
    p: float = Field(description="Penalty of the unpaired (over-generated) predictions.")
    score: float
    negative: bool = Field(
        default=False,
        description="A case with no expected step: an empty prediction scores 1, any step 0.")
    misses: dict[str, OpMisses] = Field(default_factory=empty_dict)
    pairs: list[tuple[int, int]] = Field(
        default_factory=empty_list, description="Aligned (expected index, predicted index) pairs.")
    expected: list[dict[str, Any]] = Field(default_factory=empty_list,
                                           description="Expected steps after normalization.")
    predicted: list[dict[str, Any]] = Field(default_factory=empty_list,
                                            description="Predicted steps after normalization.")
    error: str | None = Field(default=None,
                              description="Why the prediction failed, when it did.")

    @property
    def exact(self) -> bool:
        """True when the case scores 1 (within float tolerance)."""
        return self.score >= 1.0 - 1e-9


class ScoreSummary(BaseModel):
    """Scores of a set of cases: the mean and the number of exact cases."""

    model_config = ConfigDict(extra="forbid")

    cases: list[CaseScore] = Field(default_factory=empty_list)
    mean: float = 0.0
    exact: int = 0

    @property
    def count(self) -> int:
        return len(self.cases)

    def misses_by_op(self) -> dict[str, OpMisses]:
        """Misses of all cases added up per operation."""
        total: dict[str, OpMisses] = {}
        for case in self.cases:
            for op, miss in case.misses.items():
                into = total.setdefault(op, OpMisses())
                into.missing += miss.missing
                into.extra += miss.extra
                for param, count in miss.params.items():
                    into.params[param] = into.params.get(param, 0) + count
        return total
