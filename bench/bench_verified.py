"""How often a VERIFIED run is the assay its text describes: translate each case, then score it.

For every ``NAME.txt`` of a cases folder (with its ``NAME_layout.csv`` where one exists) this
runs :func:`plateflow.loop.translate` with the offline parser and validator, notes the
outcome (VERIFIED, NEEDS REVIEW or REFUSED) and scores the parse against ``NAME.json`` as
``plateflow score`` does.  It prints one line per case and, per folder, how many runs were
verified and how many of those are right (score 1.000, or at least 0.9): the precision of
the word VERIFIED, which matters more than how many runs pass.

    python bench/bench_verified.py benchmarks/blind21
    python bench/bench_verified.py benchmarks/blind21 benchmarks/blind20 --quiet

This is a measurement, not a test: it needs no fixture and asserts nothing.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path


def _one(path: Path) -> tuple[str, float | None, str]:
    from plateflow.errors import PlateflowError
    from plateflow.evaluation.cases import load_case
    from plateflow.evaluation.score import score_case
    from plateflow.loop import translate
    from plateflow.parse import parse_protocol, to_bench

    case = load_case(path, keep_layout_error=True)
    if case.layout_error:
        return "LAYOUT ERROR", None, case.layout_error
    try:
        record = translate(case.text, case.layout, protocol_name=case.id)
        outcome = str(record.verification.value if record.verification else record.outcome)
    except PlateflowError as error:
        return "ERROR", None, str(error)[:80]
    try:
        predicted = to_bench(parse_protocol(case.text))
    except PlateflowError:
        return outcome, 0.0, ""
    return outcome, score_case(case.expected, predicted, case.id).score, ""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", type=Path, nargs="+")
    parser.add_argument("--quiet", action="store_true", help="only the summary lines")
    args = parser.parse_args()
    for folder in args.folders:
        rows = []
        for path in sorted(folder.glob("*.txt")):
            if not path.with_suffix(".json").exists():
                continue
            outcome, score, note = _one(path)
            rows.append((path.stem, outcome, score))
            if not args.quiet:
                shown = f"{score:.3f}" if score is not None else "  -  "
                print(f"{path.stem:28} {outcome:13} {shown}  {note}", flush=True)
        verified = [s for _, o, s in rows if o.upper().startswith("VERIFIED") and s is not None]
        exact = sum(s >= 0.9995 for s in verified)
        near = sum(s >= 0.9 for s in verified)
        mean = f"{statistics.mean(verified):.3f}" if verified else "-"
        print(f"{folder}: {len(rows)} cases, {len(verified)} verified; of those {exact} exact, "
              f"{near} scoring >= 0.9, mean {mean}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
