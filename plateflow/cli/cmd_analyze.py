"""CLI: plateflow analyze -- plate-reader numbers to concentrations, with QC and plots."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from plateflow.cli.common import guarded, needs_extra
from plateflow.cli.main import app
from plateflow.errors import InputError
from plateflow.model.analysis import AssayKind, ModelChoice, PlateReads
from plateflow.model.layout import PlateLayout, WellRole


def parse_window(text: str | None) -> tuple[float, float] | None:
    """``"0-10"`` -> ``(0.0, 10.0)`` minutes; InputError says how to write it."""
    if text is None:
        return None
    low, sep, high = text.replace("–", "-").partition("-")
    try:
        if not sep:
            raise ValueError
        return float(low), float(high)
    except ValueError:
        raise InputError(f"--rate-window '{text}': write it as START-END in minutes from the "
                         "first read, e.g. 0-10") from None


def parse_dilutions(items: list[str]) -> dict[str, float]:
    """``["S1=10", "S2=2.5"]`` -> ``{"S1": 10.0, "S2": 2.5}``; InputError names a bad item."""
    factors: dict[str, float] = {}
    for item in items:
        name, sep, value = item.rpartition("=")
        name = name.strip()
        if not sep or not name:
            raise InputError(f"--dilution '{item}': write it as SAMPLE=FACTOR, e.g. S1=10")
        try:
            factor = float(value)
        except ValueError:
            raise InputError(f"--dilution '{item}': '{value}' is not a number") from None
        if name in factors:
            raise InputError(f"--dilution names sample '{name}' twice")
        factors[name] = factor
    return factors


@app.command()
@guarded
def analyze(
    reads: Annotated[Path, typer.Argument(
        help="Plate-reader export: grid CSV, long CSV or .xlsx.",
    )],
    layout: Annotated[Path, typer.Option("--layout", "-l", help="Plate layout (.csv or .json).")],
    assay: Annotated[AssayKind, typer.Option(
        case_sensitive=False,
        help="Sets the default model: elisa 4PL, bradford/bca linear, auto chooses by AICc.",
    )] = "auto",
    model: Annotated[ModelChoice | None, typer.Option(
        case_sensitive=False,
        help="Calibration model (default: the assay's).",
    )] = None,
    dilution: Annotated[list[str] | None, typer.Option(
        "--dilution", "-d", metavar="SAMPLE=FACTOR",
        help="Dilution factor of one sample id; repeat for several.",
    )] = None,
    out: Annotated[Path | None, typer.Option(
        "--out", "-o", help="Folder for results.csv, results.md, analysis.json and the PNGs.",
    )] = None,
    run: Annotated[str | None, typer.Option(
        "--run", help="Store the JSON result with this run (id or unique prefix).",
    )] = None,
    store: Annotated[str | None, typer.Option(
        "--store", help="Run store: a SQLite file or postgresql:// URL (default "
        "$PLATEFLOW_STORE, [store] url, $PLATEFLOW_HOME/runs.sqlite, ~/.plateflow/runs.sqlite).",
    )] = None,
    cv_threshold: Annotated[float, typer.Option(
        "--cv-threshold", help="Flag replicate groups whose CV (%) is above this.",
    )] = 15.0,
    wavelength: Annotated[str | None, typer.Option(
        "--wavelength", help="Signal wavelength when the file holds several (e.g. 450).",
    )] = None,
    reference: Annotated[str | None, typer.Option(
        "--reference", help="Wavelength to subtract (e.g. 570), or 'none'.",
    )] = None,
    sheet: Annotated[str | None, typer.Option("--sheet", help="Excel sheet name.")] = None,
    unit: Annotated[str, typer.Option(
        "--unit", help="Unit of the layout's calibrant concentrations, for tables and plots "
        "(a layout that writes its units, e.g. 1000 pg/mL, names it; --unit then converts).",
    )] = "",
    no_blank: Annotated[bool, typer.Option(
        "--no-blank", help="Do not subtract the blank mean.",
    )] = False,
    rate_window: Annotated[str | None, typer.Option(
        "--rate-window", metavar="START-END",
        help="Kinetic reads: minutes from the first read over which each well's rate is "
        "fitted (default: all reads), e.g. 0-10.",
    )] = None,
    calibrate: Annotated[str, typer.Option(
        "--calibrate", metavar="rate|endpoint",
        help="Kinetic reads: fit the calibrants on their rate (default) or, for product "
        "standards that do not change over time, on their mean signal (endpoint); samples "
        "are then rates, reported as concentration per minute.",
    )] = "rate",
    interval: Annotated[float | None, typer.Option(
        "--interval", metavar="SECONDS",
        help="Kinetic reads numbered without times (Read 1, Read 2 ...): seconds between reads.",
    )] = None,
) -> None:
    """Fit the calibrants of a read plate and report each sample's concentration.

    The layout says which wells are blanks, calibrants ('concentration',
    'level'), samples ('sample' id: wells sharing an id are replicates)
    and controls. plateflow subtracts the blank mean, fits the calibrant
    means (linear, 4PL or 5PL) and turns each sample's mean signal into
    a concentration through the inverse curve, times its dilution.

    Samples outside the calibrated range are flagged, never extrapolated;
    replicate CVs above --cv-threshold are flagged. With two wavelengths
    in the file, the longer one is subtracted (450 - 570).

    A kinetic export (the plate read several times: one grid per read
    under 'Time 0:02:00', or a table of Time and well columns) gives
    each well its rate per minute, the slope over --rate-window; the
    rates are the signal for the standard curve. Without calibrants in
    the layout, the rates of each group are the result (rates.csv).

    Examples:

      plateflow analyze examples/analysis/elisa_reads.csv
        -l examples/analysis/elisa_layout.csv --assay elisa
        --unit pg/mL --dilution S5=10 -o out/elisa

      plateflow analyze reads.xlsx --sheet Plate1 -l layout.csv
        --model linear

      plateflow analyze long.csv -l layout.csv --wavelength 595
        --reference none

      plateflow analyze kinetic.csv -l layout.csv --rate-window 0-10

      plateflow analyze reads.csv -l layout.csv --run 3f2a
        (keeps the result with run 3f2a; 'plateflow runs' lists runs)
    """
    # Imported here so that other plateflow commands do not pay for numpy/scipy/matplotlib;
    # without the extra this is one line naming it, not a traceback.
    with needs_extra("plateflow analyze"):
        import matplotlib  # noqa: F401  (the plots; checked before any work is done)

        from plateflow.analysis.pipeline import analyze as run_analysis
        from plateflow.analysis.reads import read_plate
        from plateflow.analysis.report import markdown_report, write_report
    from plateflow.model.layout_io import read_layout

    factors = parse_dilutions(dilution or [])
    plate_reads = read_plate(reads, measurement=wavelength, reference=reference, sheet=sheet,
                             interval_s=interval, rate_window=parse_window(rate_window))
    plate_layout = read_layout(layout, size=plate_reads.plate.size)
    if plate_reads.kinetic is not None and not plate_layout.wells_with_role(WellRole.CALIBRANT):
        _rates_only(plate_reads, plate_layout, factors, cv_threshold, no_blank, out, run, store)
        return
    if calibrate not in ("rate", "endpoint"):
        raise InputError(f"--calibrate '{calibrate}': use rate or endpoint")
    if calibrate == "endpoint":
        from plateflow.analysis.kinetic_calibration import analyze_endpoint_calibrated

        result = analyze_endpoint_calibrated(
            plate_reads, plate_layout, dilutions=factors, cv_threshold=cv_threshold,
            blank_correction=not no_blank, concentration_unit=unit, model=model)
    else:
        result = run_analysis(
            plate_reads, plate_layout, assay=assay, model=model, dilutions=factors,
            cv_threshold=cv_threshold, blank_correction=not no_blank, concentration_unit=unit,
        )
    _deliver(result, markdown_report(result), write_report, out, run, store, "analysis")


def _rates_only(
    reads: PlateReads, layout: PlateLayout, factors: dict[str, float], cv_threshold: float,
    no_blank: bool, out: Path | None, run: str | None, store: str | None,
) -> None:
    """A kinetic read without calibrants: the rate of each group is the result."""
    from plateflow.analysis.rates import analyze_rates, rates_markdown, write_rates

    if factors:
        raise InputError("--dilution needs a standard curve, and the layout has no calibrants; "
                         "a kinetic read without one reports rates only")
    result = analyze_rates(reads, layout, cv_threshold=cv_threshold,
                           blank_correction=not no_blank)
    _deliver(result, rates_markdown(result), write_rates, out, run, store, "rates")


def _deliver(result: Any, report: str, write: Any, out: Path | None, run: str | None,
             store: str | None, what: str) -> None:
    """Store the result with its run, print its report, write its files."""
    if run is not None:
        from plateflow.analysis.run_link import store_with_run

        store_with_run(run, result, store)
    typer.echo(report, nl=False)
    if out is not None:
        paths = write(result, out)
        typer.echo("\nwrote " + ", ".join(str(p) for p in paths.values()))
    if run is not None:
        typer.echo(f"stored the {what} with run {run}")
