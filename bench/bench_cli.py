"""Benchmark: start-up of the ``plateflow`` command, against ``python -c pass`` in the same run.

Each round runs, in a fresh interpreter: ``python -c pass`` (the floor any Python command
pays), ``plateflow --help``, ``plateflow parse`` of the bundled kit-manual example (the
offline parser's start-up: its imports, models and patterns) and ``plateflow translate`` of
it with its layout (offline parser and validator, a throw-away run store and output folder).
Rounds interleave them so that load on a shared machine hits them alike; the figures
are medians of wall-clock seconds, with the same figure minus the ``python -c pass`` floor,
and the median CPU seconds (user + system) of the child process, which swings far less
than wall time when other work shares the CPUs (wall time then includes waiting for a CPU).

Targets (issue 15): ``--help`` <= 0.15 s, ``parse`` and ``translate`` <= 0.3 s.

Bytecode: an installed plateflow has its ``.pyc`` files, so the children may write and
read them, in a throw-away cache folder (``PYTHONPYCACHEPREFIX``) even where the shell
sets ``PYTHONDONTWRITEBYTECODE``; ``--no-bytecode`` times compiling every module from
source in every run instead (the figure such a shell gives).

    python bench/bench_cli.py             # 15 rounds
    python bench/bench_cli.py --rounds 5
    python bench/bench_cli.py --baseline /tmp/pf-base   # also time another checkout's code
                                                         # (e.g. git archive of main), paired
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
EXAMPLE = REPO / "examples" / "elisa_kit_manual.txt"
LAYOUT = REPO / "examples" / "elisa_kit_manual_layout.csv"
CLI = "from plateflow.cli.main import app; app()"


def _child_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(args: list[str], env: dict[str, str]) -> tuple[float, float]:
    """(wall seconds, CPU seconds) of one run of ``args``, in the checkout ``env`` names
    (``python -c`` puts the working folder first on the import path)."""
    cpu = _child_cpu()
    started = time.perf_counter()
    done = subprocess.run(args, cwd=env["PYTHONPATH"], env=env, capture_output=True,
                          text=True)
    elapsed = time.perf_counter() - started
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(args[:4])} ... failed ({done.returncode}):\n"
                         f"{done.stdout}{done.stderr}")
    return elapsed, _child_cpu() - cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--no-bytecode", action="store_true",
                        help="compile from source in every run (no .pyc cache)")
    parser.add_argument("--baseline", type=Path, default=None,
                        help="a checkout whose plateflow is timed the same way, round by round")
    options = parser.parse_args()
    rounds = options.rounds
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "PLATEFLOW_HOME": tmp, "PYTHONPATH": str(REPO)}
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        if options.no_bytecode:
            env["PYTHONDONTWRITEBYTECODE"] = "1"
        else:
            env["PYTHONPYCACHEPREFIX"] = str(Path(tmp) / "pycache")
        commands = {
            "python -c pass": [sys.executable, "-c", "pass"],
            "plateflow --help": [sys.executable, "-c", CLI, "--help"],
            "plateflow parse": [sys.executable, "-c", CLI, "parse", str(EXAMPLE)],
            "plateflow translate": [sys.executable, "-c", CLI, "translate", str(EXAMPLE),
                                    "-l", str(LAYOUT), "-o", str(Path(tmp) / "out"), "-q",
                                    "--store", str(Path(tmp) / "runs.sqlite")],
        }
        envs = {name: env for name in commands}
        if options.baseline is not None:
            # a home of its own (its pattern and table caches, its store), as an install of
            # that checkout has: with one home the two checkouts' patterns overfill the
            # shared pattern cache and each run compiles what the other pushed out
            base_home = Path(tmp) / "baseline-home"
            base_home.mkdir()
            base_env = {**env, "PYTHONPATH": str(options.baseline.resolve()),
                        "PLATEFLOW_HOME": str(base_home)}
            for name in [n for n in commands if n.startswith("plateflow")]:
                commands[f"{name} (baseline)"] = [
                    str(base_home / "runs.sqlite") if arg == str(Path(tmp) / "runs.sqlite")
                    else str(base_home / "out") if arg == str(Path(tmp) / "out") else arg
                    for arg in commands[name]]
                envs[f"{name} (baseline)"] = base_env
        for name, args in commands.items():  # warm the bytecode caches once
            timed(args, envs[name])
        times: dict[str, list[float]] = {name: [] for name in commands}
        cpus: dict[str, list[float]] = {name: [] for name in commands}
        for _ in range(rounds):
            for name, args in commands.items():
                wall, cpu = timed(args, envs[name])
                times[name].append(wall)
                cpus[name].append(cpu)
    floor = statistics.median(times["python -c pass"])
    cpu_floor = statistics.median(cpus["python -c pass"])
    targets = {"plateflow --help": 0.15, "plateflow parse": 0.30, "plateflow translate": 0.30}
    print(f"{rounds} rounds, medians (s); python {sys.version.split()[0]}, "
          f"{os.cpu_count()} CPUs, load {os.getloadavg()[0]:.2f}, "
          f"{'no bytecode cache' if options.no_bytecode else 'bytecode cached'}")
    print(f"{'command':<33}{'wall':>8}{'- floor':>9}{'best':>8}{'cpu':>8}{'- floor':>9}"
          f"{'target':>8}")
    for name, values in times.items():
        median = statistics.median(values)
        cpu = statistics.median(cpus[name])
        target = targets.get(name)
        print(f"{name:<33}{median:>8.3f}{median - floor:>9.3f}{min(values):>8.3f}"
              f"{cpu:>8.3f}{cpu - cpu_floor:>9.3f}"
              f"{'' if target is None else f'{target:.2f}':>8}")


if __name__ == "__main__":
    main()
