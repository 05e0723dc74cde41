"""Names in an Opentrons script: script variables for platform keys, module contexts by load
name, the liquids' display colours and the file names of a read's exports."""

from __future__ import annotations

import re

from plateflow.errors import PlatformError
from plateflow.export import emit

_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
           "#7f7f7f", "#bcbd22", "#17becf"]
_START_COLORS = ["#aaaaaa", "#c49c94", "#98df8a", "#c5b0d5"]
"""Colours of the liquids the plate holds before the run (greys and pastels: not loaded)."""


def read_export_name(title: str, step: int | None) -> str:
    """A file base name for a read's CSV files: the protocol's title and the step number."""
    slug = re.sub(r"[^a-z0-9]+", "_", title.lower()).strip("_")[:40].strip("_") or "plateflow"
    return f"{slug}_step{(step or 0) + 1}"


def _module_kind(load_name: str) -> str:
    """Which Protocol API module context a module load name gives."""
    name = load_name.lower().replace(" ", "")
    if "temperature" in name:
        return "temperature"
    if "heatershaker" in name:
        return "heater_shaker"
    if "absorbancereader" in name:
        return "absorbance_reader"
    raise PlatformError(f"module {load_name!r} is not one the Opentrons backend drives "
                        "(temperature module, heater-shaker, absorbance reader)")


_RESERVED = frozenset({"protocol", "protocol_api", "plate", "run", "metadata", "requirements",
                       "previous"})
"""Names the script itself defines; a platform key that spells one gets a prefix."""


def _var(name: str) -> str:
    """The script variable for a platform key (labware, module, pipette)."""
    var = emit.ident(name)
    if var in _RESERVED or var.startswith(("tips_", "liquid_")):
        var = f"lw_{var}"
    return var
