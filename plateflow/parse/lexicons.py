"""The parser's word tables, ``plateflow/parse/lexicon/*.yaml``, each read once per process.

Each module that builds its patterns or word sets from a table asks :func:`lexicon` for it
(in the function that builds them, on first use: importing the parser reads no table).  One
loader means one place that knows where the tables are and how they are read, and a table
that two modules use (``groups.yaml``, ``plates.yaml``) is parsed once, not once each.
"""

from __future__ import annotations

from functools import cache
from importlib import resources
from typing import Any

from plateflow.yamlio import safe_load


@cache
def lexicon(name: str) -> Any:
    """The data of ``lexicon/<name>`` (a file name such as ``"mixing.yaml"``).

    The same object goes to every caller: read it, build your own structures from it, never
    change it in place."""
    return safe_load(resources.files("plateflow.parse").joinpath("lexicon", name)
                     .read_text("utf-8"))
