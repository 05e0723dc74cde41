"""A kinetic read without a standard curve: each replicate group's rate, blank-corrected.

Enzyme-activity assays (LDH release, protease, phosphatase) often report the rate
itself, or compare it between groups, with no calibrants on the plate.  The groups
are the layout's: the blanks, each calibrant level if any, and each sample or
control id.  Spread is judged as :mod:`plateflow.analysis.qc` judges it for
endpoint reads.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

from plateflow.analysis.kinetic import linearity_warnings
from plateflow.analysis.pipeline import check_match, sample_groups
from plateflow.analysis.qc import blank_summary, correct, replicate_stats, spread_flags
from plateflow.analysis.report import _num
from plateflow.errors import InputError
from plateflow.model.analysis import PlateReads, RateGroup, RatesResult
from plateflow.model.layout import PlateLayout, WellRole

RATE_COLUMNS = ("group", "role", "wells", "n", "mean_rate_per_min", "sd", "cv_percent",
                "mean_corrected_per_min", "flags")


def analyze_rates(
    reads: PlateReads,
    layout: PlateLayout,
    *,
    cv_threshold: float = 15.0,
    blank_correction: bool = True,
) -> RatesResult:
    """The rate per minute of every replicate group of a kinetic read."""
    if reads.kinetic is None:
        raise InputError(
            f"{reads.source or 'the reads'} is a single read, not a kinetic one: rates need "
            "several reads of the plate, each with its time"
        )
    if cv_threshold <= 0:
        raise InputError(f"the CV threshold must be above 0 %, not {cv_threshold:g}")
    check_match(reads, layout)
    warnings = linearity_warnings(reads.kinetic, layout.used_wells())
    blanks = {w: reads.values[w] for w in layout.wells_with_role(WellRole.BLANK)}
    blank = blank_summary(blanks) if blank_correction else None
    if blank_correction and blank is None:
        warnings.append("the layout has no blank wells: rates are not blank-corrected")
    named: list[tuple[str, WellRole, list[str]]] = []
    if blanks:
        named.append(("blank", WellRole.BLANK, list(blanks)))
    levels: dict[str, list[str]] = {}
    for well in layout.wells_with_role(WellRole.CALIBRANT):
        item = layout.get(well)
        assert item is not None
        label = f"calibrant {item.concentration_text()}" if item.concentration is not None \
            else f"calibrant {item.level or well}"
        levels.setdefault(label, []).append(well)
    named += [(label, WellRole.CALIBRANT, wells) for label, wells in levels.items()]
    for name, items in sample_groups(layout).items():
        named.append((name, items[0].role, [i.well for i in items]))
    groups = []
    for name, role, wells in named:
        rates = [reads.values[w] for w in wells]
        stats = replicate_stats(rates)
        flags, notes = spread_flags(stats, cv_threshold)
        groups.append(RateGroup(
            name=name, role=role, wells=wells, rates=rates, mean=stats.mean, sd=stats.sd,
            cv_percent=stats.cv_percent, mean_corrected=correct(stats.mean, blank),
            flags=flags, notes=notes,
        ))
    return RatesResult(
        source=reads.source, plate=reads.plate, measurement=reads.measurement,
        reference=reads.reference, cv_threshold_percent=cv_threshold, blank=blank,
        groups=groups, kinetic=reads.kinetic, warnings=warnings,
    )


def rates_csv(result: RatesResult) -> str:
    """One row per group; full-precision rates, flags joined by ';'."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(RATE_COLUMNS)
    for g in result.groups:
        writer.writerow([
            g.name, g.role.value, " ".join(g.wells), len(g.wells), repr(g.mean),
            "" if g.sd is None else repr(g.sd),
            "" if g.cv_percent is None else f"{g.cv_percent:.2f}", repr(g.mean_corrected),
            ";".join(f.value for f in g.flags),
        ])
    return out.getvalue()


def rates_markdown(result: RatesResult) -> str:
    """The read, the window, the group table and the warnings, as markdown."""
    kinetic = result.kinetic
    signal = result.measurement + (f" − {result.reference}" if result.reference else "")
    low, high = (s / 60 for s in kinetic.window_s)
    inside = sum(1 for t in kinetic.times_s if kinetic.window_s[0] <= t <= kinetic.window_s[1])
    lines = [
        f"## Rates of {Path(result.source).name or 'reads'}", "",
        f"Kinetic read of {len(kinetic.times_s)} reads over "
        f"{kinetic.times_s[-1] / 60:g} min; signal {signal + ' nm' if signal else '(unlabelled)'}"
        f"; rate = least-squares slope per minute over {low:g}–{high:g} min ({inside} reads); "
        + (f"blank mean rate {result.blank.mean:.4g} per min from {len(result.blank.wells)} "
           "wells." if result.blank else "no blank correction."),
        "", "| group | wells | mean rate /min | SD | CV % | corrected /min | flags |",
        "|---|---|---|---|---|---|---|",
    ]
    for g in result.groups:
        lines.append(
            f"| {g.name} | {' '.join(g.wells)} | {_num(g.mean)} | {_num(g.sd, 3)} | "
            f"{_num(g.cv_percent, 3)} | {_num(g.mean_corrected)} | "
            f"{', '.join(f.value for f in g.flags)} |"
        )
    notes = [f"- {g.name}: {n}" for g in result.groups for n in g.notes
             if "one well only" not in n]
    if notes:
        lines += ["", "### Flags", "", *notes]
    if result.warnings:
        lines += ["", "### Warnings", "", *(f"- {w}" for w in result.warnings)]
    return "\n".join(lines) + "\n"


RATE_FILES = {"table_csv": "rates.csv", "table_md": "rates.md", "json": "rates.json"}


def write_rates(result: RatesResult, out_dir: str | Path) -> dict[str, Path]:
    """Write rates.csv, rates.md, rates.json and kinetics.png into ``out_dir``."""
    from plateflow.analysis.plots_kinetic import plot_kinetics
    from plateflow.cli.common import write_atomic

    out = Path(out_dir)
    paths = {name: out / filename for name, filename in RATE_FILES.items()}
    write_atomic(paths["table_csv"], rates_csv(result))
    write_atomic(paths["table_md"], rates_markdown(result))
    write_atomic(paths["json"], result.model_dump_json(indent=2) + "\n")
    signal = result.measurement + (f" − {result.reference}" if result.reference else "")
    paths["kinetics"] = plot_kinetics(
        result.kinetic, [(g.name, g.wells) for g in result.groups], out / "kinetics.png",
        signal=f"signal ({signal} nm)" if signal else "signal",
    )
    return paths
