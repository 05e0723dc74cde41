"""Property tests: random valid protocols on random layouts compile and simulate cleanly.

The generator keeps every protocol physically valid for the reference robot (volumes fit
the wells, liquids fit the reservoir, tips fit the racks), so any CompileError or
rejection is a bug.  Conservation is checked against an independent oracle of what each
step puts into each well.
"""

from __future__ import annotations

from collections import defaultdict

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from plateflow.compile import compile_protocol, format_listing, rule_table
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    LidStep,
    ReadStep,
    RemoveStep,
    ShakeStep,
    StructuredProtocol,
    WashStep,
)
from plateflow.model.quantities import room_temperature
from plateflow.model.selection import names_wells
from plateflow.simulate import simulate

PLATFORM = load_platform("bioforge")
SETTINGS = settings(max_examples=40, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

LIQUIDS = [
    (WellRole.BLANK, None, None), (WellRole.CALIBRANT, 1, None), (WellRole.CALIBRANT, 2, None),
    (WellRole.CALIBRANT, 3, None), (WellRole.SAMPLE, None, "S1"), (WellRole.SAMPLE, None, "S2"),
    (WellRole.SAMPLE, None, "S3"), (WellRole.CONTROL, None, "Q1"),
]


@st.composite
def layouts(draw, sizes=(96, 384)) -> PlateLayout:
    """Rectangles of wells (so neighbours are common), each filled by one or mixed liquids."""
    plate = PlateFormat(size=draw(st.sampled_from(sizes)))
    chosen: dict[str, tuple] = {}
    for _ in range(draw(st.integers(1, 4))):
        r0 = draw(st.integers(0, plate.rows - 1))
        r1 = draw(st.integers(r0, min(plate.rows - 1, r0 + 7)))
        c0 = draw(st.integers(0, plate.columns - 1))
        c1 = draw(st.integers(c0, min(plate.columns - 1, c0 + 11)))
        uniform = draw(st.booleans())
        liquid = draw(st.sampled_from(LIQUIDS))
        for r in range(r0, r1 + 1):
            for c in range(c0, c1 + 1):
                kind = liquid if uniform else draw(st.sampled_from(LIQUIDS))
                chosen[f"{plate.row_names()[r]}{c + 1}"] = kind
    wells = [WellAssignment(well=w, role=role, level=level, sample=sample)
             for w, (role, level, sample) in chosen.items()]
    return PlateLayout(plate=plate, wells=wells)


@st.composite
def protocols(draw, layout: PlateLayout, max_pipetting: int = 8) -> StructuredProtocol:
    """A random valid protocol for ``layout``, tracking the worst-case well volume."""
    capacity = PLATFORM.well_capacity(layout.plate.size)
    used = layout.used_wells()
    roles = {w.role for w in layout.wells}
    targets = ["all"] + [name for name, role in (
        ("standards", WellRole.CALIBRANT), ("samples", WellRole.SAMPLE),
        ("blanks", WellRole.BLANK), ("controls", WellRole.CONTROL)) if role in roles]
    steps: list = []
    fullest = 0.0        # most any well can hold now
    all_touched = False  # every used well has been filled by the run
    reagents = 0
    layout_dispensed = False
    pipetting = 0
    wash_total = 0.0
    for _ in range(draw(st.integers(1, 8))):
        choices = ["incubate", "shake", "read", "lid"]
        if pipetting < max_pipetting:
            choices += ["wash", "remove"]
            if reagents < 4:
                choices.append("dispense")
            if not layout_dispensed:
                choices.append("layout")
        op = draw(st.sampled_from(choices))
        room = capacity - fullest
        if op in {"dispense", "layout"} and room < 1:
            op = "wash"
        if op == "dispense":
            target = draw(st.one_of(st.sampled_from(targets),
                                    st.lists(st.sampled_from(used), min_size=1, max_size=6)))
            volume = draw(st.integers(1, int(room)))
            reagents += 1
            steps.append(DispenseStep(reagent=f"reagent {reagents}", volume_ul=volume,
                                      target=target))
            fullest += volume
            all_touched = all_touched or target == "all"
        elif op == "layout":
            volume = draw(st.integers(1, int(room)))
            layout_dispensed = True
            steps.append(DispenseStep(reagent="standard or sample", volume_ul=volume,
                                      from_layout=True, target="sample_like"))
            fullest += volume
            all_touched = True
        elif op == "wash":
            volume = draw(st.integers(1, int(capacity)))
            repeats = draw(st.integers(1, 4))
            if wash_total + volume * repeats * len(used) > 900_000:
                continue
            wash_total += volume * repeats * len(used)
            steps.append(WashStep(repeats=repeats, volume_ul=volume))
            fullest, all_touched = 0.0, True
        elif op == "remove":
            stated = draw(st.one_of(st.none(), st.integers(1, int(capacity)))) \
                if all_touched else draw(st.integers(1, int(capacity)))
            steps.append(RemoveStep(volume_ul=stated))
            if stated is None:
                fullest = 0.0
            all_touched = True
        elif op == "incubate":
            temperature = draw(st.sampled_from([None, "RT", 37.0, 4.0]))
            temp = room_temperature() if temperature == "RT" else temperature
            rpm = draw(st.one_of(st.none(), st.integers(100, 2000))) \
                if temperature in (None, "RT") else None
            steps.append(IncubateStep(duration_s=draw(st.integers(1, 36_000)),
                                      temperature_c=temp, shake_rpm=rpm,
                                      covered=draw(st.sampled_from([None, True]))))
        elif op == "shake":
            steps.append(ShakeStep(duration_s=draw(st.integers(1, 600)),
                                   speed_rpm=draw(st.integers(100, 2000))))
        elif op == "read":
            steps.append(ReadStep(wavelength_nm=draw(st.integers(230, 1000)),
                                  reference_nm=draw(st.lists(st.integers(230, 1000),
                                                             max_size=1))))
        else:
            steps.append(LidStep(action=draw(st.sampled_from(["on", "off"]))))
        pipetting += op in {"dispense", "layout", "wash", "remove"}
    if not steps:
        steps.append(ReadStep(wavelength_nm=450))
    return StructuredProtocol(instrument=steps)


def expected_additions(protocol: StructuredProtocol, layout: PlateLayout):
    """Oracle: (well, step, liquid) -> µL added, and each well's final volume."""
    added: dict[tuple[str, int, str], float] = defaultdict(float)
    volume: dict[str, float] = defaultdict(float)
    touched: set[str] = set()
    given_own: set[str] = set()  # blank/control wells a reservoir step named: their liquid
    for index, step in enumerate(protocol.instrument):
        if isinstance(step, DispenseStep):
            wells = list(dict.fromkeys(layout.select(step.target)))
            if step.from_layout and step.target == "sample_like":
                wells = [w for w in wells if w not in given_own]
            elif not step.from_layout and names_wells(step.target):
                given_own.update(w for w in wells if layout.get(w).role in (
                    WellRole.BLANK, WellRole.CONTROL))
            for well in wells:
                liquid = layout.get(well).liquid() if step.from_layout else step.reagent
                added[(well, index, liquid)] += step.volume_ul
                volume[well] += step.volume_ul
                touched.add(well)
        elif isinstance(step, WashStep):
            for well in layout.select(step.target):
                added[(well, index, step.reagent)] += step.repeats * step.volume_ul
                volume[well] = 0.0
                touched.add(well)
        elif isinstance(step, RemoveStep):
            for well in layout.select(step.target):
                if step.volume_ul is None or well not in touched:
                    volume[well] = 0.0  # emptied, or a preload taken out again
                else:
                    volume[well] = max(0.0, volume[well] - step.volume_ul)
                touched.add(well)
    return added, volume


def measured_additions(result):
    added: dict[tuple[str, int, str], float] = defaultdict(float)
    for well, ledger in result.wells.items():
        for entry in ledger.entries:
            if entry.kind == "add" and entry.index >= 0:
                added[(well, entry.step, entry.liquid)] += entry.volume_ul
    return added


@st.composite
def cases(draw, sizes=(96, 384), max_pipetting=8):
    layout = draw(layouts(sizes))
    return layout, draw(protocols(layout, max_pipetting))


def _check(layout, protocol, policy):
    sequence = compile_protocol(protocol, layout, PLATFORM, tip_policy=policy)
    result = simulate(sequence, PLATFORM)
    assert result.ok, (result.rejection, protocol.model_dump_json())
    expected, final = expected_additions(protocol, layout)
    measured = measured_additions(result)
    assert set(measured) == {k for k, v in expected.items() if v > 0}
    for key, volume in expected.items():
        assert measured[key] == pytest.approx(volume, rel=1e-9, abs=1e-9), key
    for well in layout.used_wells():
        ledger = result.wells.get(well)
        got = ledger.final_volume_ul if ledger else 0.0
        assert got == pytest.approx(final[well], abs=1e-6), well
    assert result.plate_location == "main/sample_plate"
    assert all(c.step is not None and c.rule for c in sequence.commands)
    rows = rule_table(protocol, sequence)
    assert sum(r.commands for r in rows) == len(sequence.commands)
    assert f"[{len(protocol.instrument)}]" in format_listing(protocol, sequence)
    return sequence, result


@SETTINGS
@given(case=cases(), policy=st.sampled_from(["per-liquid", "reuse"]))
def test_valid_protocols_compile_simulate_and_conserve_liquid(case, policy):
    layout, protocol = case
    _check(layout, protocol, policy)


@SETTINGS
@given(case=cases(sizes=(96,), max_pipetting=3))
def test_fresh_tips_per_well_also_simulate_cleanly(case):
    layout, protocol = case
    _check(layout, protocol, "per-well")


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(case=cases(sizes=(96,)), data=st.data())
def test_dropping_any_install_is_rejected_right_there(case, data):
    layout, protocol = case
    sequence = compile_protocol(protocol, layout, PLATFORM)
    installs = [i for i, c in enumerate(sequence.commands) if c.op == "INSTALL"]
    if not installs:
        return
    index = data.draw(st.sampled_from(installs))
    kept = sequence.commands[:index] + sequence.commands[index + 1:]
    result = simulate(sequence.model_copy(update={"commands": kept}), PLATFORM)
    assert not result.ok
    assert result.rejection.index == index
    assert "without a tip" in result.rejection.reason


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(case=cases(sizes=(96,)), data=st.data(), factor=st.floats(1.5, 10))
def test_overfilling_any_plate_dispense_is_caught(case, data, factor):
    """Scale one plate DISPENSE past what the tip holds: the simulator must stop there."""
    layout, protocol = case
    sequence = compile_protocol(protocol, layout, PLATFORM)
    dispenses = [i for i, c in enumerate(sequence.commands)
                 if c.op == "DISPENSE" and c.dest.kind == "plate"]
    if not dispenses:
        return
    index = data.draw(st.sampled_from(dispenses))
    commands = list(sequence.commands)
    commands[index] = commands[index].model_copy(
        update={"volume_ul": commands[index].volume_ul * factor})
    result = simulate(sequence.model_copy(update={"commands": commands}), PLATFORM)
    assert not result.ok and result.rejection.index == index
    assert "tip holds only" in result.rejection.reason
