"""A run configuration's list of steps (YAML or JSON), written as the sentences it means.

A config for a plate runner lists its steps as mappings, not sentences::

    steps:
      - dispense:
          what: assay buffer
          vol: 40
          wells: A1:H11
      - {op: shake, secs: 5, rpm: 600}

The sentence readers take "what" for a liquid and never see "vol: 40" as a volume.
:func:`config_steps_as_sentences` finds such a list (a sequence of at least two mappings
whose key, or in a one-line ``{op: ...}`` item whose ``op:`` value, names a step kind;
``lexicon/config_steps.yaml``) and writes each item in place as the English sentence it
stands for ("Add 40 µL of assay buffer to wells A1:H11.", :mod:`.step_sentences`' writer, which
INI method files share), padded to the item's length with
its line breaks kept, so every line number of the text stays valid.  An item of "action:
wash" over "cycles: 5" lines is left to the key-value block reader
(:func:`.tables.key_value_sentences`), whose spans show the source.  A text that is no
YAML, or has no such list, is unchanged.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from functools import cache
from typing import TYPE_CHECKING

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.step_sentences import (
    padded,
    step_key,
    step_parameters,
    step_sentence,
    step_tables,
    step_verb,
)

if TYPE_CHECKING:
    from yaml import Node, SequenceNode

# PyYAML is imported only for a text that passes the gate (as plateflow.yamlio does, to keep
# it out of every CLI start); a node's kind is read from its ``id`` ("scalar", "sequence",
# "mapping") so that no node class is named before then
_LINE_REST = lazy_re(r"[ \t]*(?:#[^\n]*)?(?=\n|$)")  # nothing but a comment to the line's end


@cache
def _gate() -> re.Pattern[str]:
    """A line that opens a step item ("- dispense:", "- {op: wash", "op: read"): cheap test."""
    ops, op_keys, _ = step_tables()
    # (sets sorted first: the same pattern text in every process, so that its program
    # comes from the on-disk cache instead of being compiled and written anew each run)
    words = "|".join(sorted((re.escape(w).replace("_", "[ _-]") for w in sorted(ops)), key=len,
                            reverse=True))
    keys = "|".join(re.escape(k) for k in sorted(op_keys))
    return re_compile(
        rf"""(?im)^[ \t]*-[ \t]*\{{?[ \t]*["']?(?:{words})["']?[ \t]*:"""
        # (an op key counts in a one-line "{op: ...}" item only: the "{" is its first mark)
        rf"""|\{{[ \t]*["']?(?:{keys})["']?[ \t]*:[ \t]*["']?(?:{words})\b""")


def _scalar(node: Node) -> str | None:
    if node.id == "scalar":
        return str(node.value).strip()
    if node.id == "sequence" and all(
            n.id == "scalar" for n in node.value):
        return ", ".join(str(n.value).strip() for n in node.value)
    return None  # a nested mapping ("kinetic: {interval: 60s}") states nothing we write


def _step(item: Node) -> tuple[str, list[tuple[Node, Node]]] | None:
    """(verb, parameter pairs) of one sequence item, or None when it names no step kind."""
    if item.id != "mapping" or not item.value:
        return None
    _, op_keys, _ = step_tables()
    pairs = [(k, v) for k, v in item.value if k.id == "scalar"]
    if len(pairs) == 1:  # "- dispense: {what: X, vol: 100}"
        key, value = pairs[0]
        verb = step_verb(key.value)
        if verb and value.id == "mapping":
            return verb, list(value.value)
        if verb and value.id == "scalar" and not value.value:
            return verb, []  # "- read:" with nothing under it
    if not item.flow_style:
        return None  # "- action: wash" over "cycles: 5" lines: the key-value reader's block
    for key, value in pairs:  # "- {op: dispense, ...}" with the parameters beside it
        if step_key(key.value) in op_keys and value.id == "scalar":
            verb = step_verb(value.value)
            if verb:
                return verb, [(k, v) for k, v in pairs if k is not key]
    return None


def _parameters(pairs: list[tuple[Node, Node]]) -> dict[str, str]:
    """The parameters an item states, each written as words with its unit."""
    return step_parameters((str(key.value) if key.id == "scalar" else None, _scalar(node))
                           for key, node in pairs)


def _last_index(node: Node) -> int:
    """Where the item's last written value ends (a block mapping's own end runs on)."""
    while node.id in {"mapping", "sequence"} and node.value:
        if node.flow_style:
            return node.end_mark.index
        last = node.value[-1]
        node = last[1] if isinstance(last, tuple) else last
    return node.end_mark.index


def _sequences(node: Node) -> Iterator[SequenceNode]:
    if node.id == "sequence":
        yield node
        for item in node.value:
            yield from _sequences(item)
    elif node.id == "mapping":
        for _, value in node.value:
            yield from _sequences(value)


def config_steps_as_sentences(text: str) -> str:
    """``text`` with each step of a config's step list written as its sentence.

    A sentence no longer than its item is padded to the item's length, so the offsets after
    it stay as they were; a longer one (a terse flow item) moves them.  The line breaks are
    always kept, so every line number of the text stays valid (like :mod:`.unglue`, later
    stages point at this text).
    """
    if not _gate().search(text):
        return text
    import yaml

    try:
        root = yaml.compose(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except yaml.YAMLError:
        return text  # prose with a "- Add:" line, or a config the YAML reader refuses
    if root is None:
        return text
    edits: list[tuple[int, int, str]] = []
    for sequence in _sequences(root):
        steps = [(item, _step(item)) for item in sequence.value]
        if sum(step is not None for _, step in steps) < 2:
            continue  # one mapping with an op-like key is no list of steps
        for item, step in steps:
            if step is None:
                continue
            start, end = item.start_mark.index, _last_index(item)
            rest = _LINE_REST.match(text, end)
            if rest:
                end = rest.end()  # the item's comment goes with it ("# go fast")
            sentence = step_sentence(step[0], _parameters(step[1]))
            edits.append((start, end, padded(sentence, text[start:end])))
    for start, end, words in sorted(edits, reverse=True):
        text = text[:start] + words + text[end:]
    return text
