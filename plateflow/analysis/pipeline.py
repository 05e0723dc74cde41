"""The analysis itself: reads + layout -> blank-corrected, fitted, flagged concentrations.

Order of work, one rule each:

1. Every used well of the layout must have a read (else the layout and the
   reads do not belong together).
2. Blank correction subtracts the mean of the blank wells from every well.
3. The curve is fitted to the blank-corrected calibrant *means*, one point per
   level, with concentration as x.
4. A sample's concentration comes from its mean corrected signal through the
   inverse of the curve, then times its dilution factor.  Only signals the
   curve reaches between the lowest non-zero and the highest calibrant are
   converted: anything else is flagged below/above range with a bound, never
   extrapolated.
"""

from __future__ import annotations

import re
from collections.abc import Mapping

import numpy as np

from plateflow.analysis.kinetic import linearity_warnings
from plateflow.analysis.layout_units import group_name, in_plate_unit, plate_unit
from plateflow.analysis.models import MODELS, Fit, choose_model, fit_model
from plateflow.analysis.qc import (
    DEFAULT_CV_THRESHOLD,
    DEFAULT_RECOVERY_TOLERANCE,
    blank_summary,
    correct,
    finite_or_none,
    recovery_flags,
    replicate_stats,
    spread_flags,
)
from plateflow.analysis.sample_results import sample_result, well_values
from plateflow.errors import InputError, LayoutError
from plateflow.model.analysis import (
    AnalysisResult,
    AssayKind,
    BlankSummary,
    CalibrantLevel,
    CurveFit,
    Flag,
    ModelChoice,
    PlateReads,
)
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole

DEFAULT_MODEL: dict[str, str] = {"elisa": "4pl", "bradford": "linear", "bca": "linear",
                                 "auto": "auto"}
"""The model an assay gets when none is named (kits fit Bradford/BCA linearly, ELISA 4PL)."""

MIN_R_SQUARED = 0.99
"""Below this R² the result carries a warning (the fit is still reported)."""

MIN_USABLE_R_SQUARED = 0.5
"""Below this R² the calibrants explain less than half of their spread: no result at all."""

MAX_SHAPE_RSE = 0.5
"""A logistic shape parameter (b, c, g) with a larger relative standard error is unreliable."""


def analyze(
    reads: PlateReads,
    layout: PlateLayout,
    *,
    assay: AssayKind = "auto",
    model: ModelChoice | None = None,
    dilutions: Mapping[str, float] | None = None,
    cv_threshold: float = DEFAULT_CV_THRESHOLD,
    recovery_tolerance: float = DEFAULT_RECOVERY_TOLERANCE,
    blank_correction: bool = True,
    concentration_unit: str = "",
) -> AnalysisResult:
    """Fit the calibrants of ``layout`` in ``reads`` and report every sample.

    ``model`` is ``linear``, ``4pl``, ``5pl``, ``auto`` (lowest AICc among the
    models the calibrant levels allow) or None (the assay's default:
    ELISA 4PL, Bradford/BCA linear, unknown assay auto).  ``dilutions`` maps a
    sample id to the factor its measured concentration is multiplied by (default: the
    layout's dilution of its wells, else 1).  Calibrants written with units are read in
    one unit (``concentration_unit`` when given, see
    :mod:`plateflow.analysis.layout_units`), which the result then names.
    Raises LayoutError/InputError naming the well or sample at fault.
    """
    if assay not in DEFAULT_MODEL:
        raise InputError(f"unknown assay '{assay}' (use {', '.join(DEFAULT_MODEL)})")
    choice = model or DEFAULT_MODEL[assay]
    if choice != "auto" and choice not in MODELS:
        raise InputError(f"unknown model '{choice}' (use linear, 4pl, 5pl or auto)")
    if cv_threshold <= 0:
        raise InputError(f"the CV threshold must be above 0 %, not {cv_threshold:g}")
    check_match(reads, layout)
    warnings: list[str] = []
    if reads.kinetic is not None:
        warnings += linearity_warnings(reads.kinetic, layout.used_wells())

    blanks = {w: reads.values[w] for w in layout.wells_with_role(WellRole.BLANK)}
    blank = blank_summary(blanks) if blank_correction else None
    if blank_correction and blank is None:
        warnings.append("the layout has no blank wells: values are not blank-corrected")

    calibrant_wells = [item for item in layout.wells if item.role is WellRole.CALIBRANT]
    unit = plate_unit(calibrant_wells, concentration_unit)
    concentration_unit = concentration_unit or unit or ""
    levels = _calibrant_groups(layout, in_plate_unit(calibrant_wells, unit))
    calibrants = _calibrant_stats(levels, reads, blank, cv_threshold)
    if len(levels) > 1:
        warnings += _monotonic_warnings(calibrants)
    xs = [c.concentration for c in calibrants]
    ys = [c.mean_corrected for c in calibrants]
    hint = (" For a kinetic read whose calibrants are product standards (a signal that does "
            "not change over time), calibrate on their endpoint signal: --calibrate endpoint."
            if reads.kinetic is not None else " Check the layout's concentrations and wells.")
    try:
        if choice == "auto":
            fit, candidates = choose_model(list(MODELS), xs, ys)
        else:
            fit, candidates = fit_model(choice, xs, ys), {}
    except InputError as exc:
        if reads.kinetic is None:
            raise
        raise InputError(f"{exc}.{hint}") from None
    curve = _curve(fit, xs, candidates)
    if curve.r_squared < MIN_USABLE_R_SQUARED:
        raise InputError(
            f"the calibrants do not form a curve: the {fit.model.name} fit has R² "
            f"{curve.r_squared:.4f}, and concentrations read from it would mean nothing.{hint}")
    if curve.r_squared < MIN_R_SQUARED:
        warnings.append(
            f"the {fit.model.name} fit has R² {curve.r_squared:.4f}, below {MIN_R_SQUARED}: "
            "check the calibrants (or try another --model)"
        )
    if loose := _undetermined(fit):
        warnings.append(
            f"the {fit.model.name} fit does not pin down {', '.join(loose)} (on the optimiser's "
            f"bound or standard error above {MAX_SHAPE_RSE:.0%}): the calibrants do not "
            "determine the curve's shape (add levels, or use --model linear)"
        )
    _back_calculate(calibrants, fit, curve, recovery_tolerance)

    groups = sample_groups(layout)
    factors = _dilution_factors(dilutions or {}, groups)
    samples = [
        sample_result(name, wells, reads, blank, fit, curve,
                      factors.get(name, wells[0].dilution or 1.0), cv_threshold)
        for name, wells in groups.items()
    ]
    return AnalysisResult(
        assay=assay,
        source=reads.source,
        plate=reads.plate,
        measurement=reads.measurement,
        reference=reads.reference,
        cv_threshold_percent=cv_threshold,
        recovery_tolerance_percent=recovery_tolerance,
        blank=blank,
        fit=curve,
        calibrants=calibrants,
        samples=samples,
        wells=well_values(reads, layout, blank),
        warnings=warnings,
        concentration_unit=concentration_unit,
        kinetic=reads.kinetic,
    )


# --- checks and grouping ----------------------------------------------------------------------


def check_match(reads: PlateReads, layout: PlateLayout) -> None:
    if layout.plate.size != reads.plate.size:
        raise LayoutError(
            f"the layout is for a {layout.plate.size}-well plate but the reads are from a "
            f"{reads.plate.size}-well plate: use the layout of this plate"
        )
    missing = [w for w in layout.used_wells() if w not in reads.values]
    if missing:
        shown = ", ".join(missing[:6]) + (f" and {len(missing) - 6} more" if len(missing) > 6
                                          else "")
        raise LayoutError(
            f"the layout does not match the reads: layout well(s) {shown} have no value in "
            f"{reads.source or 'the reads'} (wrong layout, wrong file, or an unread region?)"
        )


def _calibrant_groups(layout: PlateLayout, values: Mapping[str, float]
                      ) -> dict[float, list[WellAssignment]]:
    """Calibrant wells by concentration (``values``: each well's, in the plate's unit)."""
    wells = [layout.get(w) for w in layout.wells_with_role(WellRole.CALIBRANT)]
    if not wells:
        raise LayoutError(
            "the layout has no calibrant wells, so there is no standard curve: mark the "
            "standards with role 'calibrant' and their concentration"
        )
    groups: dict[float, list[WellAssignment]] = {}
    level_conc: dict[int, tuple[float, str]] = {}
    for item in wells:
        assert item is not None
        if item.concentration is None:
            raise LayoutError(
                f"calibrant well {item.well} has no concentration: fill the layout's "
                "'concentration' column for every calibrant"
            )
        value = values[item.well]
        if item.level is not None:
            seen = level_conc.setdefault(item.level, (value, item.well))
            if seen[0] != value:
                raise LayoutError(
                    f"calibrant level {item.level} has concentration {seen[0]:g} in well "
                    f"{seen[1]} but {value:g} in well {item.well}"
                )
        groups.setdefault(value, []).append(item)
    return dict(sorted(groups.items()))


def sample_groups(layout: PlateLayout) -> dict[str, list[WellAssignment]]:
    """Samples and controls by id (a well without id is a group of its own)."""
    groups: dict[str, list[WellAssignment]] = {}
    roles: dict[str, WellRole] = {}
    for well in layout.wells_with_role(WellRole.SAMPLE, WellRole.CONTROL):
        item = layout.get(well)
        assert item is not None
        name = group_name(item)
        if roles.setdefault(name, item.role) is not item.role:
            raise LayoutError(
                f"'{name}' is both a sample and a control (well {well}): give them distinct ids"
            )
        groups.setdefault(name, []).append(item)
    # Samples before controls, each in natural id order (S2 before S10).
    return dict(sorted(groups.items(), key=lambda kv: (roles[kv[0]] is WellRole.CONTROL,
                                                       _natural_key(kv[0]))))


def _natural_key(name: str) -> list[tuple[int, int | str]]:
    return [(0, int(part)) if part.isdigit() else (1, part.lower())
            for part in re.split(r"(\d+)", name) if part]


def _dilution_factors(
    dilutions: Mapping[str, float], groups: Mapping[str, list[WellAssignment]]
) -> dict[str, float]:
    factors: dict[str, float] = {}
    for name, factor in dilutions.items():
        if name not in groups:
            known = ", ".join(list(groups)[:10]) or "none"
            raise InputError(
                f"--dilution names sample '{name}', which the layout does not have "
                f"(samples: {known})"
            )
        if not np.isfinite(factor) or factor <= 0:
            raise InputError(f"dilution factor of '{name}' must be a positive number, not "
                             f"{factor}")
        factors[name] = float(factor)
    return factors


# --- calibrants and fit -----------------------------------------------------------------------


def _calibrant_stats(
    levels: dict[float, list[WellAssignment]],
    reads: PlateReads,
    blank: BlankSummary | None,
    cv_threshold: float,
) -> list[CalibrantLevel]:
    result = []
    for concentration, items in levels.items():
        raw = [reads.values[i.well] for i in items]
        stats = replicate_stats(raw)
        flags, notes = spread_flags(stats, cv_threshold)
        result.append(CalibrantLevel(
            level=items[0].level,
            concentration=concentration,
            wells=[i.well for i in items],
            raw=raw,
            mean_raw=stats.mean,
            sd=stats.sd,
            cv_percent=stats.cv_percent,
            mean_corrected=correct(stats.mean, blank),
            flags=[f for f in flags if f is not Flag.SINGLE_REPLICATE],
            notes=[n for f, n in zip(flags, notes, strict=True) if f is not Flag.SINGLE_REPLICATE],
        ))
    return result


def _undetermined(fit: Fit) -> list[str]:
    """Shape parameters of a logistic fit that the calibrants leave loose."""
    if fit.model.name == "linear":
        return []
    loose = []
    for name, value, error in zip(fit.model.parameters, fit.params, fit.errors, strict=True):
        if name not in ("b", "c", "g"):
            continue
        if name in fit.at_bound or error is None or error > MAX_SHAPE_RSE * abs(value):
            loose.append(name)
    return loose


def _monotonic_warnings(calibrants: list[CalibrantLevel]) -> list[str]:
    means = [c.mean_corrected for c in calibrants]
    steps = np.sign(np.diff(means))
    trend = np.sign(means[-1] - means[0])
    bad = [calibrants[i + 1] for i, s in enumerate(steps) if s != trend]
    return [
        f"calibrant at {c.concentration:g} (wells {', '.join(c.wells)}) breaks the curve's "
        f"monotonic trend (mean {c.mean_corrected:.4f})"
        for c in bad
    ]


def _curve(fit: Fit, xs: list[float], candidates: dict[str, float | None]) -> CurveFit:
    positive = [x for x in xs if x > 0]
    low, high = (min(positive), max(positive)) if positive else (min(xs), max(xs))
    y_low, y_high = float(fit.predict(low)), float(fit.predict(high))
    if y_low == y_high:
        raise InputError(
            "the fitted curve is flat over the calibrated range: the calibrants do not "
            "separate (check the layout's concentrations)"
        )
    names = fit.model.parameters
    return CurveFit(
        model=fit.model.name,  # type: ignore[arg-type]
        parameters=dict(zip(names, fit.params, strict=True)),
        parameter_errors={n: finite_or_none(e) for n, e in zip(names, fit.errors, strict=True)},
        equation=fit.model.equation,
        r_squared=fit.r_squared,
        n_levels=len(xs),
        direction="increasing" if y_high > y_low else "decreasing",
        calibrated_range=(low, high),
        response_range=(y_low, y_high),
        aicc=finite_or_none(fit.aicc),
        candidates={k: finite_or_none(v) for k, v in candidates.items()},
    )


def _back_calculate(
    calibrants: list[CalibrantLevel], fit: Fit, curve: CurveFit, tolerance: float
) -> None:
    for level in calibrants:
        level.back_calculated = finite_or_none(float(fit.invert(level.mean_corrected)))
        if level.concentration <= 0:
            continue  # a zero standard has no percentage recovery
        if level.back_calculated is not None:
            level.recovery_percent = 100.0 * level.back_calculated / level.concentration
        flags, notes = recovery_flags(level.recovery_percent, tolerance)
        level.flags += flags
        level.notes += notes
