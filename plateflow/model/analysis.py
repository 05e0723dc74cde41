"""Data types of assay analysis: plate-reader values in, concentrations with QC out.

:class:`PlateReads` is what a plate-reader export becomes once read
(:mod:`plateflow.analysis.reads`); :class:`AnalysisResult` is what
:func:`plateflow.analysis.analyze` returns.  Both are plain pydantic models
whose JSON (``model_dump_json``) is what the run store keeps and the web app
shows: every number is a finite float or ``None``, never NaN.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from plateflow.model.empty import empty_dict, empty_list
from plateflow.model.layout import PlateFormat, WellRole

AssayKind = Literal["elisa", "bradford", "bca", "auto"]
ModelName = Literal["linear", "4pl", "5pl"]
ModelChoice = Literal["linear", "4pl", "5pl", "auto"]
"""What a user may ask for: a model, or 'auto' (lowest AICc among those the levels allow)."""


class KineticReads(BaseModel):
    """A kinetic read: each well's signal at each read, and the rate taken from it.

    ``times_s`` count from the first read.  ``rates`` are the least-squares slopes of
    the signal per minute over the reads inside ``window_s``; ``r_squared`` says how
    straight each well's course is there.
    """

    model_config = ConfigDict(extra="forbid")

    times_s: list[float]
    series: dict[str, list[float]] = Field(
        default_factory=empty_dict, description="Per well, the signal at each of times_s."
    )
    window_s: tuple[float, float] = Field(description="Reads used for the rate, from the first.")
    rates: dict[str, float] = Field(default_factory=empty_dict, description="Signal per minute.")
    r_squared: dict[str, float] = Field(default_factory=empty_dict)


class PlateReads(BaseModel):
    """One plate's reader values, per well, after reading the export.

    ``values`` is the signal the analysis uses: the measurement wavelength,
    minus the reference wavelength when the export holds one (dual-wavelength
    correction).  ``by_wavelength`` keeps what the file held, keyed by the
    wavelength label ("450", "570"; "" when the file names none).
    """

    model_config = ConfigDict(extra="forbid")

    plate: PlateFormat = Field(default_factory=PlateFormat)
    values: dict[str, float] = Field(default_factory=empty_dict)
    by_wavelength: dict[str, dict[str, float]] = Field(default_factory=empty_dict)
    measurement: str = Field(default="", description="Wavelength label of the signal.")
    reference: str | None = Field(
        default=None, description="Wavelength subtracted from the signal, if any."
    )
    source: str = Field(default="", description="File the values came from.")
    kinetic: KineticReads | None = Field(
        default=None, description="A kinetic read's time course; then values are its rates."
    )


class Flag(StrEnum):
    """Quality flags on a replicate group; each has a one-line reason in ``notes``."""

    HIGH_CV = "high_cv"
    BELOW_RANGE = "below_range"
    ABOVE_RANGE = "above_range"
    POOR_RECOVERY = "poor_recovery"
    SINGLE_REPLICATE = "single_replicate"


class WellValue(BaseModel):
    """One well of the plate: role from the layout, raw and blank-corrected signal."""

    well: str
    role: WellRole
    group: str = Field(default="", description="Replicate group, e.g. 'calibrant 3', 'S1'.")
    raw: float
    corrected: float | None = None


class BlankSummary(BaseModel):
    """The mean of the blank wells, subtracted from every well."""

    wells: list[str]
    mean: float
    sd: float | None = None


class CurveFit(BaseModel):
    """A calibration curve fitted to the calibrant means."""

    model: ModelName
    parameters: dict[str, float]
    parameter_errors: dict[str, float | None] = Field(
        default_factory=empty_dict,
        description="One standard error per parameter (None if unknown)."
    )
    equation: str
    r_squared: float
    n_levels: int
    direction: Literal["increasing", "decreasing"]
    calibrated_range: tuple[float, float] = Field(
        description="Lowest non-zero and highest calibrant concentration."
    )
    response_range: tuple[float, float] = Field(
        description="Fitted signal at the two ends of the calibrated range (low, high conc)."
    )
    aicc: float | None = None
    candidates: dict[str, float | None] = Field(
        default_factory=empty_dict,
        description="With model choice 'auto': AICc of every model tried (None: not fittable).",
    )


class CalibrantLevel(BaseModel):
    """One calibrant level: its replicates, mean, and how well the curve recovers it."""

    level: int | None
    concentration: float
    wells: list[str]
    raw: list[float]
    mean_raw: float
    sd: float | None
    cv_percent: float | None
    mean_corrected: float
    back_calculated: float | None = None
    recovery_percent: float | None = None
    flags: list[Flag] = Field(default_factory=empty_list)
    notes: list[str] = Field(default_factory=empty_list)


class SampleResult(BaseModel):
    """One sample (or control): replicate statistics and its concentration.

    ``concentration`` is ``None`` whenever the signal lies outside the
    calibrated range; ``bound`` then says on which side (e.g. "< 5" before the
    dilution factor is applied, or "> 250" after it).
    """

    sample: str
    role: WellRole
    wells: list[str]
    raw: list[float]
    mean_raw: float
    sd: float | None
    cv_percent: float | None
    mean_corrected: float
    concentration_in_well: float | None = None
    dilution: float = 1.0
    concentration: float | None = None
    bound: str | None = None
    flags: list[Flag] = Field(default_factory=empty_list)
    notes: list[str] = Field(default_factory=empty_list)


class AnalysisResult(BaseModel):
    """Everything one analysis found, ready to dump as JSON."""

    assay: AssayKind
    source: str = ""
    plate: PlateFormat = Field(default_factory=PlateFormat)
    measurement: str = ""
    reference: str | None = None
    cv_threshold_percent: float
    recovery_tolerance_percent: float
    blank: BlankSummary | None = None
    fit: CurveFit
    calibrants: list[CalibrantLevel]
    samples: list[SampleResult]
    wells: list[WellValue]
    warnings: list[str] = Field(default_factory=empty_list)
    concentration_unit: str = Field(
        default="", description="Unit of the calibrant concentrations, when known."
    )
    kinetic: KineticReads | None = Field(
        default=None, description="Set when the signal is a kinetic read's rate per minute."
    )
    sample_unit: str = Field(
        default="", description="The samples' unit when it is not the calibrants' (a kinetic "
        "read calibrated on product standards: concentration per minute); '' for the same.")

    def flagged(self) -> list[SampleResult]:
        """The samples that carry at least one flag."""
        return [s for s in self.samples if s.flags]


class RateGroup(BaseModel):
    """One replicate group of a kinetic read without a standard curve: its rates per minute."""

    name: str = Field(description="'blank', 'calibrant <conc>', or the sample/control id.")
    role: WellRole
    wells: list[str]
    rates: list[float]
    mean: float
    sd: float | None = None
    cv_percent: float | None = None
    mean_corrected: float = Field(description="Mean rate minus the blank wells' mean rate.")
    flags: list[Flag] = Field(default_factory=empty_list)
    notes: list[str] = Field(default_factory=empty_list)


class RatesResult(BaseModel):
    """A kinetic read reported as rates: what an enzyme-activity assay without standards gives."""

    source: str = ""
    plate: PlateFormat = Field(default_factory=PlateFormat)
    measurement: str = ""
    reference: str | None = None
    cv_threshold_percent: float
    blank: BlankSummary | None = None
    groups: list[RateGroup]
    kinetic: KineticReads
    warnings: list[str] = Field(default_factory=empty_list)
