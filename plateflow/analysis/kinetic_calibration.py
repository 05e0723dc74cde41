"""A kinetic read calibrated with product standards: the standards' signal, the samples' rate.

An enzyme assay read kinetically (alkaline phosphatase on pNPP, a protease on a
fluorogenic peptide) often carries standards of the *product* (p-nitrophenol, free AMC).
They do not change over time, so their rate is zero and no curve can be fitted to it.  What
they give is the signal per concentration: the straight line through their mean signal over
the rate window.  A sample's rate (signal per minute, blank rate subtracted) divided by that
slope is the product formed per minute, in the standards' unit per minute: the activity.
Only a linear curve converts a rate this way (a logistic one has no single slope).
"""

from __future__ import annotations

import statistics
from collections.abc import Mapping

from plateflow.analysis.pipeline import analyze
from plateflow.analysis.qc import blank_summary, finite_or_none, replicate_stats, spread_flags
from plateflow.errors import InputError
from plateflow.model.analysis import AnalysisResult, Flag, PlateReads, SampleResult
from plateflow.model.layout import PlateLayout, WellRole


def analyze_endpoint_calibrated(
    reads: PlateReads,
    layout: PlateLayout,
    *,
    dilutions: Mapping[str, float] | None = None,
    cv_threshold: float = 15.0,
    blank_correction: bool = True,
    concentration_unit: str = "",
    model: str | None = None,
) -> AnalysisResult:
    """Calibrants on their mean signal over the window, samples on their rate: activities."""
    kinetic = reads.kinetic
    if kinetic is None:
        raise InputError("--calibrate endpoint is for a kinetic read (several reads of the plate, "
                         "each with its time); this file holds one read")
    if model not in (None, "linear"):
        raise InputError(f"--calibrate endpoint converts rates through a straight line; the "
                         f"{model} model has no single slope: use --model linear")
    inside = [i for i, t in enumerate(kinetic.times_s)
              if kinetic.window_s[0] <= t <= kinetic.window_s[1]]
    endpoint = {w: statistics.fmean(values[i] for i in inside)
                for w, values in kinetic.series.items()}
    curve_reads = reads.model_copy(update={"values": endpoint})
    result = analyze(curve_reads, layout, model="linear", dilutions=dilutions,
                     cv_threshold=cv_threshold, blank_correction=blank_correction,
                     concentration_unit=concentration_unit)
    slope = result.fit.parameters["b"] if "b" in result.fit.parameters else \
        list(result.fit.parameters.values())[-1]
    blanks = {w: reads.values[w] for w in layout.wells_with_role(WellRole.BLANK)}
    rate_blank = blank_summary(blanks) if blank_correction else None
    minutes = (kinetic.window_s[1] - kinetic.window_s[0]) / 60
    high = result.fit.calibrated_range[1]
    samples = []
    for sample in result.samples:
        rates = [reads.values[w] for w in sample.wells]
        stats = replicate_stats(rates)
        flags, notes = spread_flags(stats, cv_threshold)
        corrected = stats.mean - (rate_blank.mean if rate_blank is not None else 0.0)
        per_min = finite_or_none(corrected / slope)
        if per_min is not None and per_min * minutes > high:
            flags.append(Flag.ABOVE_RANGE)
            notes.append(f"{per_min * minutes:.4g} formed over the {minutes:g} min window is "
                         f"above the highest standard ({high:g}): dilute the sample")
        samples.append(SampleResult(
            sample=sample.sample, role=sample.role, wells=sample.wells, raw=rates,
            mean_raw=stats.mean, sd=stats.sd, cv_percent=stats.cv_percent,
            mean_corrected=corrected, dilution=sample.dilution, flags=flags, notes=notes,
            concentration_in_well=per_min,
            concentration=per_min * sample.dilution if per_min is not None else None))
    unit = f"{concentration_unit}/min" if concentration_unit else "per min"
    note = (f"calibrated on the standards' mean signal over {kinetic.window_s[0] / 60:g}-"
            f"{kinetic.window_s[1] / 60:g} min (product standards); each sample's value is its "
            f"rate divided by the curve's slope {slope:.4g}: {unit} formed")
    return result.model_copy(update={"samples": samples, "kinetic": kinetic,
                                     "sample_unit": unit, "warnings": [*result.warnings, note]})
