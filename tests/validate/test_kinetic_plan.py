"""A kinetic read on the plan's clock and the reader's temperature (plan.time_limit,
plan.reader_temperature); the reviewer's d2-d4 kinetics protocols end to end."""

from __future__ import annotations

from pathlib import Path

import pytest
from verify_cases import run

from plateflow.compile import compile_protocol
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.layout_io import parse_layout_csv
from plateflow.model.outcome import Outcome
from plateflow.model.platform import load_platform
from plateflow.model.protocol import ReadStep, StructuredProtocol
from plateflow.simulate.simulator import simulate
from plateflow.validate.reader_conditions import check_reader_temperature
from plateflow.validate.time_limits import check_time_limits

DATA = Path(__file__).parent / "data"


def _plan(read: dict, platform_id: str = "bioforge"):
    platform = load_platform(platform_id)
    layout = PlateLayout(wells=[WellAssignment(well=f"A{c}", role=WellRole.SAMPLE, sample="s")
                                for c in range(1, 13)])
    protocol = StructuredProtocol.model_validate({"kit_title": "t", "instrument": [
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100},
        {"op": "read", "wavelength_nm": 405, **read}]})
    return protocol, compile_protocol(protocol, layout, platform), platform


def test_the_clock_runs_the_whole_program_and_the_limit_counts_the_first_read():
    single = _plan({})
    kinetic = _plan({"count": 16, "interval_s": 120, "within_s": 900})
    starts = [c for c in kinetic[1].commands if c.op == "ANALYZER_START"]
    assert len(starts) == 1 and (starts[0].reads, starts[0].interval_s) == (16, 120)
    extra = simulate(kinetic[1], kinetic[2]).estimated_time_s - \
        simulate(single[1], single[2]).estimated_time_s
    assert extra == pytest.approx(15 * 120)
    # 15 min from the substrate to the first read holds, though the program runs 30 min
    assert not [f for f in check_time_limits(*kinetic) if f.severity == "error"]


@pytest.mark.parametrize("temperature, errors", [(37, 0), (22, 0), (60, 1), (4, 1)])
def test_the_reader_must_hold_the_read_temperature(temperature, errors):
    protocol, sequence, platform = _plan({"temperature_c": temperature})
    found = check_reader_temperature(sequence, platform)
    assert len(found) == errors
    if errors:
        assert found[0].check == "plan.reader_temperature" and "step [2]" in found[0].message


def test_a_reader_without_temperature_control_refuses_a_heated_read(tmp_path):
    import yaml

    from plateflow.model.platform import PLATFORM_DIR

    data = yaml.safe_load((PLATFORM_DIR / "bioforge.yaml").read_text("utf-8"))
    data["id"] = "cold-reader"
    del data["modules"]["reader"]["temperature_c"]
    path = tmp_path / "cold.yaml"
    path.write_text(yaml.safe_dump(data), "utf-8")
    protocol, sequence, platform = _plan({"temperature_c": 37}, str(path))
    found = check_reader_temperature(sequence, platform)
    assert found and "no temperature control" in found[0].message


@pytest.mark.parametrize("name, count, temperature", [
    ("d2_kinetics", 16, 37.0), ("d3_kinetics", 16, None), ("d4_kinetics", 7, 37.0)])
def test_the_reviewers_kinetic_reads(name, count, temperature):
    layout = parse_layout_csv((DATA / "d_layout.csv").read_text("utf-8"))
    outcome, checks, record = run((DATA / f"{name}.txt").read_text("utf-8"), layout)
    reads = [s for s in record.final.protocol.instrument if isinstance(s, ReadStep)]
    assert reads[0].count == count and reads[0].temperature_c == temperature
    assert reads[0].within_s == 60  # "the first read within 1 min of the substrate"
    if name == "d4_kinetics":  # read at 0, 5, ..., 30 min at 37 °C: seven reads of one
        assert len(reads) == 1  # program, the plate in the reader that holds 37 °C
    # the reference robot takes 3 min from the first substrate dispense to the first read:
    # the kit's 1 min cannot be kept, and the run is not verified
    assert outcome is not Outcome.VERIFIED and "plan.time_limit" in checks
    assert "source.unused_quantity" not in checks
