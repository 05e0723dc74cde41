"""What the text makes of a reagent against what the run needs of it (plan.amount_made):
review25 found a VERIFIED run asking for 11.6 mL of an 11 mL working solution."""

from __future__ import annotations

import pytest
from verify_cases import GOOD, run

from plateflow.model.outcome import Outcome

_PREP = "Reagent preparation\n{line}\n\nProcedure\n"


@pytest.mark.parametrize("line", [
    "- Detection antibody working solution: dilute the HRP conjugate 1:1000 in diluent, 2 mL.",
    "- Make 2 mL of HRP-conjugated detection antibody (1:1000 in diluent).",
    "- Prepare 2 ml detection antibody solution, HRP-conjugated, 1:1000 in diluent.",
])
def test_a_batch_smaller_than_the_run_needs_is_a_warning(line):
    outcome, checks, record = run(_PREP.format(line=line) + GOOD)
    assert "plan.amount_made" in checks
    assert outcome is not Outcome.VERIFIED
    finding = next(f for f in record.final.findings if f.check == "plan.amount_made")
    assert "the text makes 2.0 mL" in finding.message and "make at least" in finding.fix


def test_a_batch_that_is_enough_says_nothing():
    line = "- Detection antibody working solution: HRP conjugate 1:1000 in diluent, 10 mL."
    _, checks, _ = run(_PREP.format(line=line) + GOOD)
    assert "plan.amount_made" not in checks


def test_an_amount_moved_into_a_bottle_is_no_batch():
    line = "- Add 1 mL of diluent into the detection antibody vial and dissolve."
    _, checks, _ = run(_PREP.format(line=line) + GOOD)
    assert "plan.amount_made" not in checks
