"""The sweep report: ``results.json`` -> ``report.md`` + ``report.html`` + PNG figures.

:func:`write_results` stores a sweep's rows (with where and how it ran) in an output
folder; :func:`write_report` renders that folder, so ``plateflow report DIR`` can
redraw a report without running anything.  Both write atomically.
"""

from __future__ import annotations

import html
import json
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from plateflow.errors import InputError
from plateflow.evaluation.summary import (
    CATEGORIES,
    MISS_COLUMNS,
    GroupSummary,
    op_misses,
    param_misses,
    summarize,
)
from plateflow.fileio import write_atomic

RESULTS_FILE = "results.json"
FIGURE_TITLES = {
    "fig7": "Fig. 7 - Parameter Accuracy per attempt, one panel per validator",
    "fig8": "Fig. 8 - pass decomposition per parser, one panel per validator",
    "fig9": "Fig. 9 - accuracy against latency; rule-based against direct mapping",
}


def _plots():
    """The figure module, imported on first use: results.json needs no matplotlib, and a
    missing one is one line naming the extra rather than a traceback."""
    try:
        from plateflow.evaluation import plots
    except ModuleNotFoundError as exc:
        if (exc.name or "").split(".")[0] not in ("matplotlib", "numpy"):
            raise
        raise InputError(
            f"the evaluation report draws its figures with matplotlib ({exc.name} is not "
            "installed): pip install 'plateflow[analysis]', or pass --no-report to write "
            "results.json only") from None
    return plots


def short_name(spec: str) -> str:
    """A parser/validator spec as a short label (see :func:`plots.short_name`)."""
    return _plots().short_name(spec)


def report_available() -> str | None:
    """None when :func:`write_report` can run here, else the one-line reason."""
    try:
        _plots()
    except InputError as exc:
        return str(exc)
    return None


def write_results(out_dir: Path, rows: list[dict[str, Any]], meta: dict[str, Any]) -> Path:
    """Write ``results.json`` (the rows plus the sweep's description) into ``out_dir``."""
    payload = {"version": 1, "written_at": datetime.now(UTC).astimezone().isoformat(
        timespec="seconds"), **meta, "rows": rows}
    path = Path(out_dir) / RESULTS_FILE
    write_atomic(path, json.dumps(payload, indent=1, ensure_ascii=False) + "\n")
    return path


def read_results(out_dir: Path) -> dict[str, Any]:
    path = Path(out_dir) / RESULTS_FILE
    if not path.is_file():
        raise InputError(f"{path} does not exist: run 'plateflow eval CASES_DIR --out "
                         f"{out_dir}' first")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: line {exc.lineno}: {exc.msg}") from None
    if not isinstance(data, dict) or not isinstance(data.get("rows"), list):
        raise InputError(f"{path} is not a plateflow eval results file (no 'rows' list)")
    return data


def _f(value: float | None, digits: int = 3) -> str:
    return "n/a" if value is None else f"{value:.{digits}f}"


def _seconds(value: float) -> str:
    return f"{value * 1000:.1f} ms" if value < 1 else f"{value:.2f} s"


def _summary_table(groups: list[GroupSummary]) -> tuple[list[str], list[list[str]]]:
    width = max((len(g.by_attempt) for g in groups), default=0)
    head = ["Parser", "Validator", "Mapping", "n", "PA w/o regen",
            *[f"PA attempt {k}" for k in range(1, width + 1)],
            *CATEGORIES, "latency att. 1", "latency all att.", "validator att. 1",
            "tokens in/out", "cost USD", "FORMAT score", "FORMAT = 1", "command layer"]
    body = []
    for g in groups:
        tokens = ("n/a" if g.input_tokens is None
                  else f"{g.input_tokens}/{g.output_tokens or 0}")
        body.append([
            short_name(g.parser), short_name(g.validator), g.mapping, str(g.cases),
            _f(g.wo_regen), *[_f(v) for v in g.by_attempt],
            *[f"{g.passes.get(c, 0)} ({g.share(c):.2f})" for c in CATEGORIES],
            _seconds(g.latency_s), _seconds(g.latency_total_s), _seconds(g.validate_s),
            tokens, "n/a" if g.cost_usd is None else f"{g.cost_usd:.4f}",
            _f(g.format_final), f"{g.format_exact}/{g.cases}", _f(g.command_final),
        ])
    return head, body


def _miss_table(rows: list[dict[str, Any]]) -> tuple[list[str], list[list[str]]]:
    head = ["Parser", "Validator", "Mapping", "op", *MISS_COLUMNS]
    body = []
    for (parser, validator, mapping), ops in op_misses(rows).items():
        for op in sorted(ops):
            body.append([short_name(parser), short_name(validator), mapping, op,
                         *[str(n) for n in ops[op]]])
    return head, body


def _param_table(rows: list[dict[str, Any]]) -> tuple[list[str], list[list[str]]]:
    head = ["Parser", "Validator", "Mapping", "parameter", "wrong in paired steps"]
    body = []
    for (parser, validator, mapping), params in param_misses(rows).items():
        for name, count in sorted(params.items(), key=lambda kv: (-kv[1], kv[0])):
            body.append([short_name(parser), short_name(validator), mapping, name,
                         str(count)])
    return head, body


def _case_table(rows: list[dict[str, Any]]) -> tuple[list[str], list[list[str]]]:
    head = ["Case", "Parser", "Validator", "Mapping", "outcome", "PA w/o regen", "PA final",
            "FORMAT final", "command layer", "note"]
    body = []
    for row in sorted(rows, key=lambda r: (r["case"], r["parser"], r["validator"])):
        attempts = row.get("attempts") or []
        final = next((a for a in attempts if a["passed"]), attempts[-1] if attempts else None)
        accuracy = final["accuracy"] if final else {}
        failed = f"{final['failed_stage']}: {final['error']}" if final and final.get(
            "error") else ""
        note = "; ".join(n for n in (row.get("command_error"), row.get("error"), failed) if n)
        body.append([row["case"], short_name(row["parser"]), short_name(row["validator"]),
                     row["mapping"], row.get("outcome") or "", _f(row["wo_regen"]),
                     _f(row["final"]), _f(accuracy.get("format_score")),
                     _f(accuracy.get("command_value")), note[:200]])
    return head, body


def _md_table(head: list[str], body: list[list[str]]) -> str:
    def cell(text: str) -> str:
        return text.replace("|", "\\|").replace("\n", " ")

    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(cell(c) for c in row) + " |" for row in body]
    return "\n".join(lines)


def _html_table(head: list[str], body: list[list[str]]) -> str:
    rows = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>"
                   for row in body)
    heads = "".join(f"<th>{html.escape(h)}</th>" for h in head)
    return f"<table><thead><tr>{heads}</tr></thead><tbody>{rows}</tbody></table>"


def _facts(data: dict[str, Any], groups: list[GroupSummary]) -> list[tuple[str, str]]:
    rows = data["rows"]
    site = data.get("site") or (rows[0].get("site") if rows else {}) or {}
    params = groups[0].call_params if groups else {}
    endpoints = sorted({e for g in groups for e in g.endpoints})
    return [
        ("cases", f"{data.get('cases_dir', '?')} ({len({r['case'] for r in rows})} cases)"),
        ("platform", str(data.get("platform", "?"))),
        ("parsers", ", ".join(dict.fromkeys(r["parser"] for r in rows))),
        ("validators", ", ".join(dict.fromkeys(r["validator"] for r in rows))),
        ("mappings", ", ".join(dict.fromkeys(r["mapping"] for r in rows))),
        ("attempts", str(data.get("attempts", "?"))),
        ("call parameters", ", ".join(f"{k}={v}" for k, v in params.items()) or "n/a"),
        ("measured on", f"{site.get('host', '?')}: {site.get('os', '?')}, "
                        f"{site.get('cpus', '?')} CPUs, Python {site.get('python', '?')}, "
                        f"time zone {site.get('timezone', '?')}"),
        ("endpoints", "; ".join(endpoints) or "n/a"),
        ("measured", f"{min((r['measured_at'] for r in rows), default='?')} to "
                     f"{max((r['measured_at'] for r in rows), default='?')}"),
        ("command", data.get("command", "")),
    ]


NOTES = [
    "Parameter Accuracy (PA) = (max(C_struct - P_struct, 0) + max(C_seq - P_seq, 0)) / "
    "(T_struct + T_seq), see docs/metrics.md. The structured layer is the score of "
    "docs/benchmark-format.md (the same code as 'plateflow score'); the command layer "
    "compares command blocks with the compiler's output for the expected steps on the case layout.",
    "'w/o regen' is the accuracy of attempt 1's output whatever the validator said; "
    "'attempt k' is the accuracy of what the loop holds after at most k attempts (it "
    "stops at the first pass). A deterministic parser (the offline rules) is not "
    "retried, so its attempts 2 and 3 repeat attempt 1.",
    "Latency is parser call start to end of rule-based mapping, per protocol, for "
    "attempt 1 ('latency att. 1') and summed over the attempts a case used ('latency all "
    "att.'); the validator's time is reported separately.",
    "Cases whose expected steps do not compile on their layout have no command layer; "
    "their PA is the structured layer alone (see the per-case note).",
    "A prediction the compiler refuses (a shake without a speed, more liquids than "
    "reservoir positions) has no command blocks: its command layer scores 0 whatever its "
    "structured layer; the per-case note names the refusal. The command layer has many "
    "more rows than the structured layer has parameters, so it dominates PA, as in the "
    "paper's definition.",
]


def write_report(out_dir: Path) -> dict[str, Path]:
    """Render ``out_dir/results.json`` into report.md, report.html and the figures."""
    out_dir = Path(out_dir)
    data = read_results(out_dir)
    rows = data["rows"]
    if not rows:
        raise InputError(f"{out_dir / RESULTS_FILE} holds no results: the sweep finished "
                         "no case (see its error messages)")
    groups = summarize(rows)
    plots = _plots()
    figures = plots.write_figures(groups, out_dir)
    facts = _facts(data, groups)
    tables = [("Summary per parser x validator", _summary_table(groups)),
              ("Misses per operation (final attempt; structured layer, then command layer)",
               _miss_table(rows)),
              ("Wrong parameters in paired steps (structured layer, final attempt)",
               _param_table(rows)),
              ("Per case", _case_table(rows))]
    extra_notes = list(data.get("notes", []))

    md = ["# plateflow evaluation report", ""]
    md += [f"- **{k}**: {v}" for k, v in facts if v]
    md += ["", "## Notes", ""] + [f"- {n}" for n in NOTES + extra_notes]
    for title, (head, body) in tables[:1]:
        md += ["", f"## {title}", "", _md_table(head, body)]
    md += ["", "## Figures", ""]
    for key in figures:
        title = FIGURE_TITLES[key]
        md += [f"### {title}", "", f"![{title}]({plots.FIGURES[key]})", ""]
    for title, (head, body) in tables[1:]:
        md += [f"## {title}", "", _md_table(head, body), ""]
    md_path = out_dir / "report.md"
    write_atomic(md_path, "\n".join(md).rstrip() + "\n")

    style = ("body{font-family:system-ui,sans-serif;margin:2em;max-width:1400px}"
             "table{border-collapse:collapse;font-size:13px;margin:1em 0}"
             "td,th{border:1px solid #ccc;padding:3px 6px;text-align:left}"
             "th{background:#f1f3f5}img{max-width:100%;border:1px solid #eee}")
    parts = [f"<!doctype html><html><head><meta charset='utf-8'><title>plateflow evaluation"
             f"</title><style>{style}</style></head><body><h1>plateflow evaluation report</h1>",
             "<ul>" + "".join(f"<li><b>{html.escape(k)}</b>: {html.escape(str(v))}</li>"
                              for k, v in facts if v) + "</ul>",
             "<h2>Notes</h2><ul>" + "".join(f"<li>{html.escape(n)}</li>"
                                            for n in NOTES + extra_notes) + "</ul>"]
    head, body = tables[0][1]
    parts.append(f"<h2>{html.escape(tables[0][0])}</h2>{_html_table(head, body)}")
    parts.append("<h2>Figures</h2>")
    for key in figures:
        parts.append(f"<h3>{html.escape(FIGURE_TITLES[key])}</h3>"
                     f"<img src='{plots.FIGURES[key]}' alt='{html.escape(FIGURE_TITLES[key])}'>")
    for title, (head, body) in tables[1:]:
        parts.append(f"<h2>{html.escape(title)}</h2>{_html_table(head, body)}")
    parts.append("</body></html>")
    html_path = out_dir / "report.html"
    write_atomic(html_path, "\n".join(parts) + "\n")
    return {"markdown": md_path, "html": html_path, **figures}
