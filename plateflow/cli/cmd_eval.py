"""CLI: plateflow eval (run a parser x validator x case sweep) and plateflow report DIR."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

import typer

from plateflow.cli.common import STORE_HELP, guarded, needs_extra, store_note
from plateflow.cli.main import app

SPECS = ("rules (offline), openai:MODEL, anthropic:MODEL, openai-compatible:URL#MODEL, "
         "llamacpp:/path/model.gguf")


def _split(values: list[str]) -> list[str]:
    return [part.strip() for value in values for part in value.split(",") if part.strip()]


@app.command("eval")
@guarded
def eval_command(
    cases_dir: Path = typer.Argument(..., help="Folder of NAME.txt + NAME.json cases "
                                     "(+ optional NAME_layout.csv)."),
    parser: list[str] = typer.Option(["rules"], "--parser", help=f"Parser spec(s), comma "
                                     f"separated or repeated: {SPECS}."),
    validator: list[str] = typer.Option(["rules"], "--validator", help="Validator spec(s), "
                                        "comma separated or repeated (rules = symbolic only)."),
    attempts: int = typer.Option(3, "--attempts", "-n", help="Most attempts per case (1-10)."),
    mapping: list[str] = typer.Option(["rules"], "--mapping", help="rules (the compiler maps) "
                                      "or direct (the parser model writes commands); "
                                      "'rules,direct' runs both."),
    concurrency: int = typer.Option(1, "--concurrency", "-j", help="Combinations run at once "
                                    "(threads)."),
    min_interval: float | None = typer.Option(
        None, "--min-interval", help="Rate limit: at least this many seconds between calls "
        "to one endpoint (overrides [client] min_interval_s)."),
    out: Path = typer.Option(Path("eval-out"), "--out", "-o", help="Folder for results.json "
                             "and the report."),
    store: str | None = typer.Option(None, "--store", help="Makes the sweep resumable. "
                                      + STORE_HELP),
    platform: str = typer.Option("bioforge", "--platform", "-p", help="Robot platform id or "
                                 "YAML file."),
    case: list[str] = typer.Option([], "--case", help="Only these case ids (repeatable)."),
    config: Path | None = typer.Option(None, "--config", help="Model config (TOML): "
                                       "temperature, seed, timeouts, prices."),
    note: list[str] = typer.Option([], "--note", help="A remark printed in the report "
                                   "(repeatable), e.g. what a small model's figures mean."),
    no_report: bool = typer.Option(False, "--no-report", help="Write results.json only."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
) -> None:
    """Measure parsers and validators on a benchmark: Parameter Accuracy, passes, latency.

    Every parser x validator (x mapping) x case runs through the self-correction loop.

    Results go to the run store as each case finishes.

    Rerunning the same command skips what is done: a killed sweep resumes, losing nothing.

    Then OUT/results.json and the report (report.md, report.html, Fig. 7-9 PNGs) are written.

    Examples:

      plateflow eval benchmarks/elisa --parser rules --validator rules

      plateflow eval benchmarks/elisa --out eval-elisa

      plateflow eval benchmarks/elisa --parser rules,openai:gpt-4.1 -j 4 --min-interval 1

      plateflow eval benchmarks/elisa --parser rules --validator anthropic:claude-sonnet-4-6

      plateflow eval benchmarks/elisa --parser openai-compatible:http://127.0.0.1:8080/v1#m

      plateflow eval benchmarks/elisa --case typos-hcg --case md-bradford-serum -n 2
    """
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
    )

    from plateflow.errors import InputError

    with needs_extra("plateflow eval"):
        from plateflow.agents.config import load_config
        from plateflow.evaluation.cases import load_cases
        from plateflow.evaluation.report import report_available, write_report, write_results
        from plateflow.evaluation.sweep import Sweep, measurement_site, plan
    from plateflow.model.platform import load_platform
    from plateflow.store import RunStore

    if not 1 <= attempts <= 10:
        raise InputError(f"--attempts must be between 1 and 10 (got {attempts})")
    robot = load_platform(platform)
    settings = load_config(config)
    if min_interval is not None:
        if min_interval < 0:
            raise InputError("--min-interval cannot be negative")
        settings.client.min_interval_s = min_interval
    cases = load_cases(cases_dir, only=case or None)
    if not cases:
        raise InputError(f"{cases_dir} holds no scorable case (all are marked EXCLUDE)")
    combos = plan(_split(parser), _split(validator), cases, attempts=attempts,
                  mappings=_split(mapping), platform=robot.id)
    if not no_report:
        # Said once the arguments are known to be good, and before a sweep of hours.
        missing = report_available()
        if missing is not None:
            raise InputError(missing)
    run_store = RunStore(store)
    sweep = Sweep(combos, robot, run_store, settings, concurrency=concurrency)
    todo, done = sweep.pending()
    failures: list[str] = []
    if not quiet:
        typer.echo(store_note(store), err=True)
        typer.echo(f"{len(combos)} combinations ({len(cases)} cases); {len(done)} already "
                   f"done, {len(todo)} to run", err=True)
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
               TimeElapsedColumn())
    with Progress(*columns, disable=quiet, transient=False) as bar:
        task = bar.add_task("eval", total=len(todo))

        def on_result(combo, row, error) -> None:
            if error:
                failures.append(f"{combo.case.id} ({combo.parser} / {combo.validator}): {error}")
            label = f"{combo.case.id[:28]:<28} {row['outcome'] if row else 'ERROR'}"
            bar.update(task, advance=1, description=label)

        rows = sweep.run(on_result)
    meta = {
        "cases_dir": str(cases_dir), "platform": robot.id, "attempts": attempts,
        "command": "plateflow " + " ".join(shlex.quote(a) for a in sys.argv[1:]),
        "store": run_store.location, "site": measurement_site(),
        "notes": [*note, *[f"not finished (retried on the next run): {f}" for f in failures]],
    }
    results = write_results(out, rows, meta)
    typer.echo(f"{len(rows)}/{len(combos)} combinations scored -> {results}")
    if not no_report and rows:
        written = write_report(out)
        typer.echo(f"report: {written['markdown']} and {written['html']}")
    for failure in failures:
        typer.echo(f"error: {failure}", err=True)
    if failures:
        raise typer.Exit(code=1)


@app.command("report")
@guarded
def report_command(
    out_dir: Path = typer.Argument(..., help="A folder written by 'plateflow eval' (holds "
                                   "results.json)."),
) -> None:
    """Redraw the evaluation report of a sweep folder from its results.json.

    Writes DIR/report.md and DIR/report.html with summary, per-op miss and per-case tables.

    Figures: accuracy per attempt (Fig. 7), pass decomposition (Fig. 8),

    accuracy vs latency and rule-based vs direct mapping (Fig. 9).

    Example:

      plateflow report eval-out
    """
    from plateflow.evaluation.report import write_report

    written = write_report(out_dir)  # a missing matplotlib is one InputError line
    typer.echo(f"report: {written['markdown']} and {written['html']}")
