"""A substrate needs time in the wells before its stop or read (check assay.substrate_develops):
a run that stops or reads at once after it is not VERIFIED; a kinetic read from the start is."""

from __future__ import annotations

import pytest
from verify_cases import GOOD, run

from plateflow.model.outcome import Outcome

DEVELOP = "8. Incubate for 15 minutes at room temperature in the dark.\n"


def test_the_good_sandwich_elisa_has_no_such_finding():
    outcome, checks, _ = run(GOOD)
    assert outcome is Outcome.VERIFIED and "assay.substrate_develops" not in checks


@pytest.mark.parametrize("text", [
    GOOD.replace(DEVELOP, ""),  # the development left out: stop right after TMB
    GOOD.replace(DEVELOP, "").replace("9. Add 50 µL of stop solution to each well.\n", ""),
    GOOD.replace("7. Add 100 µL of TMB substrate to each well.\n" + DEVELOP,
                 "7. Add 100 µL of TMB substrate to each well and stop the reaction with 50 µL "
                 "of stop solution.\n").replace("9. Add 50 µL of stop solution to each well.\n",
                                                ""),
])
def test_a_stop_or_read_right_after_the_substrate_is_not_verified(text):
    outcome, checks, _ = run(text)
    assert outcome is not Outcome.VERIFIED
    assert "assay.substrate_develops" in checks


def test_a_kinetic_read_from_the_substrate_on_times_the_reaction_itself():
    text = ("Kinetic substrate assay\n1. Add 100 µL of sample to each well.\n"
            "2. Add 50 µL of pNPP substrate to each well.\n"
            "3. Immediately read absorbance at 405 nm every 1 min for 20 min.\n")
    _, checks, _ = run(text)
    assert "assay.substrate_develops" not in checks
