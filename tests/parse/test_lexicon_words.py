"""Every word of the parser's YAML tables is text: YAML 1.1 reads a bare on, off, yes or no
as a boolean, and such a word then matched nothing (an "on" in a table was lost twice)."""

from __future__ import annotations

from importlib import resources

import pytest
import yaml

LEXICON = sorted(p for p in resources.files("plateflow.parse").joinpath("lexicon").iterdir()
                 if p.name.endswith(".yaml"))


_FLAGS = {"decimal_comma"}
"""Keys whose value is a yes/no setting, not a word."""


def _booleans(node: object, path: str = "") -> list[str]:
    if isinstance(node, bool):
        return [] if path.rsplit("/", 1)[-1] in _FLAGS else [path]
    if isinstance(node, dict):
        return [b for key, value in node.items() for b in
                ([f"{path}/{key}"] if isinstance(key, bool) else []) +
                _booleans(value, f"{path}/{key}")]
    if isinstance(node, list):
        return [b for index, value in enumerate(node) for b in _booleans(value, f"{path}[{index}]")]
    return []


def test_the_tables_are_found() -> None:
    assert len(LEXICON) >= 20


@pytest.mark.parametrize("table", LEXICON, ids=[p.name for p in LEXICON])
def test_no_word_of_a_table_reads_as_a_boolean(table) -> None:
    found = _booleans(yaml.safe_load(table.read_text("utf-8")))
    assert not found, f"{table.name}: quote these words ({found})"
