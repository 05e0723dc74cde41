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
stands for ("Add 40 µL of assay buffer to wells A1:H11."), padded to the item's length with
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
from plateflow.parse.lexicons import lexicon

if TYPE_CHECKING:
    from yaml import Node, SequenceNode

# PyYAML is imported only for a text that passes the gate (as plateflow.yamlio does, to keep
# it out of every CLI start); a node's kind is read from its ``id`` ("scalar", "sequence",
# "mapping") so that no node class is named before then
_NUMBER = lazy_re(r"[+-]?\d+(?:\.\d+)?")
_GLUED_UNIT = lazy_re(r"(\d)([A-Za-zµ°])")  # "5min" -> "5 min"
_NAMES = frozenset({"reagent", "wells", "mode", "note"})  # words, not quantities ("FDA 200uM")
_LINE_REST = lazy_re(r"[ \t]*(?:#[^\n]*)?(?=\n|$)")  # nothing but a comment to the line's end


def _key(text: str) -> str:
    return re.sub(r"[\s_-]+", "_", text.strip().lower())


@cache
def _lexicon() -> tuple[dict[str, str], frozenset[str], dict[str, tuple[str, str]]]:
    """(op key -> verb, op-naming keys, parameter key -> (parameter, unit))."""
    data = lexicon("config_steps.yaml")
    ops = {_key(word): verb for verb, words in data["ops"].items() for word in words}
    params: dict[str, tuple[str, str]] = {}
    for name, keys in data.items():
        if name in {"ops", "op_keys"}:
            continue
        units = keys if isinstance(keys, dict) else {"": keys}
        for unit, words in units.items():
            for word in words:
                params.setdefault(_key(str(word)), (name, unit))
    return ops, frozenset(_key(k) for k in data["op_keys"]), params


@cache
def _gate() -> re.Pattern[str]:
    """A line that opens a step item ("- dispense:", "- {op: wash", "op: read"): cheap test."""
    ops, op_keys, _ = _lexicon()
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
    ops, op_keys, _ = _lexicon()
    pairs = [(k, v) for k, v in item.value if k.id == "scalar"]
    if len(pairs) == 1:  # "- dispense: {what: X, vol: 100}"
        key, value = pairs[0]
        verb = ops.get(_key(key.value))
        if verb and value.id == "mapping":
            return verb, list(value.value)
        if verb and value.id == "scalar" and not value.value:
            return verb, []  # "- read:" with nothing under it
    if not item.flow_style:
        return None  # "- action: wash" over "cycles: 5" lines: the key-value reader's block
    for key, value in pairs:  # "- {op: dispense, ...}" with the parameters beside it
        if _key(key.value) in op_keys and value.id == "scalar":
            verb = ops.get(_key(value.value))
            if verb:
                return verb, [(k, v) for k, v in pairs if k is not key]
    return None


def _with_unit(value: str, unit: str) -> str:
    """A quantity's value with its unit ("40" -> "40 µL"; "5min" -> "5 min")."""
    value = _GLUED_UNIT.sub(r"\1 \2", value)
    return f"{value} {unit}" if unit and _NUMBER.fullmatch(value) else value


def _parameters(pairs: list[tuple[Node, Node]]) -> dict[str, str]:
    """The parameters an item states, each written as words with its unit."""
    table = _lexicon()[2]
    found: dict[str, str] = {}
    for key, node in pairs:
        entry = table.get(_key(str(key.value))) if key.id == "scalar" else None
        value = _scalar(node)
        if entry is None or not value or entry[0] in found:
            continue
        name, unit = entry
        if name == "temperature":
            unit = "°C"
        if name in {"wavelength", "reference", "excitation", "emission"}:
            unit = "nm"
        if name == "duration" and not unit and _NUMBER.fullmatch(value):
            continue  # "time: 5" in no unit: a number the readers would have to guess
        found[name] = value if name in _NAMES else _with_unit(value, unit)
    return found


def _sentence(verb: str, p: dict[str, str]) -> str:
    """The English sentence for a step of kind ``verb`` with parameters ``p``."""
    words = [verb]
    if verb == "Wash" and "repeats" in p:
        words.append(f"{p['repeats']} times")
    if verb in {"Add", "Wash"} and ("volume" in p or "reagent" in p):
        words.append("with" if verb == "Wash" else "")
        words.append(" of ".join(p[k] for k in ("volume", "reagent") if k in p))
    if verb == "Read":
        mode = p.get("mode") or ("fluorescence" if "excitation" in p or "emission" in p
                                 else "absorbance" if "wavelength" in p else "")
        words.append(mode)
        if "wavelength" in p:
            words.append(f"at {p['wavelength']}")
        if "reference" in p:
            words.append(f"with reference at {p['reference']}")
        if "excitation" in p or "emission" in p:
            words.append(" and ".join(f"{name} {p[name]}" for name in ("excitation", "emission")
                                      if name in p).join(("at ", "")))
    if "wells" in p:
        words.append(("to wells " if verb == "Add" else "in wells ") + p["wells"])
    if verb in {"Incubate", "Shake", "Wash"} and "duration" in p:
        words.append(f"for {p['duration']}")
    if verb != "Read" and "temperature" in p:
        words.append(f"at {p['temperature']}")
    if verb in {"Incubate", "Shake"} and "speed" in p:
        speed = _with_unit(p["speed"], "rpm")
        words.append(f"at {speed}" if verb == "Shake" else f"shaking at {speed}")
    sentence = " ".join(w for w in words if w)
    return f"{sentence}, {p['note'].rstrip('.')}." if "note" in p else sentence + "."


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
            sentence = _sentence(step[0], _parameters(step[1]))
            breaks = text.count("\n", start, end)
            edits.append((start, end, sentence.ljust(end - start - breaks) + "\n" * breaks))
    for start, end, words in sorted(edits, reverse=True):
        text = text[:start] + words + text[end:]
    return text
