"""A fresh process's view of the two code caches (:mod:`plateflow.regex_cache`,
:mod:`plateflow.code_cache`), for their tests.

Each test has its own ``$PLATEFLOW_HOME`` (where the cache files live) and a fresh
in-process state; a "second process" is simulated by writing the files at "exit" and
forgetting everything, as a new process would.
"""

from __future__ import annotations

from plateflow import code_cache, regex_cache

CACHES = (regex_cache, code_cache)


def forget() -> None:
    """What a new process knows: nothing (the files are read again on first use)."""
    for module in CACHES:
        module._cache.forget()
        module._memo.clear()


def next_process() -> None:
    """What a process does at exit (each cache writes what it learned), then a new one."""
    for module in CACHES:
        module._write()
    forget()
