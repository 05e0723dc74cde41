"""CLI: plateflow verify-bench: does the verifier let wrong translations through?"""

from __future__ import annotations

from pathlib import Path

import typer

from plateflow.cli.common import guarded
from plateflow.cli.main import app


@app.command("verify-bench")
@guarded
def verify_bench(
    folders: list[Path] = typer.Argument(
        ..., help="Benchmark folders of NAME.txt + NAME.json cases (optional NAME_layout.csv; "
        "without one, the default layout)."),
    platform: str = typer.Option("bioforge", "--platform", "-p", help="Robot platform id."),
    reasons: int = typer.Option(1, "--reasons", help="Findings shown per case."),
    threshold: float = typer.Option(0.95, "--threshold",
                                    help="A VERIFIED run scoring below this is counted wrong."),
) -> None:
    """Translate every case offline and set its outcome beside its benchmark score.

    Prints per case the outcome (VERIFIED, NEEDS REVIEW, REFUSED) and the score, then
    how many VERIFIED runs score below the threshold (goal: none) and how many cases
    scoring 1.0 are REFUSED, with the first reason of each.

    Example:

      plateflow verify-bench benchmarks/elisa
    """
    from plateflow.loop.verify_bench import render, run_bench

    for folder in folders:
        result = run_bench(folder, platform)
        result.threshold = threshold
        typer.echo(render(result, reasons=reasons))
