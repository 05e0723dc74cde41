"""Per-sample and per-well results of an analysis: the curve read backwards, never extrapolated."""

from __future__ import annotations

from plateflow.analysis.layout_units import group_name
from plateflow.analysis.models import Fit
from plateflow.analysis.qc import correct, finite_or_none, replicate_stats, spread_flags
from plateflow.model.analysis import (
    BlankSummary,
    CurveFit,
    Flag,
    PlateReads,
    SampleResult,
    WellValue,
)
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole


def sample_result(
    name: str,
    items: list[WellAssignment],
    reads: PlateReads,
    blank: BlankSummary | None,
    fit: Fit,
    curve: CurveFit,
    dilution: float,
    cv_threshold: float,
) -> SampleResult:
    raw = [reads.values[i.well] for i in items]
    stats = replicate_stats(raw)
    flags, notes = spread_flags(stats, cv_threshold)
    signal = correct(stats.mean, blank)
    result = SampleResult(
        sample=name, role=items[0].role, wells=[i.well for i in items], raw=raw,
        mean_raw=stats.mean, sd=stats.sd, cv_percent=stats.cv_percent, mean_corrected=signal,
        dilution=dilution, flags=flags, notes=notes,
    )
    low, high = curve.calibrated_range
    y_low, y_high = curve.response_range
    position = (signal - y_low) / (y_high - y_low)  # 0 at the lowest, 1 at the highest calibrant
    if position < 0:
        result.flags.append(Flag.BELOW_RANGE)
        result.bound = f"< {low * dilution:.6g}"
        result.notes.append(
            f"signal {signal:.4f} is below the curve's value at the lowest calibrant "
            f"({low:g}): not extrapolated"
        )
    elif position > 1:
        result.flags.append(Flag.ABOVE_RANGE)
        result.bound = f"> {high * dilution:.6g}"
        result.notes.append(
            f"signal {signal:.4f} is beyond the curve's value at the highest calibrant "
            f"({high:g}): dilute the sample further, not extrapolated"
        )
    else:
        in_well = finite_or_none(float(fit.invert(signal)))
        result.concentration_in_well = in_well
        result.concentration = in_well * dilution if in_well is not None else None
    return result


def well_values(
    reads: PlateReads, layout: PlateLayout, blank: BlankSummary | None
) -> list[WellValue]:
    order = {name: i for i, name in enumerate(reads.plate.wells())}
    values = []
    for well in sorted(reads.values, key=order.__getitem__):
        item = layout.get(well)
        role = item.role if item is not None else WellRole.EMPTY
        raw = reads.values[well]
        used = role is not WellRole.EMPTY
        values.append(WellValue(
            well=well, role=role, group=_group_name(item) if item else "", raw=raw,
            corrected=correct(raw, blank) if used else None,
        ))
    return values


def _group_name(item: WellAssignment) -> str:
    if item.role is WellRole.CALIBRANT:
        return f"calibrant {item.concentration_text()}" if item.concentration is not None \
            else "calibrant"
    if item.role in (WellRole.SAMPLE, WellRole.CONTROL):
        return group_name(item)
    return item.role.value
