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
from pathlib import Path
from typing import Any

import yaml
from yaml import YAMLError

from plateflow.cache_home import cache_file, write_atomic

__all__ = ["YAMLError", "safe_load"]

_BASE: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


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


_LOADER: Any = _with_yaml12_booleans(_BASE)
PYTHON_LOADER: Any = _with_yaml12_booleans(yaml.SafeLoader)
"""The same rules in PyYAML's pure-Python loader: what the C loader's data must equal."""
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
            return json.loads(known)
        except ValueError:
            del cache[key]  # a damaged entry: read the YAML
    data = yaml.load(text, Loader=_LOADER)  # noqa: S506 - a safe loader, C or Python
    if _path() is not None:
        _remember(key, data)
    return data


def _remember(key: str, data: Any) -> None:
    try:
        encoded = json.dumps(data, ensure_ascii=False, allow_nan=False, separators=(",", ":"))
    except (TypeError, ValueError, RecursionError):
        return  # a date, a set, NaN ...: not JSON
    if json.loads(encoded) != data:
        return  # e.g. integer keys, which JSON turns into strings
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
