"""Reading plateflow's YAML data tables (lexicon, assays, platforms) quickly.

PyYAML's pure-Python loader costs about 0.1-0.15 s per process for the tables a
translation reads, more than a tenth of a CLI run; libyaml's C loader reads the same
documents into the same Python values about ten times faster.  The C loader is used when
PyYAML was built with it, the pure-Python one otherwise: both are *safe* loaders (plain
data only, never arbitrary objects).
"""

from __future__ import annotations

from typing import Any

import yaml
from yaml import YAMLError

__all__ = ["YAMLError", "safe_load"]

_LOADER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def safe_load(text: str) -> Any:
    """The data of one YAML document (``yaml.safe_load``, by the fastest safe loader)."""
    return yaml.load(text, Loader=_LOADER)  # noqa: S506 - a safe loader, C or Python
