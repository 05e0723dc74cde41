"""Resource stops (full racks, a refill, an emptied waste) stand where the wells can wait:
during an incubation, never inside a wash or a timed development (plateflow.export.resources)."""

from __future__ import annotations

import pytest
from full_plate import full_plate_layout

from plateflow.export import actions as act
from plateflow.export.lowering import lower
from plateflow.export.plan import prepare
from plateflow.model.protocol import StructuredProtocol

WASH = {"op": "wash", "repeats": 5, "volume_ul": 300}
WARM = {"op": "incubate", "duration_s": 3600, "temperature_c": 37}
RESOURCE = ("Refill wash", "Empty the", "Replace the")


def five_wash_elisa() -> StructuredProtocol:
    """Four layers with five 300 µL washes each on a full plate: the wash trough and the
    waste run out more than once."""
    return StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "coating antigen", "volume_ul": 100}, WARM, WASH,
        {"op": "dispense", "reagent": "blocking buffer", "volume_ul": 200}, WARM, WASH,
        {"op": "dispense", "reagent": "sample", "from_layout": True, "volume_ul": 100}, WARM,
        WASH, {"op": "dispense", "reagent": "HRP conjugate", "volume_ul": 100}, WARM, WASH,
        {"op": "dispense", "reagent": "TMB substrate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 900},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": 50},
        {"op": "read", "wavelength_nm": 450}]})


@pytest.fixture(scope="module", params=["opentrons-ot2", "pylabrobot-starlet"])
def lowered_plan(request):
    plan = prepare(five_wash_elisa(), full_plate_layout(), request.param)
    return plan, lower(plan)[0]


def _resource_pauses(plan, lowered):
    return [(a.step, plan.protocol.instrument[a.step].op, a.message)
            for a in lowered.actions if isinstance(a, act.Pause)
            and any(r in part for part in act.requests_of(a.message) for r in RESOURCE)]


def test_no_resource_stop_inside_a_wash_or_the_development(lowered_plan):
    plan, lowered = lowered_plan
    stops = _resource_pauses(plan, lowered)
    assert stops, "the run should need the trough refilled and the waste emptied"
    for step, op, message in stops:
        assert op == "incubate" and step != 13, (step, op, message)  # 13: TMB developing
        assert "ahead of the wash" in message


def test_stops_at_one_incubation_are_one_pause(lowered_plan):
    plan, lowered = lowered_plan
    steps = [step for step, _, _ in _resource_pauses(plan, lowered)]
    assert len(steps) == len(set(steps))  # the waste and the trough: one trip each time


@pytest.mark.robots
@pytest.mark.parametrize("platform", ["opentrons-ot2", "pylabrobot-starlet"])
def test_the_script_with_early_stops_runs_on_the_vendor_simulator(platform):
    from plateflow.export import build_export

    # raises when the vendor's simulator refuses it or its per-well ledger disagrees
    result = build_export(five_wash_elisa(), full_plate_layout(), platform, verify=True)
    assert "ahead of the wash" in result.script
    assert result.replay is not None and result.replay.differences == []
