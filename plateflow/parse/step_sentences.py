"""A step written as parameter records (a config's list item, a method file's section), as
the English sentence the sentence readers know.

Both :mod:`.config_steps` (YAML/JSON step lists) and :mod:`.ini_methods` (INI method files)
find a step's kind and its ``key: value`` or ``Key=value`` parameters, and write them through
this one writer: the keys and units are ``lexicon/config_steps.yaml``'s, so a key a config
knows is known to a method file too.  :func:`step_verb` names a kind's verb,
:func:`step_parameters` reads the parameters a record states (each as words with its unit),
:func:`step_sentence` writes them ("Add 40 µL of assay buffer to wells A1:H11.") and
:func:`padded` fits a sentence over the source it replaces, its line breaks kept.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_NUMBER = lazy_re(r"[+-]?\d+(?:\.\d+)?")
_GLUED_UNIT = lazy_re(r"(\d)([A-Za-zµ°])")  # "5min" -> "5 min"
_NAMES = frozenset({"reagent", "wells", "mode", "note"})  # words, not quantities ("FDA 200uM")
_FIXED_UNITS = {"temperature": "°C", "wavelength": "nm", "reference": "nm", "excitation": "nm",
                "emission": "nm"}


def step_key(text: str) -> str:
    """A key as the tables spell it: lower case, "-", "_" and spaces read alike."""
    return re.sub(r"[\s_-]+", "_", text.strip().lower())


@cache
def step_tables() -> tuple[dict[str, str], frozenset[str], dict[str, tuple[str, str]]]:
    """(op key -> verb, op-naming keys, parameter key -> (parameter, unit))."""
    data = lexicon("config_steps.yaml")
    ops = {step_key(word): verb for verb, words in data["ops"].items() for word in words}
    params: dict[str, tuple[str, str]] = {}
    for name, keys in data.items():
        if name in {"ops", "op_keys"}:
            continue
        units = keys if isinstance(keys, dict) else {"": keys}
        for unit, words in units.items():
            for word in words:
                params.setdefault(step_key(str(word)), (name, unit))
    return ops, frozenset(step_key(k) for k in data["op_keys"]), params


def step_verb(word: str) -> str | None:
    """The sentence verb of a step kind's word ("dispense" -> "Add"), or None."""
    return step_tables()[0].get(step_key(word))


def with_unit(value: str, unit: str) -> str:
    """A quantity's value with its unit ("40" -> "40 µL"; "5min" -> "5 min")."""
    value = _GLUED_UNIT.sub(r"\1 \2", value)
    return f"{value} {unit}" if unit and _NUMBER.fullmatch(value) else value


def step_parameters(pairs: Iterable[tuple[str | None, str | None]],
                    declared: Mapping[str, str] | None = None,
                    unit_keys: frozenset[str] = frozenset()) -> dict[str, str]:
    """The parameters a record states, each written as words with its unit.

    ``pairs`` are (key, value) with None for a key or value that states nothing the writer
    uses (a nested mapping).  ``declared`` maps a parameter to the unit its file declares for
    bare numbers ("Time in min"): it holds for a key that names no unit of its own (a key
    in ``unit_keys``' words, "time_s", keeps the key's)."""
    table = step_tables()[2]
    found: dict[str, str] = {}
    for key, value in pairs:
        entry = table.get(step_key(key)) if key is not None else None
        if entry is None or not value or entry[0] in found:
            continue
        name, unit = entry
        if declared and name in declared and not unit_keys & set(step_key(key).split("_")):
            unit = declared[name]
        unit = _FIXED_UNITS.get(name, unit)
        if name == "duration" and not unit and _NUMBER.fullmatch(value):
            continue  # "time: 5" in no unit: a number the readers would have to guess
        found[name] = value if name in _NAMES else with_unit(value, unit)
    return found


def step_sentence(verb: str, p: dict[str, str]) -> str:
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
        speed = with_unit(p["speed"], "rpm")
        words.append(f"at {speed}" if verb == "Shake" else f"shaking at {speed}")
    sentence = " ".join(w for w in words if w)
    # the remark in brackets: after a comma its verbs were read as steps of their own ("lets
    # the inhibitor bind and warms the plate" gave a second incubation)
    return f"{sentence} ({p['note'].rstrip('.')})." if "note" in p else sentence + "."


def padded(sentence: str, source: str) -> str:
    """``sentence`` in place of ``source``: padded to its length where it is shorter (the
    offsets after it stay), with ``source``'s line breaks kept after it (its line numbers
    stay valid)."""
    breaks = source.count("\n")
    return sentence.ljust(len(source) - breaks) + "\n" * breaks
