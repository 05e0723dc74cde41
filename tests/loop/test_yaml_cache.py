"""The YAML tables' JSON cache (issue 15) gives the data PyYAML gives, or is not used.

Each test has its own ``$PLATEFLOW_HOME`` (where the cache file lives) and a fresh
in-process cache, so a "second process" is simulated by writing the file and forgetting
what was read.
"""

from __future__ import annotations

import datetime
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from plateflow import yamlio

REPO = Path(__file__).resolve().parents[2]
TABLES = sorted(p.relative_to(REPO) for p in (REPO / "plateflow").rglob("*.yaml"))


@pytest.fixture
def home(tmp_path, monkeypatch):
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path))
    monkeypatch.delenv("PLATEFLOW_YAML_CACHE", raising=False)
    monkeypatch.setattr(yamlio, "_cache", None)
    monkeypatch.setattr(yamlio, "_learned", {})
    return tmp_path


def _next_process() -> None:
    """Write the cache as a process does at exit, then forget it as a new process would."""
    yamlio._write()
    yamlio._cache = None


def _python_loader(text: str):
    return yaml.load(text, Loader=yamlio.PYTHON_LOADER)  # noqa: S506 - the safe loader


def test_every_bundled_table_reads_back_from_the_cache_as_pyyaml_reads_it(home):
    texts = [(REPO / p).read_text("utf-8") for p in TABLES]
    first = [yamlio.safe_load(t) for t in texts]
    _next_process()
    cached = json.loads((home / yamlio.CACHE_NAME).read_text("utf-8"))
    assert len(cached) >= len(TABLES) // 2  # most tables are plain JSON data
    second = [yamlio.safe_load(t) for t in texts]
    for path, text, a, b in zip(TABLES, texts, first, second, strict=True):
        assert a == b == _python_loader(text), path


@pytest.mark.parametrize("text", [
    "a: 1\nb: [x, y]\n",
    "- {volume: 50.0, unit: uL}\n- {volume: 50, unit: uL}\n",
    "words:\n  wash: [rinse, wash]\nflag: true\nnothing: null\n",
])
def test_an_edited_table_is_read_again_not_taken_from_the_cache(home, text):
    assert yamlio.safe_load(text) == _python_loader(text)
    _next_process()
    edited = text.replace("a", "e").replace("50", "70")
    assert yamlio.safe_load(edited) == _python_loader(edited)
    again = yamlio.safe_load(text)
    assert json.dumps(again) == json.dumps(_python_loader(text))  # 50.0 stays a float


@pytest.mark.parametrize(("text", "value"), [
    ("1: one\nb: two\n", {1: "one", "b": "two"}),  # mixed keys: JSON would make strings
    ("1.5: one\n", {1.5: "one"}),  # a float key
    ("day: 2026-01-02\n", {"day": datetime.date(2026, 1, 2)}),  # not JSON at all
    ("x: .nan\n", None),  # NaN equals nothing, not even itself
    ("true: 1\n", {True: 1}),  # a boolean key (YAML 1.2: only true/false are booleans)
])
def test_data_json_cannot_carry_exactly_is_not_cached(home, text, value):
    first = yamlio.safe_load(text)
    _next_process()
    second = yamlio.safe_load(text)
    if value is not None:
        assert first == second == value
        assert [type(k) for k in second] == [type(k) for k in value]
    else:
        assert second["x"] != second["x"]
    assert not (home / yamlio.CACHE_NAME).exists()


@pytest.mark.parametrize(("text", "value"), [
    ("1: one\n2: two\n", {1: "one", 2: "two"}),
    ("plates:\n  96: {rows: 8}\n  384: {rows: 16}\nname: x\n",
     {"plates": {96: {"rows": 8}, 384: {"rows": 16}}, "name": "x"}),
    ("- {96: [1, 2]}\n- {a: {1536: 4}}\n", [{96: [1, 2]}, {"a": {1536: 4}}]),
])
def test_mappings_keyed_by_integers_are_cached_and_come_back_with_integer_keys(home, text,
                                                                                value):
    # the platform tables key plate sizes by number: they must not fall back to YAML
    first = yamlio.safe_load(text)
    _next_process()
    assert (home / yamlio.CACHE_NAME).exists()
    second = yamlio.safe_load(text)
    assert first == second == value == _python_loader(text)
    assert not yamlio._learned  # read from the cache, not learned again


def test_a_run_whose_tables_are_all_cached_never_imports_pyyaml(tmp_path):
    env = {**os.environ, "PLATEFLOW_HOME": str(tmp_path), "PYTHONPATH": str(REPO)}
    env.pop("PLATEFLOW_YAML_CACHE", None)
    code = ("import sys\n"
            "from plateflow.model.platform import load_platform\n"
            "from plateflow.parse import parse_protocol\n"
            "load_platform('bioforge'); load_platform('opentrons-ot2')\n"
            "parse_protocol(open(sys.argv[1], encoding='utf-8').read())\n"
            "print('yaml' in sys.modules)\n")
    example = str(REPO / "examples" / "elisa_kit_manual.txt")
    runs = [subprocess.run([sys.executable, "-c", code, example], env=env, cwd=tmp_path,
                           capture_output=True, text=True, timeout=120) for _ in range(2)]
    assert all(r.returncode == 0 for r in runs), [r.stderr for r in runs]
    assert [r.stdout.split()[-1] for r in runs] == ["True", "False"]


def test_each_load_gives_new_objects(home):
    text = "levels: [1, 2, 3]\n"
    yamlio.safe_load(text)
    _next_process()
    got = yamlio.safe_load(text)
    got["levels"].append(4)
    assert yamlio.safe_load(text) == {"levels": [1, 2, 3]}


@pytest.mark.parametrize("damage", ["", "{not json", "[1, 2]", '{"k": 3}'])
def test_a_damaged_cache_file_is_no_cache(home, damage):
    (home / yamlio.CACHE_NAME).write_text(damage, encoding="utf-8")
    assert yamlio.safe_load("a: [1, 2]\n") == {"a": [1, 2]}
    _next_process()
    assert json.loads((home / yamlio.CACHE_NAME).read_text("utf-8"))  # rewritten, readable


def test_a_damaged_entry_reads_the_yaml(home):
    text = "a: 1\n"
    yamlio.safe_load(text)
    key = next(iter(yamlio._learned))
    _next_process()
    (home / yamlio.CACHE_NAME).write_text(json.dumps({key: "{broken"}), encoding="utf-8")
    yamlio._cache = None
    assert yamlio.safe_load(text) == {"a": 1}


def test_invalid_yaml_is_still_a_yaml_error(home):
    with pytest.raises(yamlio.YAMLError):
        yamlio.safe_load("a: [1, 2\n")


def test_the_cache_can_be_turned_off(home, monkeypatch):
    monkeypatch.setenv("PLATEFLOW_YAML_CACHE", "0")
    assert yamlio.safe_load("a: 1\n") == {"a": 1}
    _next_process()
    assert not (home / yamlio.CACHE_NAME).exists()


def test_a_home_that_cannot_be_written_is_no_cache(home, monkeypatch):
    blocked = home / "file"
    blocked.write_text("not a folder", encoding="utf-8")
    monkeypatch.setenv("PLATEFLOW_HOME", str(blocked))
    assert yamlio.safe_load("a: 2\n") == {"a": 2}
    _next_process()  # no error: the next run reads the YAML again
    assert blocked.read_text(encoding="utf-8") == "not a folder"


def test_a_process_writes_the_cache_when_it_ends_and_the_next_one_reads_it(tmp_path):
    env = {**os.environ, "PLATEFLOW_HOME": str(tmp_path), "PYTHONPATH": str(REPO)}
    env.pop("PLATEFLOW_YAML_CACHE", None)
    code = ("from plateflow.assays import family\n"
            "from plateflow import yamlio\n"
            "print(family('sandwich_elisa').id, len(yamlio._cache or {}), len(yamlio._learned))\n")
    runs = [subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path,
                           capture_output=True, text=True, timeout=120) for _ in range(2)]
    assert all(r.returncode == 0 for r in runs), [r.stderr for r in runs]
    first, second = (r.stdout.split() for r in runs)
    assert first[0] == second[0] == "sandwich_elisa"
    assert int(first[2]) > 0  # the first process learned the assay tables ...
    assert int(second[1]) >= int(first[2]) and second[2] == "0"  # ... the second read it
