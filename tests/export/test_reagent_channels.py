"""A reagent larger than one reservoir channel: spread over channels, never refilled mid-addition.

A NEST 12-well column holds 15 mL and keeps 1 mL: 14 mL per fill.  A full plate at 150 µL or
more needs a second column (a third at 300 µL), loaded before the run, so the addition runs
from its first column to its last without a pause; bom.txt, the script header and the
Opentrons liquid definitions say the same per channel.  With no channel free, a refill may
only stand before the addition (topped up at the incubation before), else the export
refuses in one line.
"""

from __future__ import annotations

import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from plateflow.errors import CompileError
from plateflow.export import actions as act
from plateflow.export import build_export
from plateflow.loop.outputs import bom_text
from plateflow.model.layout import default_layout
from plateflow.model.protocol import StructuredProtocol

OPENTRONS = ["opentrons-ot2", "opentrons-flex"]
COLUMN_UL, DEAD_UL = 15000, 1000


def protocol(*steps: dict) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": "channels", "instrument": list(steps)})


def wash() -> dict:
    return {"op": "wash", "reagent": "wash buffer", "volume_ul": 300, "repeats": 2}


def substrate_run(volume: float = 200, wells: list[str] | None = None) -> StructuredProtocol:
    """A timed development: substrate to every well, 15 min, stop, read."""
    target = wells or "all"
    return protocol(wash(),
                    {"op": "dispense", "reagent": "TMB substrate", "volume_ul": volume,
                     "target": target},
                    {"op": "incubate", "duration_s": 900},
                    {"op": "dispense", "reagent": "stop solution", "volume_ul": 50,
                     "target": target},
                    {"op": "read", "mode": "absorbance", "wavelength_nm": 450})


def blocking_run() -> StructuredProtocol:
    """300 µL of blocking buffer into 96 wells: 28.8 mL, three columns."""
    return protocol({"op": "dispense", "reagent": "blocking buffer", "volume_ul": 300},
                    {"op": "incubate", "duration_s": 3600}, wash())


def conjugate_run() -> StructuredProtocol:
    """150 µL of conjugate into 96 wells: 14.4 mL, just over one fill."""
    return protocol(wash(), {"op": "dispense", "reagent": "HRP conjugate", "volume_ul": 150},
                    {"op": "incubate", "duration_s": 3600, "temperature_c": 37}, wash())


CASES = {  # name -> (protocol, liquid, µL drawn, channels)
    "substrate 200 µL": (substrate_run, "TMB substrate", 19200, 2),
    "blocking 300 µL": (blocking_run, "blocking buffer", 28800, 3),
    "conjugate 150 µL": (conjugate_run, "HRP conjugate", 14400, 2),
}


def channels_of(result, liquid: str):
    return [load for load in result.plan.simulation.bill_of_materials.reservoirs
            if load.liquid == liquid]


def plate_dispenses(result, step: int) -> list[int]:
    return [i for i, a in enumerate(result.lowered.actions)
            if isinstance(a, act.Dispense) and a.step == step and a.labware == "plate"]


@pytest.mark.parametrize("platform_id", OPENTRONS)
@pytest.mark.parametrize("case", sorted(CASES))
def test_a_reagent_larger_than_a_channel_is_spread_over_channels(platform_id, case):
    build, liquid, drawn, count = CASES[case]
    result = build_export(build(), default_layout(), platform_id)
    loads = channels_of(result, liquid)
    assert len(loads) == count
    assert sum(load.drawn_ul for load in loads) == pytest.approx(drawn)
    assert sum(load.load_ul for load in loads) == pytest.approx(drawn + count * DEAD_UL)
    for load in loads:  # none overdrawn, each filled with what it gives plus its dead volume
        assert load.load_ul <= COLUMN_UL + 1e-6
        assert load.load_ul == pytest.approx(load.drawn_ul + load.dead_volume_ul)
    # The first channel serves the first draws: it gives all it can before the next starts.
    assert loads[0].drawn_ul > COLUMN_UL - DEAD_UL - 8 * 300
    assert not [a for a in result.lowered.actions if isinstance(a, act.RefillSource)
                and (a.labware, a.well) in {result.plan.backend.position(load.position)
                                           for load in loads}]
    step = next(i for i, s in enumerate(result.plan.protocol.instrument)
                if getattr(s, "reagent", "") == liquid and s.op == "dispense")
    dispenses = plate_dispenses(result, step)
    between = result.lowered.actions[dispenses[0]:dispenses[-1] + 1]
    assert not [a for a in between if isinstance(a, act.Pause | act.RefillSource)]
    assert any(a.parameter == "channels" for a in result.plan.sequence.assumptions)


@pytest.mark.parametrize("platform_id", OPENTRONS)
def test_bom_header_and_liquid_definitions_agree_per_channel(platform_id):
    result = build_export(substrate_run(), default_layout(), platform_id)
    digest = result.plan.sequence.digest()
    bom = bom_text(result.plan.simulation, digest, result.plan.layout)
    assert f"Plan digest: {digest}" in bom and f"Plan digest: {digest}" in result.script
    for load in channels_of(result, "TMB substrate"):
        labware, well = result.plan.backend.position(load.position)
        placement = result.plan.backend.labware[labware]
        row = next(line for line in bom.splitlines()
                   if re.match(rf"\s*{load.position}\s", line))
        assert f"{load.load_ul:.0f}" in row.split()
        header = next(line for line in result.loads() if f"(position {load.position})" in line)
        assert header.startswith(f"{placement.label} {well}: {load.load_ul / 1000:.3g} mL")
        assert "refill" not in header
        assert header in result.script
        assert f"{labware}[{well!r}].load_liquid(" in result.script.replace('"', "'")
        assert re.search(rf"\[{well!r}\]\.load_liquid\(liquid_\d+, {load.load_ul:g}\)",
                         result.script)
    # One liquid definition for the substrate, loaded into both channels.
    assert result.script.count("define_liquid('TMB substrate'") == 1


@pytest.mark.parametrize("platform_id", OPENTRONS)
def test_a_light_sensitive_reagent_is_loaded_into_all_its_channels_at_its_pause(platform_id):
    run = protocol(wash(), {"op": "dispense", "reagent": "TMB substrate", "volume_ul": 200},
                   {"op": "incubate", "duration_s": 900, "dark": True},
                   {"op": "dispense", "reagent": "stop solution", "volume_ul": 50},
                   {"op": "read", "mode": "absorbance", "wavelength_nm": 450})
    result = build_export(run, default_layout(), platform_id)
    loads = channels_of(result, "TMB substrate")
    assert len(loads) == 2 and all(load.loaded_at_pause for load in loads)
    places = [f"{result.plan.backend.labware[lw].label} {well} (position {load.position}: "
              f"{load.load_ul / 1000:.3g} mL)"
              for load in loads for lw, well in [result.plan.backend.position(load.position)]]
    assert any(f"Load TMB substrate into {places[0]} and {places[1]} now" in p
               for p in result.lowered.pauses)


def _crowded(shared: bool) -> StructuredProtocol:
    """Eleven small reagents take eleven of the twelve columns: one is left for the big
    one.  ``shared``: the big one is added twice (2 x 9.6 mL), else once at 200 µL."""
    small = [{"op": "dispense", "reagent": f"additive {n}", "volume_ul": 20,
              "target": [f"{r}{n}" for r in "ABCDEFGH"]} for n in range(1, 12)]
    if shared:
        big = [{"op": "dispense", "reagent": "assay buffer", "volume_ul": 100},
               {"op": "incubate", "duration_s": 1800},
               {"op": "dispense", "reagent": "assay buffer", "volume_ul": 100}]
        return protocol(wash(), *small, *big)
    return protocol(wash(), *small[:10], {"op": "dispense", "reagent": "TMB substrate",
                                  "volume_ul": 200},
                    {"op": "incubate", "duration_s": 900},
                    {"op": "dispense", "reagent": "stop solution", "volume_ul": 50},
                    {"op": "read", "mode": "absorbance", "wavelength_nm": 450})


@pytest.mark.parametrize("platform_id", OPENTRONS)
def test_no_free_channel_a_timed_addition_over_one_fill_is_refused_in_one_line(platform_id):
    with pytest.raises(CompileError) as caught:
        build_export(_crowded(shared=False), default_layout(), platform_id)
    message = str(caught.value)
    assert "\n" not in message
    assert message.startswith("step 12 (dispense): TMB substrate in reagent reservoir A11")
    assert "19.2 mL" in message and "14 mL" in message
    assert "develop" in message and "fewer wells" in message and "larger reservoir" in message


@pytest.mark.parametrize("platform_id", OPENTRONS)
def test_no_free_channel_a_refill_is_moved_before_the_addition(platform_id):
    result = build_export(_crowded(shared=True), default_layout(), platform_id)
    loads = channels_of(result, "assay buffer")
    assert len(loads) == 1  # no column left for a second one
    refills = [i for i, a in enumerate(result.lowered.actions)
               if isinstance(a, act.RefillSource)
               and (a.labware, a.well) == result.plan.backend.position(loads[0].position)]
    assert len(refills) == 1
    second = plate_dispenses(result, 14)
    assert refills[0] < second[0]  # topped up at the incubation, before the addition
    between = result.lowered.actions[second[0]:second[-1] + 1]
    assert not [a for a in between if isinstance(a, act.Pause | act.RefillSource)]


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(volume=st.integers(min_value=20, max_value=300), columns=st.integers(1, 12),
       platform_id=st.sampled_from(OPENTRONS))
def test_property_no_channel_overdrawn_and_no_pause_inside_the_timed_addition(
        volume, columns, platform_id):
    wells = [f"{r}{c}" for c in range(1, columns + 1) for r in "ABCDEFGH"]
    result = build_export(substrate_run(volume, wells), default_layout(), platform_id)
    loads = channels_of(result, "TMB substrate")
    demand = volume * len(wells)
    assert sum(load.drawn_ul for load in loads) == pytest.approx(demand)
    assert all(load.load_ul <= COLUMN_UL + 1e-6 for load in loads)
    assert len(loads) == 1 if demand + DEAD_UL <= COLUMN_UL else len(loads) >= 2
    first = plate_dispenses(result, 1)[0]
    last = plate_dispenses(result, 3)[-1]  # to the stop's last well: the timed development
    assert not [a for a in result.lowered.actions[first:last + 1]
                if isinstance(a, act.Pause | act.RefillSource)]


def twice_blocked() -> StructuredProtocol:
    """300 µL of blocking buffer twice over a full plate: 57.6 mL, more than a 60 mL
    trough gives above its 3 mL dead volume."""
    block = {"op": "dispense", "reagent": "blocking buffer", "volume_ul": 300}
    return protocol(wash(), block, {"op": "incubate", "duration_s": 600}, wash(), block)


def test_the_starlet_spreads_a_buffer_over_two_of_its_60_ml_troughs():
    result = build_export(twice_blocked(), default_layout(), "pylabrobot-starlet")
    loads = channels_of(result, "blocking buffer")
    places = [load.place for load in loads]
    assert places == ["reagent trough 1 A1", "reagent trough 2 A1"]  # same kind, next one
    assert sum(load.drawn_ul for load in loads) == pytest.approx(2 * 300 * 96)
    assert all(load.load_ul <= 60000 for load in loads)
    assert not any(p.startswith("Refill reagent") for p in result.lowered.pauses)
    assert not [line for line in result.loads() if "refill" in line]


@pytest.mark.robots
def test_pylabrobot_runs_the_two_trough_buffer_with_the_same_ledger():
    result = build_export(twice_blocked(), default_layout(), "pylabrobot-starlet", verify=True)
    assert result.replay is not None and not result.replay.differences


@pytest.mark.robots
@pytest.mark.parametrize("platform_id", OPENTRONS)
def test_opentrons_runs_the_two_channel_substrate_with_the_same_ledger(platform_id):
    result = build_export(substrate_run(), default_layout(), platform_id, verify=True)
    assert result.replay is not None and not result.replay.differences
    assert len(channels_of(result, "TMB substrate")) == 2
