"""The reader settings of a read beyond its mode and wavelengths: which side the optics read
from, the further emission filters of a two-channel read, the gain, the flashes and the
integration time.

A :class:`~plateflow.model.protocol.ReadStep` and the compiled
:class:`~plateflow.model.commands.AnalyzerStart` hold the same fields, declared once here as
annotated types.  Each is dumped only when it is set (see
:func:`~plateflow.model.compat.at_default`): stored protocols and plans, their digests and the
benchmark format stay as they were before these fields existed.  :func:`settings_text` says
them the way every output does (structured.txt, commands.txt, an exported script's read
prompt), so a person setting up the reader from any of them sets the same thing.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field

from plateflow.model.compat import at_default
from plateflow.model.empty import empty_list

ReadFrom = Annotated[Literal["top", "bottom"] | None, Field(
    default=None, exclude_if=at_default(None),
    description="Which side the reader's optics read the plate from (\"read from the bottom\""
                ", \"bottom read\": cells on the well floor, a clear-bottom plate); None: not "
                "stated, the reader's own default.")]

ExtraEmissions = Annotated[list[float], Field(
    default_factory=empty_list, exclude_if=at_default([]),
    description="Emission filters read in the same step after ``emission_nm``, in the order "
                "written: a two-channel or ratio read (HTRF/TR-FRET 620 and 665 nm, BRET donor "
                "and acceptor).")]

Gain = Annotated[float | Literal["auto"] | None, Field(
    default=None, exclude_if=at_default(None),
    description="The detector gain the text states (\"gain 80\"), or \"auto\" for an "
                "optimal/automatic gain.")]

Flashes = Annotated[int | None, Field(
    default=None, ge=1, exclude_if=at_default(None),
    description="Flashes of the lamp per well (\"50 flashes\").")]

IntegrationS = Annotated[float | None, Field(
    default=None, gt=0, exclude_if=at_default(None),
    description="Seconds the detector integrates each well (\"integration time 1 s\", "
                "\"500 ms\"): a luminescence read's measuring time.")]

SETTING_FIELDS = ("read_from", "extra_emission_nm", "gain", "flashes", "integration_s")
"""The fields this module declares, as both models name them."""


def _g(value: float) -> str:
    return f"{value:g}"


def emission_text(emission_nm: float | None, extra: list[float]) -> str:
    """"emission 620 and 665 nm" (a two-channel read), "emission 535 nm", or ""."""
    filters = [v for v in (emission_nm, *extra) if v is not None]
    if not filters:
        return ""
    word = "emission" if len(filters) == 1 else "emission filters"
    return f"{word} {' and '.join(_g(v) for v in filters)} nm"


def settings_text(item: Any) -> list[str]:
    """The settings of a read or an ANALYZER_START other than its wavelengths, as phrases
    ("from the bottom", "gain 80", "50 flashes", "integration 1 s"), in a fixed order."""
    parts: list[str] = []
    if item.read_from is not None:
        parts.append(f"from the {item.read_from}")
    if item.gain == "auto":
        parts.append("automatic gain")
    elif item.gain is not None:
        parts.append(f"gain {_g(item.gain)}")
    if item.flashes is not None:
        parts.append(f"{item.flashes} flash{'es' if item.flashes > 1 else ''} per well")
    if item.integration_s is not None:
        value = item.integration_s
        parts.append(f"integration {_g(round(value * 1e6, 3))} µs" if value < 1e-3 else
                     f"integration {_g(round(value * 1e3, 3))} ms" if value < 1 else
                     f"integration {_g(value)} s")
    return parts


def settings_of(item: Any) -> dict[str, Any]:
    """The settings ``item`` has set, by field name (for a command or another model)."""
    out: dict[str, Any] = {}
    for name in SETTING_FIELDS:
        value = getattr(item, name)
        if value not in (None, []):
            out[name] = list(value) if isinstance(value, list) else value
    return out
