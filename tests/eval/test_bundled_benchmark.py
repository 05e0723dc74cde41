"""The bundled benchmark (benchmarks/elisa) is well-formed: FORMAT.md labels, readable layouts."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import pytest

from plateflow.evaluation.cases import FORMAT_PARAMS, format_problems, load_case, load_cases
from plateflow.model.layout import SAMPLE_LIKE_ROLES
from plateflow.model.layout_io import read_layout

BUNDLED = Path(__file__).resolve().parents[2] / "benchmarks" / "elisa"
TEXTS = sorted(BUNDLED.glob("*.txt"))
RESERVOIR_POSITIONS = 15
SAMPLE_WORDS = ("standard", "sample", "calibra", "blank", "control", "specimen", "unknown")


def _sample_like(phrases: list[str]) -> bool:
    # "standard diluent" is a reagent although it names the standards
    return any(w in p for p in phrases for w in SAMPLE_WORDS) and not any(
        w in phrases[0] for w in ("diluent", "buffer"))


def test_at_least_thirty_cases_each_complete():
    assert len(TEXTS) >= 30
    for text in TEXTS:
        assert text.with_suffix(".json").is_file(), text.name
        assert text.with_name(text.stem + "_layout.csv").is_file(), text.name
    # nothing stray: every json and layout belongs to a case
    stems = {t.stem for t in TEXTS}
    for path in BUNDLED.glob("*.json"):
        assert path.stem in stems, path.name
    for path in BUNDLED.glob("*_layout.csv"):
        assert path.name.removesuffix("_layout.csv") in stems, path.name


@pytest.mark.parametrize("text", TEXTS, ids=lambda p: p.stem)
def test_case_matches_format(text: Path):
    data = json.loads(text.with_suffix(".json").read_text(encoding="utf-8"))
    assert format_problems(data) == []
    assert data["id"] == text.stem
    assert data["instrument"], "every bundled case has plate steps"
    assert "plateflow" in data["source"]
    case = load_case(text)
    assert case.layout_path is not None and not case.excluded


@pytest.mark.parametrize("text", TEXTS, ids=lambda p: p.stem)
def test_layout_parses_and_fits_the_reservoir(text: Path):
    layout = read_layout(text.with_name(text.stem + "_layout.csv"))
    assert layout.plate.size in (96, 384)
    assert layout.used_wells()
    liquids = {w.liquid() for w in layout.wells if w.role in SAMPLE_LIKE_ROLES}
    assert len(liquids) <= 12
    steps = json.loads(text.with_suffix(".json").read_text(encoding="utf-8"))["instrument"]
    reagents = {s["reagent"][0] for s in steps
                if s["op"] == "dispense" and not _sample_like(s["reagent"])}
    wash = any(s["op"] == "wash" for s in steps)
    # each sample-like liquid, each reagent and the wash take one reservoir position
    assert len(liquids) + len(reagents) + wash <= RESERVOIR_POSITIONS


def test_set_covers_the_required_variety():
    ops = Counter()
    assays = " ".join(json.loads(t.with_suffix(".json").read_text())["assay"].lower()
                      for t in TEXTS)
    modes = set()
    for text in TEXTS:
        for step in json.loads(text.with_suffix(".json").read_text())["instrument"]:
            ops[step["op"]] += 1
            modes.update(step.get("mode", []))
    assert set(ops) == set(FORMAT_PARAMS), "every FORMAT.md op appears at least once"
    for word in ("competitive", "indirect", "direct", "bradford", "bca", "lowry",
                 "fluorescence", "luminescence", "dispensing", "cytokine", "serial dilution"):
        assert word in assays, word
    assert {"fluorescence", "luminescence"} <= modes
    sizes = Counter(read_layout(t.with_name(t.stem + "_layout.csv")).plate.size for t in TEXTS)
    assert sizes[384] >= 2 and sizes[96] > sizes[384]


def test_load_cases_reads_the_whole_folder():
    cases = load_cases(BUNDLED)
    assert [c.id for c in cases] == sorted(t.stem for t in TEXTS)
    assert all(c.text.strip() for c in cases)


@pytest.mark.parametrize(
    ("step", "fragment"),
    [
        ({"op": "pipette", "volume_ul": 5}, "unknown op"),
        ({"op": "dispense", "volume_ml": 5}, "unknown parameter 'volume_ml'"),
        ({"op": "dispense", "reagent": "sample"}, "list of lowercase phrases"),
        ({"op": "dispense", "reagent": ["Sample"]}, "must be lowercase"),
        ({"op": "incubate", "temperature_c": "room"}, "temperature_c must be"),
        ({"op": "incubate", "duration_s": {"min": 9, "max": 3}}, "above max"),
        ({"op": "incubate", "duration_s": {"min": 1}}, "exactly the keys"),
        ({"op": "read", "reference_nm": []}, "one or more plain numbers"),
        ({"op": "wash", "repeats": True}, "repeats must be"),
        ({"op": "dispense", "wells": []}, "list of well names"),
        ({"op": "remove", "wells": ["A1", "the edge"]}, "list of well names"),
        ({"op": "wash", "wells": "A1"}, "list of well names"),
        ({"op": "incubate", "wells": ["A1"]}, "unknown parameter 'wells'"),
    ],
)
def test_format_checker_rejects_bad_labels(step, fragment):
    problems = format_problems({"id": "x", "instrument": [step]})
    assert any(fragment in p for p in problems), problems


@pytest.mark.parametrize("op", ["dispense", "transfer", "remove", "wash"])
def test_format_checker_accepts_the_wells_of_format_1_1(op):
    """v1.1's ``wells``: names one by one or written ranges, on the four liquid ops."""
    step = {"op": op, "wells": ["A1", "B02", "C3-D6", "h12"]}
    assert format_problems({"id": "x", "instrument": [step]}) == []


def test_format_checker_accepts_the_third_party_dev_labels(shared_dev: Path):
    for path in sorted(shared_dev.glob("*.json")):
        assert format_problems(json.loads(path.read_text(encoding="utf-8"))) == [], path.name


BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"


@pytest.mark.parametrize("folder, count", [("blind16", 38), ("blind17", 24), ("blind19", 24),
                                           ("blind20", 24), ("blind21", 48),
                                           ("blind22", 24), ("blind23", 24), ("blind24", 24)])
def test_the_blind_sets_are_in_the_case_format(folder: str, count: int):
    """benchmarks/blind16 to blind24: every case is in the format and has a layout that
    reads (blind21's set n as its writer wrote it: units, dilutions, named levels)."""
    from plateflow.model.layout_io import read_layout

    cases = sorted((BENCHMARKS / folder).glob("*.json"))
    assert len(cases) == count
    for path in cases:
        assert format_problems(json.loads(path.read_text(encoding="utf-8"))) == [], path.name
        assert path.with_suffix(".txt").is_file(), path.name
        assert read_layout(path.with_name(f"{path.stem}_layout.csv")).wells, path.name
