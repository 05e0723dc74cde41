"""Benchmark: robot exports (plateflow side) and their replays on the robot simulators.

For the Fig. 5 example and a full-plate 96-well ELISA, on each bundled robot, prints the
median time of the plateflow side of an export (compile for the robot, simulate, lower,
render) and of the replay on the robot's own simulator (opentrons.simulate, PyLabRobot
with tracking) including the ledger rebuild and comparison, the script size, the robot
simulator's event count, and whether the ledgers agree.  The Opentrons import (seconds,
once per process) is timed separately.  Medians swing with other load on a shared
machine; CPU time (this process) is printed beside wall time.

    python bench/bench_export.py            # 5 repeats
    python bench/bench_export.py --quick    # 1 repeat (a smoke run)
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OT_API_CONFIG_DIR", tempfile.mkdtemp(prefix="plateflow-ot-"))

from bench_cases import full_plate_elisa  # noqa: E402

from plateflow.export import EXPORT_PLATFORMS, build_export  # noqa: E402
from plateflow.export.contract import backend_for  # noqa: E402
from plateflow.export.ledger import compare_ledgers  # noqa: E402
from plateflow.model.layout import PlateLayout  # noqa: E402
from plateflow.model.layout_io import read_layout  # noqa: E402
from plateflow.model.protocol import StructuredProtocol  # noqa: E402

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def cases() -> dict[str, tuple[StructuredProtocol, PlateLayout]]:
    fig5 = StructuredProtocol.model_validate_json(
        (EXAMPLES / "fig5_structured.json").read_text(encoding="utf-8"))
    return {"fig5": (fig5, read_layout(EXAMPLES / "fig5_layout.csv")),
            "elisa96": full_plate_elisa()}


def timed(func, repeats: int) -> tuple[float, float, object]:
    walls, cpus, result = [], [], None
    for _ in range(repeats):
        wall, cpu = time.perf_counter(), time.process_time()
        result = func()
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return statistics.median(walls), statistics.median(cpus), result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one repeat")
    args = parser.parse_args()
    repeats = 1 if args.quick else 5
    # Each replay starts a fenced child process (plateflow.export.sandbox) that imports the
    # robot software itself, so the replay times include that start-up (seconds).
    print(f"{'case':8} {'platform':19} {'export ms':>10} {'(cpu)':>7} {'replay s':>9} "
          f"{'(cpu)':>7} {'lines':>6} {'events':>7}  ledgers")
    for name, (protocol, layout) in cases().items():
        for platform_id in EXPORT_PLATFORMS:
            e_wall, e_cpu, result = timed(
                lambda p=protocol, lay=layout, pid=platform_id: build_export(p, lay, pid),
                repeats)
            backend = backend_for(result.backend)

            def replay(result=result, backend=backend):
                run = backend.replay(result.script, result.plan)
                run.differences = compare_ledgers(result.plan.simulation.wells, run.ledger)
                return run

            r_wall, r_cpu, run = timed(replay, max(1, repeats // 2))
            verdict = "agree" if run.agrees else f"DISAGREE ({len(run.differences)})"
            print(f"{name:8} {platform_id:19} {e_wall * 1000:10.1f} {e_cpu * 1000:7.1f} "
                  f"{r_wall:9.2f} {r_cpu:7.2f} {result.script.count(chr(10)):6d} "
                  f"{run.log_lines:7d}  {verdict} on {len(run.ledger)} wells")
    return 0


if __name__ == "__main__":
    sys.exit(main())
