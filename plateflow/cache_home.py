"""Where plateflow keeps its per-user caches, and how it writes them.

The caches (YAML tables as JSON, compiled regular expressions) live beside the run store
in ``$PLATEFLOW_HOME`` (default ``~/.plateflow``).  ``PLATEFLOW_YAML_CACHE=0`` turns
every one of them off (the name predates the second cache).  A cache file is always
written whole, to a temporary file that is then renamed over the old one, so that two
processes writing at once leave one complete file or the other, never a mix.
"""

from __future__ import annotations

import os
from pathlib import Path

SWITCH = "PLATEFLOW_YAML_CACHE"


def cache_file(name: str) -> Path | None:
    """The path of the cache file ``name``, or None where caching is off (``SWITCH=0``)
    or there is no home folder to put it in."""
    if os.environ.get(SWITCH, "").strip() == "0":
        return None
    home = os.environ.get("PLATEFLOW_HOME")
    try:
        base = Path(home) if home else Path.home() / ".plateflow"
    except RuntimeError:  # no home folder to be found
        return None
    return base / name


def write_atomic(path: Path, data: bytes) -> bool:
    """Write ``data`` to ``path`` through a temporary file in the same folder and
    ``os.replace``; False (and nothing left behind) where the folder cannot be written."""
    import tempfile  # only a process that learned something writes (7 ms to import)

    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=path.name, suffix=".tmp", dir=path.parent)
        try:
            with os.fdopen(fd, "wb") as handle:
                handle.write(data)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except OSError:
        return False  # a read-only or full home folder: the next run starts again
    return True
