"""Check that a speed change leaves ``translate``'s outputs unchanged: write, then ``diff -r``.

Translates every ``examples/*.txt``, ``benchmarks/elisa/*.txt``, ``benchmarks/blind16/*.txt``
and ``benchmarks/blind17/*.txt`` (each with its ``_layout.csv`` where one exists), and the
full-plate ELISA of ``bench_translate`` at 96, 384 and 1536 wells, with the offline parser and
validator, and writes for each the output files of :func:`plateflow.loop.outputs.write_outputs`
plus ``record.json`` (the whole run record as the store reads it back, so the simulation,
findings and notes are compared too).  The run id, the timestamps and the latencies (the only
parts that change from run to run) are fixed first.  Run it with the baseline and with the
change, then compare:

    PYTHONPATH=/tmp/base python bench/bench_translate_diff.py /tmp/before
    PYTHONPATH=$PWD python bench/bench_translate_diff.py /tmp/after
    diff -r /tmp/before /tmp/after

This is a speed-work check, not a test: it needs no fixture.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
FOLDERS = (REPO / "examples", REPO / "benchmarks/elisa", REPO / "benchmarks/blind16",
           REPO / "benchmarks/blind17")
PLATES = {96: None, 384: (25, 25, 80), 1536: None}  # None: bench_translate's volumes


def _fixed(record) -> None:  # noqa: ANN001 - a RunRecord
    """The parts of a record that change from run to run, set to constants."""
    record.id, record.created_at, record.finished_at = "RUN", "T0", "T1"
    for attempt in record.attempts:
        attempt.started_at = "T"
        for name in ("parse_s", "compile_s", "simulate_s", "validate_s"):
            setattr(attempt.latency, name, 0.0)


def _write(record, out: Path) -> None:  # noqa: ANN001 - a RunRecord
    from plateflow.loop.outputs import write_outputs
    from plateflow.store import RunStore

    _fixed(record)
    write_outputs(record, out)
    with tempfile.TemporaryDirectory() as tmp:
        store = RunStore(Path(tmp) / "runs.sqlite")
        store.save_run(record)
        for attempt in record.attempts:
            store.save_attempt(record.id, attempt)
        back = store.get_run(record.id)
    (out / "record.json").write_text(back.model_dump_json(indent=1) + "\n", encoding="utf-8")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    out = parser.parse_args().out
    sys.path.insert(0, str(REPO / "bench"))
    from bench_translate import PROTOCOL, VOLUMES, full_layout

    from plateflow.errors import InputError
    from plateflow.loop import translate
    from plateflow.model.layout_io import read_layout

    count = 0
    for folder in FOLDERS:
        for path in sorted(folder.glob("*.txt")) if folder.is_dir() else []:
            layout_path = path.with_name(path.stem + "_layout.csv")
            layout = read_layout(layout_path) if layout_path.exists() else None
            try:
                record = translate(path.read_text(encoding="utf-8"), layout, "bioforge",
                                   protocol_name=path.name)
            except InputError as error:
                target = out / folder.name / path.stem
                target.mkdir(parents=True, exist_ok=True)
                (target / "refused.txt").write_text(str(error) + "\n", encoding="utf-8")
                continue
            _write(record, out / folder.name / path.stem)
            count += 1
    for size, volumes in PLATES.items():
        sample, reagent, wash = volumes or VOLUMES[size]
        text = PROTOCOL.format(sample=sample, reagent=reagent, wash=wash)
        for samples in ("manual", "robot"):
            record = translate(text, full_layout(size), "bioforge", samples=samples)
            _write(record, out / "plates" / f"{size}-{samples}")
            count += 1
    print(f"{count} runs written -> {out}")


if __name__ == "__main__":
    main()
