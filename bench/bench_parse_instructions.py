"""Benchmark: machine instructions per parse (valgrind), a figure the machine's load cannot move.

On a shared machine a paired timing (``bench_parse.py --baseline``) still moves by 10-40 %
between rounds.  Valgrind's cachegrind counts the instructions a process runs; the count of
a process that parses the text k times less that of one that parses it 0 times, over k, is
the cost of one parse (imports, tables and pattern compilation cancel out).  It is no time
(cache misses and branch prediction are not in it) but it is the same on every run to about
1 %, so it shows a change of a few per cent that timings cannot.

    python bench/bench_parse_instructions.py                    # examples/elisa_kit_manual.txt
    python bench/bench_parse_instructions.py --baseline /tmp/pf-base --parses 10

Each child runs with ``PYTHONHASHSEED=0`` after one process has filled the pattern cache
(plateflow.regex_cache), so that neither count includes compiling patterns.  Needs valgrind;
each count takes about a minute under it.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

_CHILD = """
import sys
from bench.bench_parse import clear_parser_caches
from plateflow.parse import parse_protocol
text = open(sys.argv[1], encoding="utf-8").read()
parse_protocol(text)
parse_protocol(text)  # warm: imports, tables, patterns
for _ in range(int(sys.argv[2])):
    clear_parser_caches()
    parse_protocol(text)
"""


def _run(checkout: Path, text: Path, parses: int, valgrind: bool) -> int:
    """Instructions of one child process (0 without valgrind: the warm-up run)."""
    # run in the checkout: "python -c" puts the working directory first on sys.path
    env = {**os.environ, "PYTHONPATH": str(checkout), "PYTHONHASHSEED": "0"}
    command = [sys.executable, "-c", _CHILD, str(text.resolve()), str(parses)]
    if not valgrind:
        subprocess.run(command, env=env, cwd=checkout, check=True)
        return 0
    done = subprocess.run(["valgrind", "--tool=cachegrind", "--cache-sim=no",
                           "--cachegrind-out-file=/dev/null", *command], env=env, cwd=checkout,
                          check=True, capture_output=True, text=True)
    found = re.search(r"I\s+refs:\s+([\d,]+)", done.stderr)
    if found is None:
        raise SystemExit(f"no instruction count in valgrind's output:\n{done.stderr[-2000:]}")
    return int(found.group(1).replace(",", ""))


def per_parse(checkout: Path, text: Path, parses: int) -> float:
    """Instructions of one parse of ``text`` by the code of ``checkout``."""
    _run(checkout, text, 0, valgrind=False)  # fill the pattern cache first
    return (_run(checkout, text, parses, True) - _run(checkout, text, 0, True)) / parses


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--text", type=Path, default=REPO / "examples/elisa_kit_manual.txt")
    parser.add_argument("--parses", type=int, default=5)
    parser.add_argument("--baseline", type=Path, default=None,
                        help="another checkout to count too (e.g. a git archive of main)")
    args = parser.parse_args()
    if shutil.which("valgrind") is None:
        raise SystemExit("valgrind is not installed")
    checkouts = {"this": REPO}
    if args.baseline is not None:
        checkouts["baseline"] = args.baseline.resolve()
    counts = {name: per_parse(path, args.text, args.parses) for name, path in checkouts.items()}
    print(f"{args.text.name}: instructions per parse ({args.parses} parses less 0)")
    for name, count in counts.items():
        print(f"{name:10} {count / 1e6:8.2f} M")
    if "baseline" in counts:
        print(f"this / baseline: {counts['this'] / counts['baseline']:.3f}")


if __name__ == "__main__":
    main()
