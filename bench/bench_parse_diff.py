"""Check that a parser change leaves its output unchanged: dump, then diff, structured JSON.

Parses every ``examples/*.txt``, ``benchmarks/elisa/*.txt``, ``benchmarks/blind16/*.txt``,
``benchmarks/blind17/*.txt``, ``benchmarks/blind19/*.txt``, ``benchmarks/blind20/*.txt``,
``benchmarks/blind21/*.txt``, ``benchmarks/blind22/*.txt`` and ``../shared/benchmark/dev/*.txt``
(where present; not the newest blind set, which stays unread until the next stop) and
writes each result's ``model_dump`` (or the refusal's message) as one JSON object keyed by
file.  Run it once with the code before the change and once after,
then compare:

    PYTHONPATH=/path/to/baseline python bench/bench_parse_diff.py dump /tmp/before.json
    PYTHONPATH=$PWD python bench/bench_parse_diff.py dump /tmp/after.json
    python bench/bench_parse_diff.py diff /tmp/before.json /tmp/after.json

``diff`` prints each file whose output differs (with the first differing path) and exits 1
when there is any difference.  This is a speed-work check, not a test: it needs no fixture.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
FOLDERS = (REPO / "examples", REPO / "benchmarks/elisa", REPO / "benchmarks/blind16",
           REPO / "benchmarks/blind17", REPO / "benchmarks/blind19", REPO / "benchmarks/blind20",
           REPO / "benchmarks/blind21", REPO / "benchmarks/blind22",
           REPO.parent / "shared/benchmark/dev")


def texts() -> list[Path]:
    """Every protocol text the check parses, in a stable order."""
    return [path for folder in FOLDERS if folder.is_dir() for path in sorted(folder.glob("*.txt"))]


def dump(out: Path) -> None:
    """Parse each text with the importable ``plateflow`` and write the results to ``out``."""
    from plateflow.errors import InputError
    from plateflow.parse import parse_protocol

    results: dict[str, object] = {}
    for path in texts():
        text = path.read_text(encoding="utf-8")
        try:
            results[f"{path.parent.name}/{path.name}"] = parse_protocol(text).model_dump(
                mode="json")
        except InputError as error:
            results[f"{path.parent.name}/{path.name}"] = {"refused": str(error)}
    out.write_text(json.dumps(results, indent=1, sort_keys=True, ensure_ascii=False),
                   encoding="utf-8")
    print(f"{len(results)} texts parsed -> {out}")


def first_difference(a: object, b: object, where: str = "") -> str | None:
    """The path of the first place where ``a`` and ``b`` differ, or None."""
    if type(a) is not type(b):
        return where or "/"
    if isinstance(a, dict):
        for key in sorted(set(a) | set(b)):
            if key not in a or key not in b:
                return f"{where}/{key}"
            found = first_difference(a[key], b[key], f"{where}/{key}")
            if found:
                return found
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{where} (length {len(a)} vs {len(b)})"
        for index, (x, y) in enumerate(zip(a, b, strict=True)):
            found = first_difference(x, y, f"{where}[{index}]")
            if found:
                return found
        return None
    return None if a == b else where or "/"


def diff(before: Path, after: Path) -> int:
    """Print the texts whose output differs; 0 when none does."""
    old = json.loads(before.read_text(encoding="utf-8"))
    new = json.loads(after.read_text(encoding="utf-8"))
    differing = 0
    for name in sorted(set(old) | set(new)):
        if name not in old or name not in new:
            print(f"{name}: only in {'after' if name in new else 'before'}")
            differing += 1
            continue
        where = first_difference(old[name], new[name])
        if where:
            print(f"{name}: differs at {where}")
            differing += 1
    print(f"{len(set(old) | set(new))} texts compared, {differing} differ")
    return 1 if differing else 0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    commands.add_parser("dump").add_argument("out", type=Path)
    compare = commands.add_parser("diff")
    compare.add_argument("before", type=Path)
    compare.add_argument("after", type=Path)
    args = parser.parse_args()
    if args.command == "dump":
        dump(args.out)
    else:
        sys.exit(diff(args.before, args.after))


if __name__ == "__main__":
    main()
