"""The word tables read as words: YAML 1.1 would make "on", "off", "yes" and "no" booleans
("auf: on" read as "auf: True"); plateflow's loader keeps only true and false."""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.yamlio import safe_load

ROOT = Path(__file__).resolve().parents[2] / "plateflow"
TABLES = sorted(p for p in ROOT.rglob("*.yaml"))


@pytest.mark.parametrize("text, value", [
    ("auf: on", {"auf": "on"}),
    ("words: [on, off, no, yes, y, n]", {"words": ["on", "off", "no", "yes", "y", "n"]}),
    ("heats: true\nlid: False", {"heats": True, "lid": False}),
])
def test_only_true_and_false_are_booleans(text: str, value: dict) -> None:
    assert safe_load(text) == value


def _booleans_in_lists(data, path: str = "") -> list[str]:
    if isinstance(data, dict):
        return [p for k, v in data.items() for p in _booleans_in_lists(v, f"{path}/{k}")]
    if isinstance(data, list):
        return [f"{path}[{i}]" for i, v in enumerate(data) if isinstance(v, bool)] + [
            p for v in data for p in _booleans_in_lists(v, path)]
    return []


@pytest.mark.parametrize("table", TABLES, ids=[str(p.relative_to(ROOT)) for p in TABLES])
def test_no_word_list_holds_a_boolean(table: Path) -> None:
    assert _booleans_in_lists(safe_load(table.read_text(encoding="utf-8"))) == []
