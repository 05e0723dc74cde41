"""Tables of an analysis (CSV and markdown) and writing a whole result folder."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from plateflow.analysis.plots import write_plots
from plateflow.cli.common import write_atomic
from plateflow.model.analysis import AnalysisResult, SampleResult

RESULT_FILES = {"table_csv": "results.csv", "table_md": "results.md", "json": "analysis.json"}

SAMPLE_COLUMNS = (
    "sample", "role", "wells", "n", "mean_raw", "sd", "cv_percent", "mean_corrected",
    "concentration_in_well", "dilution", "concentration", "flags",
)


def _num(value: float | None, digits: int = 4) -> str:
    return "" if value is None else f"{value:.{digits}g}"


def _concentration(sample: SampleResult) -> str:
    return _num(sample.concentration) if sample.concentration is not None else \
        (sample.bound or "")


def samples_csv(result: AnalysisResult) -> str:
    """One row per sample/control; full-precision numbers, flags joined by ';'."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(SAMPLE_COLUMNS)
    for s in result.samples:
        writer.writerow([
            s.sample, s.role.value, " ".join(s.wells), len(s.wells), repr(s.mean_raw),
            "" if s.sd is None else repr(s.sd),
            "" if s.cv_percent is None else f"{s.cv_percent:.2f}", repr(s.mean_corrected),
            "" if s.concentration_in_well is None else repr(s.concentration_in_well),
            f"{s.dilution:g}",
            repr(s.concentration) if s.concentration is not None else (s.bound or ""),
            ";".join(f.value for f in s.flags),
        ])
    return out.getvalue()


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(cell.replace("|", "/") for cell in row) + " |" for row in rows]
    return lines


def markdown_report(result: AnalysisResult) -> str:
    """The fit, the calibrant table, the sample table and the warnings, as markdown."""
    fit = result.fit
    unit = f" ({result.concentration_unit})" if result.concentration_unit else ""
    signal = result.measurement + (f" − {result.reference}" if result.reference else "")
    lines = [f"## Analysis of {Path(result.source).name or 'reads'}", ""]
    kinetic = ""
    if result.kinetic is not None:
        low, high = (t / 60 for t in result.kinetic.window_s)
        reads = len(result.kinetic.times_s)
        kinetic = (f"; calibrants on their mean signal, samples as a rate per minute (slope of "
                   f"{reads} reads over {low:g}–{high:g} min)" if result.sample_unit else
                   f" as a rate per minute (least-squares slope of {reads}"
                   f" reads over {low:g}–{high:g} min)")
    lines.append(
        f"Assay {result.assay}; signal {signal + ' nm' if signal else '(unlabelled)'}{kinetic}; "
        + (f"blank mean {result.blank.mean:.4f} from {len(result.blank.wells)} wells"
           if result.blank else "no blank correction")
        + "."
    )
    params = ", ".join(f"{k} = {v:.6g}" for k, v in fit.parameters.items())
    lines += [
        "",
        f"Fit: {fit.model} `{fit.equation}` with {params}; R² = {fit.r_squared:.4f} over "
        f"{fit.n_levels} levels, {fit.direction}; calibrated range "
        f"{fit.calibrated_range[0]:g}–{fit.calibrated_range[1]:g}{unit}.",
    ]
    if fit.candidates:
        scores = ", ".join(f"{k} {_num(v, 5) or 'n/a'}" for k, v in fit.candidates.items())
        lines.append(f"Model chosen by lowest AICc ({scores}).")
    lines += ["", "### Calibrants", ""]
    lines += _table(
        ["level", f"concentration{unit}", "wells", "mean raw", "CV %", "mean corrected",
         "back-calculated", "recovery %", "flags"],
        [[
            "" if c.level is None else str(c.level), f"{c.concentration:g}", " ".join(c.wells),
            _num(c.mean_raw), _num(c.cv_percent, 3), _num(c.mean_corrected),
            _num(c.back_calculated), _num(c.recovery_percent, 3),
            ", ".join(f.value for f in c.flags),
        ] for c in result.calibrants],
    )
    lines += ["", "### Samples", ""]
    if result.sample_unit:
        unit = f" ({result.sample_unit})"
    lines += _table(
        ["sample", "wells", "mean raw", "SD", "CV %", "mean corrected",
         f"in well{unit}", "dilution", f"concentration{unit}", "flags"],
        [[
            s.sample + (" (control)" if s.role.value == "control" else ""), " ".join(s.wells),
            _num(s.mean_raw), _num(s.sd, 3), _num(s.cv_percent, 3), _num(s.mean_corrected),
            _num(s.concentration_in_well), f"{s.dilution:g}", _concentration(s),
            ", ".join(f.value for f in s.flags),
        ] for s in result.samples],
    )
    notes = [f"- {s.sample}: {note}" for s in result.samples for note in s.notes
             if "one well only" not in note]
    notes += [f"- calibrant {c.concentration:g}: {note}" for c in result.calibrants
              for note in c.notes]
    if notes:
        lines += ["", "### Flags", "", *notes]
    if result.warnings:
        lines += ["", "### Warnings", "", *(f"- {w}" for w in result.warnings)]
    return "\n".join(lines) + "\n"


def write_report(result: AnalysisResult, out_dir: str | Path) -> dict[str, Path]:
    """Write results.csv, results.md, analysis.json and the PNG plots into ``out_dir``."""
    out = Path(out_dir)
    paths = {name: out / filename for name, filename in RESULT_FILES.items()}
    write_atomic(paths["table_csv"], samples_csv(result))
    write_atomic(paths["table_md"], markdown_report(result))
    write_atomic(paths["json"], result.model_dump_json(indent=2) + "\n")
    paths.update(write_plots(result, out))
    if result.kinetic is not None:
        from plateflow.analysis.plots_kinetic import plot_kinetics

        groups = [(f"calibrant {c.concentration:g}", c.wells) for c in result.calibrants]
        groups += [(s.sample, s.wells) for s in result.samples]
        paths["kinetics"] = plot_kinetics(result.kinetic, groups, out / "kinetics.png")
    return paths
