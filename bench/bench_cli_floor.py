"""Benchmark: where a ``plateflow translate`` process spends its CPU, layer by layer.

Each row is a fresh interpreter that goes one layer further than the row above it, so the
difference between two rows is what that layer adds to a CLI run (issue 15's floor table):

* ``python -c pass``: the interpreter alone;
* ``pydantic + one model``: ``import pydantic``, one model class built and validated once,
  as the CLI imports it (no plugin scan, the code cache installed);
* ``+ typer (cli.main)``: ``plateflow.cli.main`` imported too (typer, its click);
* ``+ parse``: the kit-manual example parsed by the offline parser;
* ``+ pipeline``: :func:`plateflow.loop.translate` of it with its layout (parse, compile,
  simulate, validate), no store;
* ``+ outputs``: :func:`plateflow.loop.outputs.write_outputs` of that run;
* ``+ store``: the same run translated into a fresh SQLite run store (the loop saves it);
* ``plateflow translate``: the command itself, as :mod:`bench_cli` runs it.

The layers after ``typer`` run as the command runs its work: with the cyclic collector off
(the CLI pauses it for start-up and for the run) and ``re`` compiling through the pattern
cache (as a loaded command does).  Rounds interleave the rows (and, with
``--baseline``, another checkout's rows) so load on a shared machine hits them alike; the
figures are medians of the children's CPU seconds (user + system).

    python bench/bench_cli_floor.py --rounds 5
    python bench/bench_cli_floor.py --rounds 5 --baseline /tmp/pf-base
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
EXAMPLE = REPO / "examples" / "elisa_kit_manual.txt"
LAYOUT = REPO / "examples" / "elisa_kit_manual_layout.csv"

_MODEL = "import pydantic\nclass Model(pydantic.BaseModel):\n    x: int\nModel(x=1)\n"
_PYDANTIC = ("import os; os.environ.setdefault('PYDANTIC_DISABLE_PLUGINS', '__all__')\n"
             "from plateflow import code_cache; code_cache.install()\n" + _MODEL)
"""pydantic as the CLI imports it: no plugin scan, dataclass and annotation code cached."""
_CLI = ("import gc, plateflow.cli.main; gc.disable()\n"
        "from plateflow import regex_cache\n"
        "getattr(regex_cache, 'install', lambda: None)()\n")
"""The CLI as a command finds it: typer imported, the collector off, ``re`` compiling through
the pattern cache (as :func:`plateflow.cli.main._load` sets up; a baseline from before
``regex_cache.install`` has none)."""
_TEXT = f"text = open({str(EXAMPLE)!r}, encoding='utf-8').read()\n"
_RUN = (_CLI + _TEXT
        + "from plateflow.loop import translate\n"
        + "from plateflow.model.layout_io import read_layout\n"
        + "from plateflow.model.platform import load_platform\n"
        + f"layout = read_layout({str(LAYOUT)!r})\n"
        + "robot = load_platform('bioforge')\n")
STAGES: dict[str, str] = {
    "python -c pass": "pass",
    "pydantic + one model": _PYDANTIC,
    "+ typer (cli.main)": _CLI + _MODEL,
    "+ parse": _CLI + _TEXT + "from plateflow.parse import parse_protocol\n"
                              "parse_protocol(text)\n",
    "+ pipeline": _RUN + "record = translate(text, layout, robot, store=None)\n",
    "+ outputs": _RUN + "record = translate(text, layout, robot, store=None)\n"
                        "from plateflow.loop.outputs import write_outputs\n"
                        "write_outputs(record, OUT / 'out')\n",
    "+ store": _RUN + "from plateflow.store import RunStore\n"
                      "record = translate(text, layout, robot, "
                      "store=RunStore(OUT / 'runs.sqlite'))\n"
                      "from plateflow.loop.outputs import write_outputs\n"
                      "write_outputs(record, OUT / 'out')\n",
    "plateflow translate": "",  # the command line itself (below)
}


def _child_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _run(args: list[str], env: dict[str, str]) -> float:
    """CPU seconds of one run of ``args`` (a failure stops the bench with its output)."""
    before = _child_cpu()
    done = subprocess.run(args, cwd=env["PYTHONPATH"], env=env, capture_output=True,
                          text=True)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(args[:3])} ... failed ({done.returncode}):\n"
                         f"{done.stdout}{done.stderr}")
    return _child_cpu() - before


def _commands(home: Path) -> dict[str, list[str]]:
    """Each row's command line; ``home`` is the checkout's own scratch folder (its store,
    outputs), cleared between runs by the snippets' fresh paths."""
    out = home / "work"
    prelude = (f"import shutil; from pathlib import Path; OUT = Path({str(out)!r}); "
               "shutil.rmtree(OUT, ignore_errors=True); OUT.mkdir()\n")
    commands = {name: [sys.executable, "-c", prelude + code if code != "pass" else code]
                for name, code in STAGES.items() if code}
    commands["plateflow translate"] = [
        sys.executable, "-c",
        prelude + "from plateflow.cli.main import app; app()",
        "translate", str(EXAMPLE), "-l", str(LAYOUT), "-o", str(out / "out"), "-q",
        "--store", str(out / "runs.sqlite")]
    return commands


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--baseline", type=Path, default=None,
                        help="a checkout timed the same way, round by round")
    options = parser.parse_args()
    checkouts = {"this": REPO}
    if options.baseline is not None:
        checkouts["baseline"] = options.baseline.resolve()
    with tempfile.TemporaryDirectory() as tmp:
        runs: dict[tuple[str, str], tuple[list[str], dict[str, str]]] = {}
        for label, root in checkouts.items():
            home = Path(tmp) / label  # a home of its own: its caches, as an install has
            home.mkdir()
            env = {**os.environ, "PLATEFLOW_HOME": str(home), "PYTHONPATH": str(root),
                   "PYTHONPYCACHEPREFIX": str(home / "pycache")}
            env.pop("PYTHONDONTWRITEBYTECODE", None)
            for name, args in _commands(home).items():
                runs[name, label] = (args, env)
        for args, env in runs.values():  # warm the bytecode and the caches once
            _run(args, env)
        cpus: dict[tuple[str, str], list[float]] = {key: [] for key in runs}
        for _ in range(options.rounds):
            for key, (args, env) in runs.items():
                cpus[key].append(_run(args, env))
    print(f"{options.rounds} rounds, CPU medians (s); python {sys.version.split()[0]}, "
          f"{os.cpu_count()} CPUs, load {os.getloadavg()[0]:.2f}")
    print(f"{'layer':<24}" + "".join(f"{label:>10}{'+ layer':>9}" for label in checkouts))
    for name in STAGES:
        cells = []
        for label in checkouts:
            median = statistics.median(cpus[name, label])
            names = list(STAGES)
            previous = names[names.index(name) - 1] if name != names[0] else None
            step = median - statistics.median(cpus[previous, label]) if previous else median
            cells.append(f"{median:>10.3f}{step:>9.3f}")
        print(f"{name:<24}" + "".join(cells))


if __name__ == "__main__":
    main()
