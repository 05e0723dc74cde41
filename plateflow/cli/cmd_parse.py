"""CLI: ``plateflow parse`` (protocol text -> structured protocol) and ``plateflow score``."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from plateflow.cli.common import guarded, read_text_file, write_atomic
from plateflow.cli.main import app
from plateflow.errors import InputError

FORMATS = ("tagged", "json", "bench")


def _layout_warnings(protocol, layout_path: Path) -> list[str]:
    """Steps that draw on layout groups the layout does not have."""
    from plateflow.model.layout import WellRole
    from plateflow.model.layout_io import read_layout
    from plateflow.model.protocol import DispenseStep

    layout = read_layout(layout_path)
    roles = {w.role for w in layout.wells}
    needs = {"standards": WellRole.CALIBRANT, "samples": WellRole.SAMPLE,
             "blanks": WellRole.BLANK, "controls": WellRole.CONTROL}
    out = []
    for index, step in enumerate(protocol.instrument, start=1):
        if isinstance(step, DispenseStep) and step.from_layout and isinstance(step.target, str) \
                and step.target in needs \
                and needs[step.target] not in roles:
            out.append(f"step {index} (dispense {step.reagent}): the layout {layout_path.name} "
                       f"has no {needs[step.target].value} wells")
    return out


@app.command("parse")
@guarded
def parse_command(
    protocol: Path = typer.Argument(..., help="Protocol text file (UTF-8), or - for stdin."),
    layout: Path | None = typer.Option(
        None, "--layout", "-l", help="Plate layout (.csv/.json) to check the steps against."),
    as_json: bool = typer.Option(False, "--json", help="Print the structured protocol JSON."),
    fmt: str = typer.Option("tagged", "--format", "-f",
                            help="tagged (default), json, or bench (the benchmark prediction, see "
                            "docs/benchmark-format.md)."),
    parser: str = typer.Option("rules", "--parser", help="Parser spec (default: rules, offline)."),
    out: Path | None = typer.Option(None, "--out", "-o",
                                    help="Write the output to this file instead of stdout."),
) -> None:
    """Parse a natural-language protocol into a structured protocol, offline.

    Prints the tagged text (<KIT_TITLE>, <MANUAL> with the reservoir map, <INSTRUMENT>),
    the structured JSON (--json), or exactly the benchmark prediction JSON
    (--format bench). Warnings (missing volumes, moved steps, unreadable plate
    sentences) go to stderr; every step keeps the source line it came from.

    Examples:

      plateflow parse examples/elisa_kit_manual.txt

      plateflow parse examples/elisa_kit_manual.txt --json -o structured.json

      plateflow parse my_protocol.txt --format bench > prediction.json

      cat notes.txt | plateflow parse - --layout examples/elisa_kit_manual_layout.csv
    """
    from plateflow.model.render import render_tagged
    from plateflow.parse import to_bench
    from plateflow.parsers import get_parser

    fmt = "json" if as_json else fmt.lower()
    if fmt not in FORMATS:
        raise InputError(f"unknown --format {fmt!r}: use {', '.join(FORMATS)}")
    parse = get_parser(parser)
    text = read_text_file(protocol)
    structured = parse(text)
    warnings = structured.all_warnings()
    if layout is not None:
        warnings += _layout_warnings(structured, layout)
    if fmt == "bench":
        body = json.dumps(to_bench(structured), indent=1, ensure_ascii=False) + "\n"
    elif fmt == "json":
        body = structured.model_dump_json(indent=1) + "\n"
    else:
        body = render_tagged(structured, numbered=True)  # as its warnings name steps
    for warning in warnings:
        typer.echo(f"warning: {warning}", err=True)
    if out is None:
        typer.echo(body, nl=False)
        return
    try:
        write_atomic(out, body)
    except OSError as exc:
        raise InputError(f"cannot write {out}: {exc.strerror}") from None
    typer.echo(f"wrote {out} ({len(structured.instrument)} instrument steps, "
               f"{len(structured.manual)} manual steps)", err=True)


def format_scores(summary) -> str:
    """The per-case table, the per-op misses and the summary line (last)."""
    width = max([len(c.case) for c in summary.cases] + [4])
    lines = [f"{'case':<{width}}  score      T      C      P"]
    for case in summary.cases:
        note = "  (negative example)" if case.negative else ""
        note += f"  error: {case.error}" if case.error else ""
        lines.append(f"{case.case:<{width}}  {case.score:5.3f}  {case.t:5.0f}  {case.c:5.0f}  "
                     f"{case.p:5.0f}{note}")
    misses = summary.misses_by_op()
    if misses:
        lines += ["", "misses by op:"]
        for op in sorted(misses, key=lambda o: -misses[o].total):
            miss = misses[op]
            params = ", ".join(f"{k} {v}" for k, v in sorted(miss.params.items(),
                                                            key=lambda kv: -kv[1]))
            lines.append(f"  {op:<9} missing {miss.missing}, extra {miss.extra}"
                         + (f", wrong {params}" if params else ""))
    lines += ["", f"mean score {summary.mean:.3f} over {summary.count} cases, "
              f"{summary.exact} exact"]
    return "\n".join(lines)


@app.command("score")
@guarded
def score_command(
    cases_dir: Path = typer.Argument(..., help="Folder of NAME.txt + NAME.json cases."),
    parser: str = typer.Option("rules", "--parser", help="Parser spec to score (rules)."),
    as_json: bool = typer.Option(False, "--json", help="Print all case scores as JSON."),
) -> None:
    """Score a parser on benchmark cases (docs/benchmark-format.md): per case, per op, and the mean.

    Each case's text is parsed, converted to the prediction format and aligned with
    the expected steps; a case scores max(C - P, 0) / T. A case with no expected
    steps is a negative example: an empty prediction scores 1. The last line is the
    summary, e.g. 'mean score 0.873 over 12 cases, 5 exact'.

    Examples:

      plateflow score benchmarks/elisa

      plateflow score benchmarks/elisa --parser rules

      plateflow score benchmarks/elisa --json > scores.json
    """
    from plateflow.evaluation.score import score_dir
    from plateflow.parse import to_bench
    from plateflow.parsers import get_parser

    if not cases_dir.is_dir():
        raise InputError(f"cases folder {cases_dir} does not exist")
    parse = get_parser(parser)
    summary = score_dir(cases_dir, lambda text: to_bench(parse(text)))
    if as_json:
        typer.echo(summary.model_dump_json(indent=1))
        return
    typer.echo(format_scores(summary))
