"""Benchmark: what each execution plan asks of the robot and of the user.

For every bundled example (``examples/*.txt`` with a ``_layout.csv``, the Fig. 5
structured example), the full-plate 96-well ELISA of ``bench_export.py`` and a full-plate
MTT run on seeded cells (``cells96``: medium out and reagent in, twice), on each
platform (the three robot exports and the bioforge reference robot), prints:

* ``cmds``: commands in the compiled sequence;
* ``run``: the simulator's estimated run time (pipetting, moves, incubations);
* ``pipetting``: the part of it spent on liquid-handler commands (no incubation waits);
* ``dry``: the longest time any well that held liquid stands empty before its next
  addition (during a wash, and between the last wash and the next reagent), of the
  layout's used wells (not the free wells a wash takes with their columns), computed
  here from the simulator's per-well ledger and the run clock's command times
  (``plateflow.simulate.clock``: fixed durations plus each volume at the script's flow
  rates), independently of the simulator's own dry-well bookkeeping;
* ``tips``: tips used;
* ``pauses``: user interventions (pauses of the lowered robot script and the plate moves
  it leaves to the user, for which the script stops too; PAUSE commands on the reference
  robot).

    python bench/bench_plans.py               # all cases
    python bench/bench_plans.py -k elisa96    # cases whose name contains elisa96
    python bench/bench_plans.py -k elisa96 -i # and under each row, what each pause asks
    python bench/bench_plans.py -p ot2        # the OT-2 only

Figures are deterministic (no timing of this process): run it on main for the
"before" table and on a branch for the "after" table.
"""

from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path

os.environ.setdefault("OT_API_CONFIG_DIR", tempfile.mkdtemp(prefix="plateflow-ot-"))

from bench_cases import full_plate_cells, full_plate_elisa  # noqa: E402

from plateflow.compile import compile_protocol  # noqa: E402
from plateflow.errors import PlateflowError  # noqa: E402
from plateflow.export.actions import MovePlate, Pause  # noqa: E402
from plateflow.export.lowering import lower  # noqa: E402
from plateflow.export.plan import prepare  # noqa: E402
from plateflow.model.commands import CommandSequence  # noqa: E402
from plateflow.model.layout import PlateLayout  # noqa: E402
from plateflow.model.layout_io import read_layout  # noqa: E402
from plateflow.model.platform import Platform, load_platform  # noqa: E402
from plateflow.model.protocol import StructuredProtocol  # noqa: E402
from plateflow.simulate import SimulationResult, simulate  # noqa: E402
from plateflow.simulate.clock import command_times as clock_times  # noqa: E402
from plateflow.simulate.summary import format_duration  # noqa: E402

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
PLATFORMS = ("opentrons-ot2", "opentrons-flex", "pylabrobot-starlet", "bioforge")
LIQUID_OPS = {"ASPIRATE", "DISPENSE", "MIX", "INSTALL", "EJECT", "SELECT_4_CHANNEL",
              "SELECT_1_CHANNEL", "SELECT_HEAD"}


def cases() -> dict[str, tuple[StructuredProtocol, PlateLayout]]:
    """Every bundled example plus the full-plate ELISA."""
    from plateflow.parse import parse_protocol

    found = {"fig5": (StructuredProtocol.model_validate_json(
        (EXAMPLES / "fig5_structured.json").read_text(encoding="utf-8")),
        read_layout(EXAMPLES / "fig5_layout.csv"))}
    for text in sorted(EXAMPLES.glob("*.txt")):
        layout = EXAMPLES / f"{text.stem}_layout.csv"
        if layout.exists():
            found[text.stem] = (parse_protocol(text.read_text(encoding="utf-8")),
                                read_layout(layout))
    found["elisa96"] = full_plate_elisa()
    found["cells96"] = full_plate_cells()
    return found


def command_times(sequence: CommandSequence, platform: Platform) -> list[float]:
    """The run clock after each command (plateflow.simulate.clock, as the simulator)."""
    return [end for _, end in clock_times(sequence, platform)]


def longest_dry(result: SimulationResult, times: list[float], wells: list[str]
                ) -> tuple[float, str]:
    """Longest empty interval of a well between an emptying and the next addition.

    Only the layout's used ``wells`` count (all wells when empty): a free well a wash
    takes with its column holds no assay."""
    worst, where = 0.0, ""
    for name, ledger in result.wells.items():
        if wells and name not in wells:
            continue
        volume, since = 0.0, None
        for entry in ledger.entries:
            at = times[entry.index] if entry.index >= 0 else 0.0
            if entry.kind == "add":
                if since is not None and at - since > worst:
                    worst, where = at - since, name
                since = None
                volume += entry.volume_ul
            else:
                volume -= entry.volume_ul
                if volume <= 1e-6:
                    volume, since = 0.0, at
    return worst, where


def measure(protocol: StructuredProtocol, layout: PlateLayout, platform_id: str) -> dict:
    """The figures for one case on one platform (or the reason it cannot run)."""
    if platform_id == "bioforge":
        platform = load_platform(platform_id)
        sequence = compile_protocol(protocol, layout, platform)
        result = simulate(sequence, platform)
        pauses = sum(1 for c in sequence.commands if c.op == "PAUSE")
        asks = [f"pause: {c.message}" for c in sequence.commands  # type: ignore[attr-defined]
                if c.op == "PAUSE"]
    else:
        plan = prepare(protocol, layout, platform_id)
        platform, sequence, result = plan.platform, plan.sequence, plan.simulation
        lowered, _ = lower(plan)
        pauses = len(lowered.pauses) + len(lowered.hand_moves)  # a move by hand stops it too
        asks = [f"pause: {a.message}" if isinstance(a, Pause) else f"move by hand: {a.message}"
                for a in lowered.actions
                if isinstance(a, Pause) or (isinstance(a, MovePlate) and not a.gripper)]
    if not result.ok:
        raise PlateflowError(result.rejection.message() if result.rejection else "rejected")
    spans = clock_times(sequence, platform)
    times = [end for _, end in spans]
    pipetting = sum(end - start for (start, end), c in zip(spans, sequence.commands, strict=True)
                    if c.op in LIQUID_OPS)
    dry, well = longest_dry(result, times, sequence.wells)
    return {"cmds": len(sequence.commands), "run": result.estimated_time_s,
            "pipetting": pipetting, "dry": dry, "dry_well": well,
            "tips": sum(result.bill_of_materials.tips.values()), "pauses": pauses,
            "asks": asks}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-k", default="", help="only cases whose name contains this")
    parser.add_argument("-p", "--platform", default="",
                        help="only platforms whose id contains this (e.g. ot2)")
    parser.add_argument("-i", "--interventions", action="store_true",
                        help="list what each user intervention asks, under its row")
    args = parser.parse_args()
    header = (f"{'case':<22}{'platform':<20}{'cmds':>7}{'run':>17}{'pipetting':>17}"
              f"{'dry':>16}{'tips':>6}{'pauses':>7}")
    print(header)
    print("-" * len(header))
    for name, (protocol, layout) in cases().items():
        if args.k not in name:
            continue
        for platform_id in PLATFORMS:
            if args.platform not in platform_id:
                continue
            try:
                row = measure(protocol, layout, platform_id)
            except PlateflowError as exc:
                print(f"{name:<22}{platform_id:<20}  cannot run: {str(exc)[:90]}")
                continue
            dry = f"{format_duration(row['dry'])} {row['dry_well']}".strip()
            print(f"{name:<22}{platform_id:<20}{row['cmds']:>7}"
                  f"{format_duration(row['run']):>17}{format_duration(row['pipetting']):>17}"
                  f"{dry:>16}{row['tips']:>6}{row['pauses']:>7}")
            if args.interventions:
                for ask in row["asks"]:
                    print(f"    - {ask}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
