"""Reading plateflow's YAML data tables (lexicon, assays, platforms) quickly.

PyYAML's pure-Python loader costs about 0.1-0.15 s per process for the tables a
translation reads, more than a tenth of a CLI run; libyaml's C loader reads the same
documents into the same Python values about ten times faster.  The C loader is used when
PyYAML was built with it, the pure-Python one otherwise: both are *safe* loaders (plain
data only, never arbitrary objects).

Even the C loader took ~80 ms of CPU per ``plateflow translate`` (30 tables, issue 15),
so each table's data is also kept as JSON, which reads back ~40 times faster, in
``$PLATEFLOW_HOME/yaml-cache-v1.json`` (default ``~/.plateflow``, beside the run store).
An entry is keyed by a hash of the YAML text itself, so an edited table, another
checkout or another version never reads a stale entry; a table whose data does not come
back from JSON exactly equal (dates, non-string keys, NaN) is simply not cached.  The
file is written once, atomically, when the process ends, and only if it learned
something; any error reading or writing it just means no cache (set
``PLATEFLOW_YAML_CACHE=0`` to turn it off).
"""

from __future__ import annotations

import atexit
import hashlib
import json
import re
from functools import cache
from pathlib import Path
from typing import Any

from plateflow.cache_home import cache_file, write_atomic

__all__ = ["YAMLError", "safe_load"]  # noqa: F822 - YAMLError: module __getattr__

# PyYAML itself is imported on the first table the JSON copy does not hold: importing it
# compiles a dozen patterns of its own (~20 ms, a part of every CLI start otherwise), and a
# settled cache never needs it.  ``YAMLError`` and ``PYTHON_LOADER`` are looked up lazily
# (module ``__getattr__``); ``except yamlio.YAMLError`` names the class only when an error
# is being handled.


def _with_yaml12_booleans(base: Any) -> Any:
    """``base`` (a safe loader class) with YAML 1.2's booleans: only true and false.

    YAML 1.1 reads on, off, yes, no, y and n as booleans, and the word tables hold those
    words as words ("auf: on" read as "auf: True", "on" in a list of prepositions)."""
    loader = type(f"YAML12{base.__name__}", (base,), {})
    loader.yaml_implicit_resolvers = {
        first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
        for first, resolvers in base.yaml_implicit_resolvers.items()}
    loader.add_implicit_resolver(
        "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
        list("tTfF"))
    return loader


@cache
def _loaders() -> tuple[Any, Any]:
    """(the fastest safe loader: libyaml's C one where PyYAML has it, PyYAML's pure-Python
    one with the same rules: what the C loader's data must equal), both YAML 1.2 booleans."""
    import yaml

    fast = _with_yaml12_booleans(getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    return fast, _with_yaml12_booleans(yaml.SafeLoader)


def __getattr__(name: str) -> Any:
    if name == "YAMLError":
        import yaml

        return yaml.YAMLError
    if name == "PYTHON_LOADER":
        return _loaders()[1]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


_KEY_SALT = b"yaml-1.2-booleans\0"
"""Part of each cache key: entries read with the YAML 1.1 booleans are never reused."""

CACHE_NAME = "yaml-cache-v1.json"
MAX_ENTRIES = 512
"""Past this many entries the file starts again from this process's tables (user
platform files are cached too, so the file must not grow without bound)."""

_cache: dict[str, str] | None = None  # key -> the data as JSON text; None: not read yet
_learned: dict[str, str] = {}  # entries this process added, written at exit


def safe_load(text: str) -> Any:
    """The data of one YAML document (``yaml.safe_load``, by the fastest safe loader).

    Each call returns new objects (a caller may change what it got)."""
    key = hashlib.blake2b(_KEY_SALT + text.encode("utf-8", "surrogatepass"),
                          digest_size=16).hexdigest()
    cache = _entries()
    known = cache.get(key)
    if known is not None:
        try:
            return _decode(known)
        except (ValueError, TypeError, AttributeError):
            del cache[key]  # a damaged entry: read the YAML
    import yaml

    data = yaml.load(text, Loader=_loaders()[0])  # noqa: S506 - a safe loader, C or Python
    if _path() is not None:
        _remember(key, data)
    return data


_INT_KEYS = "\u0000int-keys"
"""The one key of a JSON object that stands for a mapping with integer keys (the platform
tables key plate sizes by number: ``plates: {96: ..., 384: ...}``), its value the mapping
with the keys as text.  An entry that holds one starts with :data:`_TAGGED`."""
_TAGGED = "\u0000"


def _tag_int_keys(value: Any) -> tuple[Any, bool]:
    """``value`` with each mapping whose keys are all integers wrapped as ``{_INT_KEYS: ...}``,
    and whether there was one (other non-text keys stay: the round trip then refuses them)."""
    if isinstance(value, list):
        items = [_tag_int_keys(v) for v in value]
        return [v for v, _ in items], any(t for _, t in items)
    if not isinstance(value, dict):
        return value, False
    items = {k: _tag_int_keys(v) for k, v in value.items()}
    tagged = any(t for _, t in items.values())
    plain = {k: v for k, (v, _) in items.items()}
    if plain and all(type(k) is int for k in plain):
        return {_INT_KEYS: {str(k): v for k, v in plain.items()}}, True
    return plain, tagged


def _untag(obj: dict[str, Any]) -> dict[Any, Any]:
    if len(obj) == 1 and _INT_KEYS in obj:
        return {int(k): v for k, v in obj[_INT_KEYS].items()}
    return obj


def _decode(known: str) -> Any:
    if known.startswith(_TAGGED):  # a hook per object only for the entries that need it
        return json.loads(known[1:], object_hook=_untag)
    return json.loads(known)


def _remember(key: str, data: Any) -> None:
    try:
        tagged, any_tag = _tag_int_keys(data)
        encoded = json.dumps(tagged, ensure_ascii=False, allow_nan=False, separators=(",", ":"))
    except (TypeError, ValueError, RecursionError):
        return  # a date, a set, NaN ...: not JSON
    if any_tag:
        encoded = _TAGGED + encoded
    if _decode(encoded) != data:
        return  # e.g. mixed or float keys, which JSON turns into strings
    if not _learned:
        atexit.register(_write)
    _learned[key] = encoded
    assert _cache is not None
    _cache[key] = encoded


def _path() -> Path | None:
    """The cache file, or None where caching is off or there is no home folder."""
    return cache_file(CACHE_NAME)


def _read(path: Path | None) -> dict[str, str]:
    if path is None:
        return {}
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}  # none yet, unreadable or damaged: no cache
    if not isinstance(data, dict):
        return {}
    return {k: v for k, v in data.items() if isinstance(k, str) and isinstance(v, str)}


def _entries() -> dict[str, str]:
    global _cache
    if _cache is None:
        _cache = _read(_path())
    return _cache


def _write() -> None:
    """Merge what this process learned into the file (another process may have written
    it meanwhile), atomically: a reader sees the old file or the new one, never half."""
    path = _path()
    if path is None or not _learned:
        return
    merged = {**_read(path), **_learned}
    if len(merged) > MAX_ENTRIES:
        merged = dict(_learned)
    encoded = json.dumps(merged, ensure_ascii=False, separators=(",", ":"))
    if write_atomic(path, encoded.encode("utf-8")):
        _learned.clear()
