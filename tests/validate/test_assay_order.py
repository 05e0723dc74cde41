"""Assay order (check assay.role_order): "A must follow B" from assays/roles.yaml."""

from __future__ import annotations

from pathlib import Path

import pytest
from verify_cases import GOOD, run

from plateflow.assays import family, order_rules, reagent_role
from plateflow.model.layout_io import parse_layout_csv
from plateflow.model.outcome import Outcome
from plateflow.model.protocol import StructuredProtocol
from plateflow.validate.assay import role_of
from plateflow.validate.assay_order import check_role_order

DATA = Path(__file__).parent / "data"


def test_the_reviewers_stop_before_substrate_is_not_verified():
    layout = parse_layout_csv((DATA / "e_layout.csv").read_text("utf-8"))
    outcome, checks, record = run((DATA / "e2_stop_first.txt").read_text("utf-8"), layout)
    assert outcome is not Outcome.VERIFIED
    assert "assay.role_order" in checks
    finding = next(f for f in record.final.findings if f.check == "assay.role_order")
    assert finding.severity == "error"
    assert "stop solution" in finding.message and "TMB substrate" in finding.message


@pytest.mark.parametrize("old, new", [
    # the stop moved before the substrate, three ways of saying it
    ("7. Add 100 µL of TMB substrate to each well.\n8. Incubate for 15 minutes at room "
     "temperature in the dark.\n9. Add 50 µL of stop solution to each well.\n",
     "7. Stop the reaction with 50 µL of 2 N sulfuric acid per well.\n8. Pipette 100 µL of "
     "TMB substrate into each well.\n9. Incubate for 15 minutes at room temperature in the "
     "dark.\n"),
    ("9. Add 50 µL of stop solution to each well.\n", ""),
    ("7. Add 100 µL of TMB substrate to each well.",
     "7. Add 50 µL of stop solution to each well, then add 100 µL of TMB substrate to each "
     "well."),
])
def test_a_stop_before_its_substrate_is_not_verified(old, new):
    assert old in GOOD
    text = GOOD.replace(old, new)
    if not new:  # the stop goes first of all, right after the samples
        text = text.replace("2. Incubate for 2 hours", "2. Add 50 µL of stop solution to each "
                            "well. Incubate for 2 hours")
    outcome, checks, _ = run(text)
    assert outcome is not Outcome.VERIFIED
    assert "assay.role_order" in checks


def test_the_right_order_has_no_finding():
    outcome, checks, _ = run(GOOD)
    assert outcome is Outcome.VERIFIED
    assert "assay.role_order" not in checks


def _protocol(*steps: dict) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"instrument": list(steps)})


SAMPLES = {"op": "dispense", "reagent": "samples", "from_layout": True, "volume_ul": 100}
TMB = {"op": "dispense", "reagent": "TMB substrate", "volume_ul": 100}
STOP = {"op": "dispense", "reagent": "stop solution", "volume_ul": 50}
HRP = {"op": "dispense", "reagent": "HRP conjugate", "volume_ul": 100}
WASH = {"op": "wash", "repeats": 3, "volume_ul": 300}
WAIT = {"op": "incubate", "duration_s": 3600}
READ = {"op": "read", "wavelength_nm": 450}


@pytest.mark.parametrize("steps, rule, severity", [
    ((SAMPLES, WAIT, WASH, STOP, TMB, READ), "stop_after_substrate", "error"),
    ((SAMPLES, WAIT, WASH, HRP, WAIT, WASH, STOP, READ), "stop_after_substrate", "warning"),
    ((TMB, WAIT, HRP, WAIT, WASH, STOP, READ), "substrate_after_binding", "error"),
])
def test_each_rule_names_both_steps(steps, rule, severity):
    protocol = _protocol(*steps)
    found = check_role_order(family("sandwich_elisa"), protocol.instrument, role_of)
    assert [f.severity for f in found] == [severity]
    assert f"step [{found[0].location.step + 1}]" in found[0].message
    if severity == "error":
        assert found[0].message.count("step [") == 2
    assert any(r.id == rule for r in order_rules())


def test_the_conjugate_rule_is_for_elisa_families_only():
    protocol = _protocol(TMB, WAIT, STOP, READ)
    assert check_role_order(family("colorimetric"), protocol.instrument, role_of) == []
    assert check_role_order(family("sandwich_elisa"), protocol.instrument, role_of)


@pytest.mark.parametrize("name", [
    "CPRG working solution", "ONPG in Z buffer", "4-MUG substrate mix",
    "p-nitrophenyl phosphate (pNPP)", "nitrocefin 100 uM", "Ac-DEVD-AMC",
])
def test_an_enzyme_substrate_named_by_its_compound_is_a_substrate(name):
    assert reagent_role(name) == "substrate"
