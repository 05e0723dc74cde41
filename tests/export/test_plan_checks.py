"""The checks judge the plan the export lowers: its platform, clock and plate home."""

from __future__ import annotations

from plateflow.export.plan import prepare
from plateflow.export.verdict import judge
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.model.render import render_tagged
from plateflow.validate.subject import Subject
from plateflow.validate.symbolic import SymbolicValidator

LAYOUT = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample="pool")
                            for r in "ABCDEFGH" for c in range(1, 7)])


def shaken_elisa(limit_s: float | None = None) -> StructuredProtocol:
    read = {"op": "read", "wavelength_nm": 450}
    if limit_s is not None:
        read |= {"within_s": limit_s, "within_of": "stop solution"}
    return StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "conjugate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 1800, "shake_rpm": 500},
        {"op": "wash", "repeats": 2, "volume_ul": 250},
        {"op": "dispense", "reagent": "TMB substrate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 900},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": 50}, read]})


def subject(plan, platform=None) -> Subject:
    return Subject(text=render_tagged(plan.protocol), layout=plan.layout,
                   protocol=plan.protocol, sequence=plan.sequence,
                   simulation=plan.simulation, platform=platform)


def order_findings(verdict) -> list[str]:
    return [f.line() for f in verdict.findings if f.criterion == "execution_order"]


def test_the_plate_on_the_heater_shaker_is_judged_with_its_home():
    plan = prepare(shaken_elisa(), LAYOUT, "opentrons-ot2")
    assert plan.platform.home.slot == "shaker"
    validator = SymbolicValidator(load_platform("opentrons-ot2"),
                                  reference=lambda _text: None, assay="generic")
    # The platform file's own home (slot 2) would call the shaking and the read path wrong.
    assert order_findings(validator.validate(subject(plan)))
    assert not order_findings(validator.validate(subject(plan, plan.platform)))
    assert not order_findings(judge(plan))  # plateflow export judges the plan it writes


def test_the_read_time_limit_is_checked_on_the_clock_of_the_plan_platform():
    plan = prepare(shaken_elisa(limit_s=600), LAYOUT, "opentrons-ot2")
    validator = SymbolicValidator(plan.platform, reference=lambda _text: None,
                                  assay="generic")
    assert not [f for f in validator.validate(subject(plan)).findings
                if f.check == "plan.time_limit"]
    # The same commands on a robot whose pipetting is three times slower (another pipette
    # set's timings): 48 wells of stop solution then take longer than the kit's 10 min.
    durations = {op: s * 3 for op, s in plan.platform.durations_s.items()}
    slower = plan.platform.model_copy(update={"durations_s": durations})
    late = [f for f in validator.validate(subject(plan, slower)).findings
            if f.check == "plan.time_limit"]
    assert late and late[0].severity == "error"
    assert "within 10.0 min of stop solution" in late[0].message
