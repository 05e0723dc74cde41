"""Washes of short columns on the robots with an 8-channel pipette: whole columns with the
plate's free wells (partial nozzle layouts cannot park a wash's tip sets on Opentrons
8.8), the pre-wash emptying with partial pickups, the tip sets kept for the next wash,
and the last emptying handed over to a well-by-well addition (compile/wash_columns.py,
compile/wash_handoff.py)."""

from __future__ import annotations

import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from plateflow.compile.rules import WASH
from plateflow.export import build_export
from plateflow.export.plan import prepare
from plateflow.model.commands import Aspirate, Dispense, Eject, Install, PlateWells
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol

LEVELS = "ABCDEFG"


def _curve_layout(sample_rows: str = "ABC") -> PlateLayout:
    """A standard curve of 7 levels in rows A-G of columns 1-2 (duplicates side by side),
    samples in the first rows of column 3: every column short, row H unused."""
    wells = [WellAssignment(well=f"{row}{col}", role=WellRole.CALIBRANT, level=n + 1,
                            concentration=800 / 2 ** n, replicate=col)
             for n, row in enumerate(LEVELS) for col in (1, 2)]
    wells += [WellAssignment(well=f"{row}3", role=WellRole.SAMPLE, sample=f"X{n + 1}")
              for n, row in enumerate(sample_rows)]
    return PlateLayout(wells=wells, name="curve in short columns")


def _assay(first_wash: bool = True) -> StructuredProtocol:
    steps = ([{"op": "wash", "volume_ul": 250, "repeats": 2}] if first_wash else []) + [
        {"op": "dispense", "reagent": "standards and samples", "from_layout": True,
         "volume_ul": 80},
        {"op": "incubate", "duration_s": 1800},
        {"op": "wash", "volume_ul": 250, "repeats": 3},
        {"op": "dispense", "reagent": "tracer conjugate", "volume_ul": 80},
        {"op": "incubate", "duration_s": 1200},
        {"op": "wash", "volume_ul": 250, "repeats": 3},
        {"op": "dispense", "reagent": "chromogen", "volume_ul": 80},
        {"op": "read", "wavelength_nm": 405}]
    return StructuredProtocol.model_validate({"kit_title": "Curve in short columns",
                                              "instrument": steps})


@pytest.fixture(scope="module")
def ot2():
    return prepare(_assay(), _curve_layout(), "opentrons-ot2")


def _wash_groups(plan, op=Dispense):
    return [c.dest.wells if op is Dispense else c.source.wells
            for c in plan.sequence.commands
            if isinstance(c, op) and c.rule == WASH
            and isinstance(c.dest if op is Dispense else c.source, PlateWells)]


def test_short_columns_are_washed_whole_with_their_free_wells(ot2):
    fills = _wash_groups(ot2)
    assert fills and all(len(g) == 8 for g in fills)  # no well-by-well wash any more
    assert {tuple(g) for g in fills} == {tuple(f"{r}{c}" for r in "ABCDEFGH")
                                         for c in (1, 2, 3)}
    assert ot2.simulation.ok
    # the free wells are filled and emptied every cycle: they end empty
    for well in ("H1", "H2", "D3", "H3"):
        assert ot2.simulation.wells[well].final_volume_ul == 0
    lines = [a.message for a in ot2.sequence.assumptions if a.parameter == "wash_wells"]
    assert len(lines) == 3 and all("H1, H2, D3" in line for line in lines)
    assert any(w.startswith("washes (steps 1, 4, 7)") and "do not keep them" in w
               for w in ot2.warnings)  # the script header says it once


def test_the_pre_wash_emptying_takes_short_columns_with_partial_pickups(ot2):
    commands = ot2.sequence.commands
    # step 4 (index 3) empties the wells first: columns of 7 with 7 nozzles
    empties = [c.source.wells for c in commands if c.step == 3 and isinstance(c, Aspirate)
               and isinstance(c.source, PlateWells)]
    assert [len(g) for g in empties[:2]] == [7, 7]  # column 3's three wells: singles
    # a partial layout never parks its tips (Opentrons refuses it)
    installs = [c for c in commands if isinstance(c, Install | Eject)]
    for before, after in zip(installs, installs[1:], strict=False):
        if isinstance(before, Install) and 1 < len(before.tips) < 8 and isinstance(after, Eject):
            assert not after.park


def test_the_wash_tip_sets_serve_every_wash_of_the_run(ot2):
    full = {tuple(c.tips) for c in ot2.sequence.commands
            if isinstance(c, Install) and len(c.tips) == 8}
    assert len(full) == 2  # one fill set, one emptying set for the three washes


def test_the_dry_time_counts_the_layouts_wells_only(ot2):
    used = set(_curve_layout().used_wells())
    assert ot2.simulation.longest_empty_well in used
    assert ot2.simulation.longest_empty_s < 180


def test_a_well_by_well_addition_takes_over_the_last_emptying_column_by_column(ot2):
    # step 1's last emptying of a column, then the curve's wells of that column (step 2)
    emptied: dict[str, int] = {}  # column -> index of its last emptying in step 1
    added: dict[str, int] = {}  # column -> index of its first addition in step 2
    for i, c in enumerate(ot2.sequence.commands):
        if c.step == 0 and isinstance(c, Aspirate) and isinstance(c.source, PlateWells):
            emptied[c.source.wells[0][1:]] = i
        elif c.step == 1 and isinstance(c, Dispense) and isinstance(c.dest, PlateWells):
            added.setdefault(c.dest.wells[0][1:], i)
    assert emptied["1"] < added["1"] < emptied["2"] < added["2"] < emptied["3"] < added["3"]
    assert any(a.parameter == "order" and "alternate column by column" in a.message
               for a in ot2.sequence.assumptions)


def test_a_used_well_outside_the_wash_is_never_washed_with_a_column():
    layout = _curve_layout()
    layout.wells.append(WellAssignment(well="H1", role=WellRole.BLANK))
    protocol = StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "coating", "volume_ul": 100, "target": "standards"},
        {"op": "wash", "volume_ul": 200, "repeats": 2, "target": "standards"},
        {"op": "dispense", "reagent": "chromogen", "volume_ul": 50},
        {"op": "read", "wavelength_nm": 405}]})
    plan = prepare(protocol, layout, "opentrons-ot2")
    washed = {w for g in _wash_groups(plan) for w in g}
    assert "H1" not in washed and "H2" in washed  # the blank stays dry, H2 is free
    assert plan.simulation.wells["H1"].entries[0].liquid == "chromogen"


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sets(st.sampled_from([f"{r}{c}" for r in "ABCDEFGH" for c in range(1, 5)]),
               min_size=2, max_size=20))
def test_any_layout_washes_only_free_wells_besides_its_own(wells):
    layout = PlateLayout(wells=[WellAssignment(well=w, role=WellRole.SAMPLE, sample="S")
                                for w in sorted(wells)], name="random")
    protocol = StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "antigen", "volume_ul": 100},
        {"op": "wash", "volume_ul": 200, "repeats": 2},
        {"op": "dispense", "reagent": "substrate", "volume_ul": 50}]})
    plan = prepare(protocol, layout, "opentrons-flex")
    assert plan.simulation.ok
    for well, ledger in plan.simulation.wells.items():
        if well not in wells:  # a free well: only wash liquid, and it ends empty
            assert {e.liquid for e in ledger.entries} <= {"wash buffer"}
            assert ledger.final_volume_ul == 0


@pytest.mark.robots
@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex"])
def test_short_column_washes_run_on_opentrons_with_agreeing_ledgers(platform_id):
    result = build_export(_assay(), _curve_layout(), platform_id, verify=True)
    script = result.script
    assert "style=protocol_api.PARTIAL_COLUMN" in script
    assert "style=protocol_api.ALL" in script
    # the wash's sets are whole columns, re-picked where they were parked
    assert re.search(r"\.return_tip\(\)\n\s+\w+\.pick_up_tip\(tips_\d+\['A\d+'\]\)", script)
    assert "(continued)" in script  # the handed-over wash says it comes back
    assert result.replay is not None and result.replay.differences == []


@pytest.mark.robots
def test_on_the_starlet_one_pipette_holds_tips_at_a_time_and_the_ledgers_agree():
    # channel 1 is the first of the eight: the wash's emptying set waits in its rack
    # spots while the single channel adds the curve, then comes back for the next column
    result = build_export(_assay(), _curve_layout(), "pylabrobot-starlet", verify=True)
    script = result.script
    stash = re.search(r"return_tips\(use_channels=\[0, 1, 2, 3, 4, 5, 6, 7\]\)  # channels 1-8 "
                      r"waits in its rack spots", script)
    assert stash is not None
    picks = re.findall(r"pick_up_tips\(spots\([^)]*\), use_channels=(\[[\d, ]+\])\)",
                       script[stash.end():])
    assert picks[0] == "[0]" and "[0, 1, 2, 3, 4, 5, 6, 7]" in picks
    assert result.replay is not None and result.replay.differences == []


def test_a_sparse_layout_keeps_its_washes_off_the_free_wells_when_they_cost_refills():
    # two used rows in every column: whole columns would take four times the wash buffer
    # (several refills of the 290 mL reservoir and emptyings of the waste)
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample=f"S{c}")
                                for c in range(1, 13) for r in "AB"], name="two rows")
    steps = []
    for n in range(4):
        steps += [{"op": "dispense", "reagent": f"layer {n}", "volume_ul": 100},
                  {"op": "incubate", "duration_s": 600},
                  {"op": "wash", "volume_ul": 300, "repeats": 5}]
    protocol = StructuredProtocol.model_validate({"instrument": steps})
    plan = prepare(protocol, layout, "opentrons-ot2")
    washed = {w for g in _wash_groups(plan) for w in g}
    assert washed <= set(layout.used_wells())
    assert any(w.startswith("short columns are washed without the plate's free wells")
               for w in plan.warnings)
