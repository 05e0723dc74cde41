"""Benchmark: worst-case parse time on adversarial text, and how it scales (issue 12, point 3).

Each generator repeats one hostile pattern (a run of letters, digits, spaces, separators,
repeated units, glued sentences ...) to a given size.  The parse must stay linear: a
text 100 times longer may take at most about 100 times as long, and 50 kB of any of
them must parse in at most 1 s.  Prints, per generator, the median CPU time at the small
size and at 100 x that size, the ratio, and then the worst case.

    python bench/bench_parse_worst.py                  # 500 B vs 50 kB, 3 runs each
    python bench/bench_parse_worst.py --base 200 --runs 1 --only letters spaces
"""

from __future__ import annotations

import argparse
import contextlib
import signal
import statistics
import time
from collections.abc import Callable

from bench_parse import clear_parser_caches

from plateflow.errors import InputError
from plateflow.parse import parse_protocol


def _repeat(unit: str) -> Callable[[int], str]:
    return lambda size: (unit * (size // len(unit) + 1))[:size]


GENERATORS: dict[str, Callable[[int], str]] = {
    "letters": lambda size: "x" * size,
    "upper": lambda size: "A" * size,
    "camel": _repeat("abcDef"),
    "digits": lambda size: "1" * size,
    "spaces": lambda size: "Add " + " " * (size - 5) + "x",
    "tabs-newlines": _repeat(" \t\n"),
    "dots": lambda size: "." * size,
    "digit-dots": _repeat("1."),
    "decimals": _repeat("1.5 "),
    "dashes": _repeat("1-"),
    "commas": _repeat("a, "),
    "separators": _repeat(" ;,:/|-"),
    "units": _repeat("10 µL "),
    "units-glued": _repeat("10µL"),
    "unit-soup": _repeat("1 2 3 µl ml min h °C nm rpm x "),
    "plus-minus": _repeat("500 ± "),
    "times": _repeat("3 x 3 x "),
    "ranges": _repeat("1-2-3 h "),
    "concentrations": _repeat("1 µg/mL 1:1000 "),
    "wells": _repeat("A1-H12 "),
    "well-words": _repeat("wells "),
    "sentences": _repeat("Add 10 µL to each well. "),
    "sentences-glued": _repeat("Add 10 uL.Wash."),
    "one-long-step": lambda size: "Add 100 µL of " + ("buffer " * size)[: size - 30] + " to wells.",
    "lines": _repeat("Add 10 µL\n"),
    "wrapped-lines": _repeat("incubate the plate and\n"),
    "list-items": _repeat("1. Wash 3 times.\n"),
    "parens": lambda size: "(" * size,
    "stars": _repeat("*a"),
    "underscores": _repeat("_a"),
    "html": _repeat("<a"),
    "entities": _repeat("&deg;"),
    "table": _repeat("| 1 | 2 | 3 |\n"),
    # a step whose brackets are long: the parser blanks brackets to spaces, and a pattern
    # that starts with spaces tried every place of such a run (quadratic, 61 s at 40 kB)
    "bracket-legend": lambda size: ("Add 50 uL of X to columns 1 (" + "row A: x, " * size)[
        : size - 2] + ").",
    "bracket-notes": lambda size: ("Add 50 uL of X to each well (" + "see note 3 and " * size)[
        : size - 2] + ").",
    "bracket-steps": _repeat("Add 50 µL of X (a note) and 50 µL of Y (another) to wells. "),
    # one line of lower-case sentence starts: the prefix before each was split again (1.1 s)
    "lower-starts": _repeat("ab. wash it 3x. "),
    # lines that each hold one bar: the two-column test tried again from each line (14 s
    # for 8 kB)
    "lone-bars": _repeat("|\n"),
    # a bench card's rows under one label: each row walked up over all rows above it (2 s)
    "card-rows": lambda size: "Then:      200 uL reagent to every column of the plate\n" + (
        "           10 min at 37 C on the bench top with the lid kept closed and tight\n"
        * size)[: size - 56],
}
"""Hostile texts by name: each returns a text of exactly ``size`` characters (or close)."""


class _Timeout(Exception):
    pass


def _alarm(*_args: object) -> None:
    raise _Timeout


def parse_seconds(text: str, limit_s: int = 60) -> float:
    """CPU seconds of this process to parse ``text`` (refusals count as parses); ``inf`` past
    ``limit_s`` of wall time.  CPU time, because wall time on a shared machine mostly
    measures the other jobs."""
    # Each parse starts cold, as for a new text: the per-sentence caches would otherwise
    # serve the small text's repeated runs (the large text's clauses are past their key
    # length), and the ratio would compare a warm parse with a cold one.
    clear_parser_caches()
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(limit_s)
    start = time.process_time()
    try:
        with contextlib.suppress(InputError):
            parse_protocol(text)
        return time.process_time() - start
    except _Timeout:
        return float("inf")
    finally:
        signal.alarm(0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", type=int, default=500, help="small size in characters")
    parser.add_argument("--factor", type=int, default=100, help="large size = base x factor")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--only", nargs="*", default=None)
    args = parser.parse_args()
    parse_seconds("Add 100 µL of buffer to each well.")  # warm-up: imports, unit registry

    rows = []
    for name, generate in GENERATORS.items():
        if args.only and name not in args.only:
            continue
        small, large = generate(args.base), generate(args.base * args.factor)
        t_small = statistics.median(parse_seconds(small) for _ in range(args.runs))
        t_large = statistics.median(parse_seconds(large) for _ in range(args.runs))
        ratio = t_large / t_small if t_small > 0 else float("inf")
        per_50kb = t_large * 50_000 / max(len(large), 1)
        rows.append((name, t_small, t_large, ratio, per_50kb))
        print(f"{name:16} {len(small):6} B {t_small * 1e3:8.2f} ms   {len(large):7} B "
              f"{t_large * 1e3:9.1f} ms   x{ratio:6.1f}   {per_50kb:6.3f} s/50kB", flush=True)
    worst = max(rows, key=lambda row: row[4])
    worst_ratio = max(rows, key=lambda row: row[3])
    print(f"worst time: {worst[0]} {worst[4]:.3f} s per 50 kB "
          f"({'meets' if worst[4] <= 1 else 'misses'} the 1 s target)")
    print(f"worst scaling: {worst_ratio[0]} x{worst_ratio[3]:.1f} for x{args.factor} text "
          f"({'linear' if worst_ratio[3] <= args.factor * 1.5 else 'super-linear'})")


if __name__ == "__main__":
    main()
