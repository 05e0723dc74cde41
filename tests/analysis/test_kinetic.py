"""Kinetic reads: every export shape gives each well the slope of its course, per minute."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from plateflow.analysis.pipeline import analyze
from plateflow.analysis.rates import analyze_rates
from plateflow.analysis.reads import parse_reads_text
from plateflow.cli.main import app
from plateflow.errors import InputError
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole

from .conftest import cli_args

PLATE = PlateFormat(size=96)
TIMES = [0, 60, 120, 180, 240, 300]


def rates_for(wells) -> dict[str, float]:
    """A made-up rate per minute for every well: 0.01 to 0.2, distinct per well."""
    return {w: round(0.01 + 0.002 * i, 4) for i, w in enumerate(wells)}


def course(rate: float, seconds: float, start: float = 0.05) -> float:
    return start + rate * seconds / 60


def grid_at(values: dict[str, float], label: str) -> str:
    lines = [label, ",".join(["", *(str(c) for c in range(1, 13))])]
    for row in PLATE.row_names():
        lines.append(",".join([row, *(f"{values.get(f'{row}{c}', 0.05):.5f}"
                                       for c in range(1, 13))]))
    return "\n".join(lines) + "\n\n"


def stacked(rates: dict[str, float], labels: list[str], times=TIMES) -> str:
    return "".join(grid_at({w: course(r, t) for w, r in rates.items()}, label)
                   for t, label in zip(times, labels, strict=True))


WELLS = PLATE.wells()
RATES = rates_for(WELLS)


@pytest.mark.parametrize("labels", [
    [f"Time {t // 3600}:{t // 60 % 60:02d}:{t % 60:02d}" for t in TIMES],  # h:mm:ss
    [f"t = {t // 60} min" for t in TIMES],
    [f"Kinetic read at Time: {t} s, 450 nm" for t in TIMES],
])
def test_stacked_grids_with_times_give_rates(labels):
    reads = parse_reads_text("Reader,made up\n" + stacked(RATES, labels))
    assert reads.kinetic is not None and reads.kinetic.times_s == [float(t) for t in TIMES]
    assert reads.values["A1"] == pytest.approx(RATES["A1"])
    assert reads.values["H12"] == pytest.approx(RATES["H12"])
    assert reads.kinetic.r_squared["C5"] == pytest.approx(1.0)


def test_numbered_reads_need_the_interval():
    text = stacked(RATES, [f"Read {i + 1}" for i in range(len(TIMES))])
    with pytest.raises(InputError, match="give --interval"):
        parse_reads_text(text)
    reads = parse_reads_text(text, interval_s=60)
    assert reads.values["B2"] == pytest.approx(RATES["B2"])


def test_a_single_grid_under_a_clock_time_stays_an_endpoint_read():
    reads = parse_reads_text("Date,2026-12-13\nTime,10:32:05\n" + grid_at({"A1": 0.9}, "450 nm"))
    assert reads.kinetic is None and reads.values["A1"] == pytest.approx(0.9)


def test_mixed_labels_are_refused_with_the_line():
    text = grid_at({}, "Time 0:00:00") + grid_at({}, "no label here")
    with pytest.raises(InputError, match="label every read"):
        parse_reads_text(text)


def test_dual_wavelength_kinetic_subtracts_the_reference_per_read():
    text = ""
    for t in TIMES:
        clock = f"0:{t // 60:02d}:00"
        text += grid_at({w: course(r, t) + 0.04 for w, r in RATES.items()}, f"450 nm {clock}")
        text += grid_at({w: 0.04 for w in WELLS}, f"630 nm {clock}")
    reads = parse_reads_text(text)
    assert (reads.measurement, reads.reference) == ("450", "630")
    assert reads.kinetic is not None
    assert reads.kinetic.series["A1"][0] == pytest.approx(0.05)
    assert reads.values["D4"] == pytest.approx(RATES["D4"])


@pytest.mark.parametrize(("header", "stamp"), [
    ("Time [s]", lambda t: f"{t}"),
    ("Time (min)", lambda t: f"{t / 60:g}"),
    ("Time", lambda t: f"0:{t // 60:02d}:{t % 60:02d}"),
    ("Zeit [s]", lambda t: f"{t}"),
])
def test_wide_table_one_row_per_read(header, stamp):
    wells = ["A1", "A2", "B1", "B2"]
    lines = ["Kinetic 405 nm", ",".join([header, "T° 405", *wells])]
    lines += [",".join([stamp(t), "30.1", *(f"{course(RATES[w], t):.5f}" for w in wells)])
              for t in TIMES]
    lines += ["", "Results,done"]
    reads = parse_reads_text("\n".join(lines))
    assert reads.kinetic is not None and set(reads.values) == set(wells)
    assert reads.measurement == "405"
    assert reads.values["B2"] == pytest.approx(RATES["B2"])


def test_wide_table_time_without_unit_is_refused():
    text = "Time,A1,A2\n0,0.1,0.1\n60,0.2,0.3\n"
    with pytest.raises(InputError, match="line 2, time: the time '0' has no unit"):
        parse_reads_text(text)


def test_sideways_table_one_row_per_well():
    wells = ["A1", "A2", "H12"]
    lines = ["Cycle Nr.;" + ";".join(str(i + 1) for i in range(len(TIMES))),
             "Time [s];" + ";".join(f"{t},0" for t in TIMES),
             "Temp. [°C];" + ";".join("25,1" for _ in TIMES)]
    lines += [w + ";" + ";".join(f"{course(RATES[w], t):.5f}".replace(".", ",") for t in TIMES)
              for w in wells]
    reads = parse_reads_text("\n".join(lines))
    assert reads.kinetic is not None and set(reads.values) == set(wells)
    assert reads.values["H12"] == pytest.approx(RATES["H12"])


def test_long_table_with_a_time_column():
    lines = ["well,time [min],od"]
    lines += [f"{w},{t / 60:g},{course(RATES[w], t):.5f}" for t in TIMES for w in ("A1", "C3")]
    reads = parse_reads_text("\n".join(lines))
    assert reads.values["C3"] == pytest.approx(RATES["C3"])


def test_rate_window_and_the_bent_course_warning():
    # A1 saturates after 2 min; A2 is straight; A3 is a flat blank with noise.
    def value(well, t):
        if well == "A1":
            return 0.05 + 0.2 * min(t, 120) / 60
        if well == "A2":
            return course(0.15, t)
        return 0.05 + 0.002 * t / 60 + (0.001 if t % 120 else 0.0)

    labels = [f"Time 0:{t // 60:02d}:00" for t in TIMES]
    text = "".join(grid_at({w: value(w, t) for w in ("A1", "A2", "A3")}, label)
                   for t, label in zip(TIMES, labels, strict=True))
    layout = PlateLayout(plate=PLATE, wells=[
        WellAssignment(well="A1", role=WellRole.SAMPLE, sample="fast"),
        WellAssignment(well="A2", role=WellRole.SAMPLE, sample="steady"),
        WellAssignment(well="A3", role=WellRole.BLANK),
    ])
    whole = analyze_rates(parse_reads_text(text), layout)
    assert len(whole.warnings) == 1 and "A1" in whole.warnings[0]
    assert "A2" not in whole.warnings[0] and "A3" not in whole.warnings[0]
    early = analyze_rates(parse_reads_text(text, rate_window=(0, 2)), layout)
    assert early.warnings == []
    fast = next(g for g in early.groups if g.name == "fast")
    assert fast.mean == pytest.approx(0.2) and fast.mean_corrected < 0.2
    with pytest.raises(InputError, match="holds 1 read"):
        parse_reads_text(text, rate_window=(1.5, 2.5))


def test_rates_feed_the_standard_curve():
    # Calibrants whose rate is proportional to the concentration: the fit recovers samples.
    conc = {"A1": 0.0, "A2": 10.0, "A3": 20.0, "A4": 40.0, "A5": 80.0}
    rates = {w: 0.001 + 0.002 * c for w, c in conc.items()} | {"B1": 0.001 + 0.002 * 30}
    text = stacked(rates, [f"Time 0:{t // 60:02d}:00" for t in TIMES])
    items = [WellAssignment(well=w, role=WellRole.CALIBRANT, concentration=c)
             for w, c in conc.items()]
    items += [WellAssignment(well="B1", role=WellRole.SAMPLE, sample="S1")]
    result = analyze(parse_reads_text(text), PlateLayout(plate=PLATE, wells=items),
                     model="linear", blank_correction=False)
    assert result.kinetic is not None
    assert result.samples[0].concentration == pytest.approx(30.0, rel=1e-6)


def test_cli_rates_without_calibrants(tmp_path):
    text = stacked(RATES, [f"Time 0:{t // 60:02d}:00" for t in TIMES])
    reads = tmp_path / "kinetic.csv"
    reads.write_text(text)
    layout = tmp_path / "layout.csv"
    layout.write_text("well,role,sample\nA1,blank,\nA2,blank,\nB1,sample,LDH\nB2,sample,LDH\n")
    out = tmp_path / "out"
    result = CliRunner().invoke(app, cli_args(str(reads), "-l", str(layout), "-o", str(out),
                                              "--rate-window", "0-4"))
    assert result.exit_code == 0, result.output
    assert "| LDH | B1 B2 |" in result.output and "0–4 min (5 reads)" in result.output
    data = json.loads((out / "rates.json").read_text())
    ldh = next(g for g in data["groups"] if g["name"] == "LDH")
    blank_mean = (RATES["A1"] + RATES["A2"]) / 2
    assert ldh["mean_corrected"] == pytest.approx((RATES["B1"] + RATES["B2"]) / 2 - blank_mean)
    assert (out / "kinetics.png").stat().st_size > 0 and (out / "rates.csv").exists()
    bad = CliRunner().invoke(app, cli_args(str(reads), "-l", str(layout), "--rate-window", "4"))
    assert bad.exit_code == 2 and "START-END" in bad.output


@settings(max_examples=40, deadline=None)
@given(
    rate=st.floats(-0.5, 0.5, allow_nan=False),
    start=st.floats(0.0, 3.0, allow_nan=False),
    step=st.integers(5, 600),
    count=st.integers(2, 12),
    shape=st.sampled_from(["grids", "wide", "long"]),
)
def test_any_straight_course_gives_its_slope(rate, start, step, count, shape):
    times = [i * step for i in range(count)]
    values = [round(start + rate * t / 60, 6) for t in times]
    if shape == "grids":
        text = "".join(grid_at({"E5": v}, f"Time: {t} s") for t, v in zip(times, values,
                                                                         strict=True))
    elif shape == "wide":
        text = "Time [s],E5,E6\n" + "".join(f"{t},{v},{v}\n" for t, v in zip(times, values,
                                                                           strict=True))
    else:
        text = "well,time [s],value\n" + "".join(f"E5,{t},{v}\n" for t, v in zip(times, values,
                                                                              strict=True))
    reads = parse_reads_text(text)
    assert reads.kinetic is not None
    assert reads.values["E5"] == pytest.approx(rate, abs=1e-4 * 60 / step + 1e-9)


def _product_standard_plate():
    """pNP-like standards that do not change over time, samples whose signal rises."""
    conc = {"A1": 0.0, "A2": 25.0, "A3": 50.0, "A4": 100.0, "A5": 200.0}
    per_conc = 0.012
    samples = {"B1": 0.004, "B2": 0.004, "B3": 0.02, "B4": 0.02}
    text = "".join(grid_at({**{w: 0.05 + per_conc * c for w, c in conc.items()},
                            **{w: course(r, t) for w, r in samples.items()},
                            "C1": 0.05, "C2": 0.05}, f"Time 0:{t // 60:02d}:00")
                   for t in TIMES)
    items = [WellAssignment(well=w, role=WellRole.CALIBRANT, concentration=c)
             for w, c in conc.items() if c > 0]
    items += [WellAssignment(well="C1", role=WellRole.BLANK),
              WellAssignment(well="C2", role=WellRole.BLANK)]
    items += [WellAssignment(well=w, role=WellRole.SAMPLE, sample="low" if w in ("B1", "B2")
                             else "high") for w in samples]
    return parse_reads_text(text), PlateLayout(plate=PLATE, wells=items), per_conc


def test_product_standards_give_no_rate_curve_and_say_how_to_calibrate():
    reads, layout, _ = _product_standard_plate()
    with pytest.raises(InputError, match="--calibrate endpoint"):
        analyze(reads, layout, model="linear")


def test_endpoint_calibration_turns_rates_into_activity():
    from plateflow.analysis.kinetic_calibration import analyze_endpoint_calibrated

    reads, layout, per_conc = _product_standard_plate()
    result = analyze_endpoint_calibrated(reads, layout, concentration_unit="uM")
    by_name = {s.sample: s for s in result.samples}
    assert by_name["low"].concentration == pytest.approx(0.004 / per_conc, rel=1e-6)
    assert by_name["high"].concentration == pytest.approx(0.02 / per_conc, rel=1e-6)
    assert result.sample_unit == "uM/min" and result.concentration_unit == "uM"
    assert result.fit.r_squared == pytest.approx(1.0)
    with pytest.raises(InputError, match="no single slope"):
        analyze_endpoint_calibrated(reads, layout, model="4pl")
