"""Each well's development on the plan's clock (plan.development_time): a substrate, its
stated wait and the stop that follows in the same order give every well the wait plus the
time the plate takes to fill (review25: a 384-well TMB development of 10 min ran 20 min,
VERIFIED)."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.validate.development_times import CHECK, check_development_times


def _layout(wells: int) -> PlateLayout:
    names = [f"{r}{c}" for r in "ABCDEFGH" for c in range(1, 13)][:wells]
    return PlateLayout(wells=[WellAssignment(well=w, role=WellRole.SAMPLE, sample=f"s{w}")
                              for w in names])


def _findings(substrate: str, minutes: float, wells: int, platform: str = "bioforge",
              stop: str = "stop solution", end: str = "dispense"):
    plat = load_platform(platform)
    last = ({"op": "dispense", "reagent": stop, "volume_ul": 50} if end == "dispense" else
            {"op": "read", "mode": "absorbance", "wavelength_nm": 450})
    protocol = StructuredProtocol.model_validate({"kit_title": "t", "instrument": [
        {"op": "dispense", "reagent": substrate, "volume_ul": 100},
        {"op": "incubate", "duration_s": minutes * 60},
        last,
        {"op": "read", "mode": "absorbance", "wavelength_nm": 450}]})
    sequence = compile_protocol(protocol, _layout(wells), plat)
    return check_development_times(protocol, sequence, plat)


@pytest.mark.parametrize("substrate", ["TMB substrate", "ABTS solution", "pNPP in buffer"])
def test_a_short_development_on_a_slowly_filled_plate_is_an_error(substrate):
    found = _findings(substrate, 2, 96)
    assert [(f.check, f.severity, f.location.step) for f in found] == [(CHECK, "error", 0)]
    assert "2.0 min in the text" in found[0].message and "shorten the wait" in found[0].fix \
        or "takes longer to fill" in found[0].fix


def test_a_long_development_absorbs_the_filling_time():
    assert _findings("TMB substrate", 30, 96) == []


def test_a_few_wells_fill_in_time():
    assert _findings("TMB substrate", 5, 8) == []


def test_an_unstopped_substrate_before_its_read_is_no_longer_development():
    assert _findings("TMB substrate", 2, 96, end="read") == []


def test_the_finding_names_the_wait_that_gives_each_well_its_time():
    found = _findings("TMB substrate", 6, 96)
    assert found and found[0].severity in {"warning", "error"}
    assert "so that each well develops 6.0 min" in found[0].fix
