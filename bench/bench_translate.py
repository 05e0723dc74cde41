"""Benchmark: in-process ``translate`` of a full-plate ELISA, its output files and its store row.

For a 96-well and a 1536-well plate (every well used: a blank, seven calibrant levels and
four samples), times, as medians of CPU and wall seconds:

* ``pipeline``: :func:`plateflow.loop.translate` (parse, compile, simulate, validate),
  offline parser and validator, no store;
* ``outputs``: :func:`plateflow.loop.outputs.write_outputs` of that run;
* ``store``: :meth:`plateflow.store.RunStore.save_run` of that run into a fresh SQLite file,
  and the bytes the run adds to it (the row size; issue 15 wants a compressed copy, not a
  row that grows with every command);
* ``read back``: :meth:`plateflow.store.RunStore.get_run` of that stored run (what the web
  review, ``plateflow runs show`` and ``export --run`` pay; not part of "all in").

Targets (issue 15): pipeline <= 20 ms at 96 wells; pipeline + outputs + store <= 200 ms at
1536 wells.  CPU time (this process only) is the steadier figure on a shared machine.

    python bench/bench_translate.py            # 15 repeats at 96 wells, 5 at 1536
    python bench/bench_translate.py --quick    # 3 and 1
    python bench/bench_translate.py --baseline /tmp/pf-base --rounds 3
        # this checkout and another (e.g. git archive of main), each in its own child
        # process, alternating round by round; the table gives each figure's best round
        # (a shared machine's load shifts medians between rounds far more than the code)
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from plateflow.loop import translate
from plateflow.loop.outputs import write_outputs
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.store import RunStore

# Plate size -> (sample µL, reagent µL, wash µL)
VOLUMES = {96: (100, 100, 300), 1536: (4, 4, 10)}

PROTOCOL = """\
Full-plate sandwich ELISA (benchmark text written for plateflow)

Add {sample} µL of each standard, blank and sample to the wells.
Cover the plate and incubate for 2 hours at room temperature.
Aspirate and wash the wells 4 times with {wash} µL of Wash Buffer.
Add {reagent} µL of Detection Antibody to each well.
Incubate for 1 hour at room temperature.
Aspirate and wash 4 times with {wash} µL of Wash Buffer.
Add {reagent} µL of Streptavidin-HRP to each well and incubate for 30 minutes.
Wash 4 times with {wash} µL of Wash Buffer.
Add {reagent} µL of TMB Substrate to each well. Incubate for 15 minutes in the dark.
Add {reagent} µL of Stop Solution to each well.
Read the absorbance at 450 nm within 60 minutes.
"""


def full_layout(size: int) -> PlateLayout:
    """Every well used: blank + 7 calibrant levels down columns 1-2, 4 samples elsewhere."""
    plate = PlateFormat(size=size)  # type: ignore[arg-type]
    wells = []
    for r, row in enumerate(plate.row_names()):
        for c in range(1, plate.columns + 1):
            well = f"{row}{c}"
            if c <= 2:
                level = r % 8
                wells.append(WellAssignment(well=well, role=WellRole.BLANK) if level == 0 else
                             WellAssignment(well=well, role=WellRole.CALIBRANT, level=level,
                                            concentration=1000 / 2 ** (level - 1)))
            else:
                wells.append(WellAssignment(well=well, role=WellRole.SAMPLE,
                                            sample=f"S{1 + r * 4 // plate.rows}"))
    return PlateLayout(plate=plate, wells=wells, name=f"bench {size}")


def measure(func: Callable[[], object], repeats: int) -> tuple[float, float, object]:
    """(median CPU s, median wall s, last result) of ``repeats`` calls."""
    cpu, wall, result = [], [], None
    for _ in range(repeats):
        c0, w0 = time.process_time(), time.perf_counter()
        result = func()
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    return statistics.median(cpu), statistics.median(wall), result


def bench_size(size: int, robot, repeats: int) -> str:
    """One table row for a full ``size``-well plate."""
    return _row(size, measure_size(size, robot, repeats))


def measure_size(size: int, robot, repeats: int) -> dict[str, float]:
    """The figures of one table row (seconds, bytes) for a full ``size``-well plate."""
    sample, reagent, wash = VOLUMES[size]
    text = PROTOCOL.format(sample=sample, reagent=reagent, wash=wash)
    layout = full_layout(size)

    def run():
        return translate(text, layout, robot, store=None, attempts=1, samples="manual")

    run()  # warm the caches (platform, regexes, well names) once
    p_cpu, p_wall, record = measure(run, repeats)
    if not record.passed:  # type: ignore[union-attr]
        raise SystemExit(f"{size}-well run did not pass: {record.error}")  # type: ignore
    sizes: list[int] = []
    with tempfile.TemporaryDirectory() as tmp:
        o_cpu, o_wall, _ = measure(lambda: write_outputs(record, Path(tmp) / "out"), repeats)
        count = iter(range(repeats))

        def save() -> None:
            # What the loop does with a store: the run, then each attempt.
            path = Path(tmp) / f"runs{next(count)}.sqlite"
            store = RunStore(path)
            before = _db_bytes(path)
            store.save_run(record)
            for attempt in record.attempts:  # type: ignore[union-attr]
                store.save_attempt(record.id, attempt)  # type: ignore[union-attr]
            sizes.append(_db_bytes(path) - before)

        s_cpu, s_wall, _ = measure(save, repeats)
        # What every reader (web review, runs show, export --run) pays: the run back.
        saved = RunStore(Path(tmp) / "runs0.sqlite")
        r_cpu, r_wall, _ = measure(lambda: saved.get_run(record.id), repeats)  # type: ignore
    commands = len(record.final.sequence.commands)  # type: ignore[union-attr]
    return {"commands": commands, "p_cpu": p_cpu, "p_wall": p_wall, "o_cpu": o_cpu,
            "o_wall": o_wall, "s_cpu": s_cpu, "s_wall": s_wall,
            "row_bytes": statistics.median(sizes), "r_cpu": r_cpu, "r_wall": r_wall}


def _row(size: int, f: dict[str, float]) -> str:
    cpu = f["p_cpu"] + f["o_cpu"] + f["s_cpu"]
    wall = f["p_wall"] + f["o_wall"] + f["s_wall"]
    return (f"{size:>6} {f['commands']:>9.0f} {_pair(f['p_cpu'], f['p_wall'])} "
            f"{_pair(f['o_cpu'], f['o_wall'])} {_pair(f['s_cpu'], f['s_wall'])} "
            f"{_pair(cpu, wall)} {f['row_bytes'] / 1024:>8.0f} kB "
            f"{_pair(f.get('r_cpu', 0.0), f.get('r_wall', 0.0))}")


_HEADER = (f"{'plate':>6} {'commands':>9} {'pipeline':>15} {'outputs':>15} {'store':>15} "
           f"{'all in':>15} {'store row':>10} {'read back':>15}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--baseline", type=Path, default=None,
                        help="another checkout, timed in alternating child processes")
    parser.add_argument("--rounds", type=int, default=3, help="rounds with --baseline")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    options = parser.parse_args()
    quick = options.quick
    if options.baseline is not None:
        _paired(options.baseline, options.rounds, quick)
        return
    robot = load_platform("bioforge")
    rows = {}
    for size in VOLUMES:
        repeats = (3 if size == 96 else 1) if quick else (15 if size == 96 else 5)
        rows[size] = measure_size(size, robot, repeats)
    if options.child:
        print(json.dumps(rows))
        return
    print(f"medians in ms (cpu / wall); {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.2f}")
    print(_HEADER)
    for size, figures in rows.items():
        print(_row(size, figures))


def _paired(baseline: Path, rounds: int, quick: bool) -> None:
    """This checkout and ``baseline`` in child processes, alternating; best of ``rounds``."""
    checkouts = {"this": Path(__file__).resolve().parents[1], "baseline": baseline.resolve()}
    runs: dict[str, list[dict]] = {name: [] for name in checkouts}
    for _ in range(rounds):
        for name, root in checkouts.items():
            done = subprocess.run(
                [sys.executable, str(Path(__file__).resolve()), "--child",
                 *(["--quick"] if quick else [])],
                env={**os.environ, "PYTHONPATH": str(root)}, capture_output=True, text=True)
            if done.returncode != 0:
                raise SystemExit(f"{name} ({root}) failed:\n{done.stdout}{done.stderr}")
            runs[name].append(json.loads(done.stdout.splitlines()[-1]))
    print(f"best of {rounds} rounds of medians, ms (cpu / wall); {os.cpu_count()} CPUs, "
          f"load {os.getloadavg()[0]:.2f}")
    for name, root in checkouts.items():
        print(f"{name}: {root}")
        print(_HEADER)
        for size in VOLUMES:
            rows = [run[str(size)] for run in runs[name]]
            print(_row(size, {key: min(row[key] for row in rows) for key in rows[0]}))


def _db_bytes(path: Path) -> int:
    return sum(p.stat().st_size for p in path.parent.glob(path.name + "*"))


def _pair(cpu: float, wall: float) -> str:
    return f"{cpu * 1000:>7.1f}/{wall * 1000:<7.1f}"


if __name__ == "__main__":
    main()
