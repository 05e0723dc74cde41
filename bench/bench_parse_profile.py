"""Where the parse spends its time: a sampling profile (SIGPROF every 0.3 ms of CPU).

cProfile charges its own cost per call to the caller, so a function that makes many small
calls (the sentence reader's ``_process``) looks far costlier than it is.  A sampler adds no
cost per call: each sample records the Python stack, and a share of samples is a share of
CPU time.  Prints the leaf functions (self time; C calls count to their Python caller), the
leaf lines, and the inclusive shares.  Unix only (signal.setitimer).

    python bench/bench_parse_profile.py                       # examples/elisa_kit_manual.txt
    python bench/bench_parse_profile.py --parses 300 --top 40 --text my.txt
"""

from __future__ import annotations

import argparse
import signal
import sys
from collections import Counter
from pathlib import Path
from types import FrameType

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from bench.bench_parse import clear_parser_caches  # noqa: E402
from plateflow.parse import parse_protocol  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--text", type=Path, default=REPO / "examples/elisa_kit_manual.txt")
    parser.add_argument("--parses", type=int, default=150)
    parser.add_argument("--top", type=int, default=30)
    args = parser.parse_args()
    text = args.text.read_text(encoding="utf-8")
    parse_protocol(text)  # warm-up: imports, tables, pattern compilation

    leaf: Counter[str] = Counter()
    lines: Counter[str] = Counter()
    inclusive: Counter[str] = Counter()
    samples = [0]

    def sample(_signum: int, frame: FrameType | None) -> None:
        samples[0] += 1
        seen: set[str] = set()
        first = True
        while frame is not None:
            key = f"{Path(frame.f_code.co_filename).name}:{frame.f_code.co_name}"
            if first:
                leaf[key] += 1
                lines[f"{key}:{frame.f_lineno}"] += 1
                first = False
            if key not in seen:  # a recursive function counts once per sample
                inclusive[key] += 1
                seen.add(key)
            frame = frame.f_back

    signal.signal(signal.SIGPROF, sample)
    signal.setitimer(signal.ITIMER_PROF, 0.0003, 0.0003)
    try:
        for _ in range(args.parses):
            clear_parser_caches()
            parse_protocol(text)
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0, 0)
    total = max(samples[0], 1)
    print(f"{samples[0]} samples over {args.parses} parses of {args.text.name}")
    for title, counts in (("self (leaf function)", leaf), ("self (leaf line)", lines),
                          ("inclusive", inclusive)):
        print(f"--- {title}")
        for key, count in counts.most_common(args.top):
            print(f"{100 * count / total:5.1f}% {key}")


if __name__ == "__main__":
    main()
