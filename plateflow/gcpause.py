"""Pause Python's cyclic garbage collector around allocation-heavy, cycle-free work.

Compiling and simulating a plate allocate tens of thousands of small objects (command
models, ledger entries) that form no reference cycles.  With the collector on, its
repeated passes over a growing heap cost 10-20 % of the run and make large plates grow
faster than linearly (bench/bench_core.py, alternating runs with and without the pause).
Reference counting still frees everything at once; only the cycle detector waits until
the block ends.  The previous state is restored, so nesting and a caller's own
``gc.disable()`` are respected.

A block after which the process ends (a CLI command) can ask for ``freeze=True``: the
collector then moves every object it tracks into its permanent generation
(:func:`gc.freeze`) before it is turned back on, so that the first collection after the
block (and the one at exit) does not scan everything the block allocated, ~45 ms of a
``plateflow translate`` (issue 15).  Frozen objects are still freed by reference counting;
only a reference cycle among them would stay, which no long-lived process should ask for.
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def gc_paused(freeze: bool = False) -> Iterator[None]:
    """Run the block with the cyclic collector off, then restore what was there (with
    ``freeze``, after :func:`gc.freeze`: see the module's docstring)."""
    was_enabled = gc.isenabled()
    if was_enabled:
        gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            if freeze:
                gc.freeze()
            gc.enable()
