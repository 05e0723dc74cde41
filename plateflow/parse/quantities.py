"""Quantities in protocol text: volumes, durations, temperatures, repeats, speeds, wavelengths.

Each ``find_*`` function scans one clause and returns :class:`Found` hits (value in
the structured protocol's fixed unit, plus where in the clause it was written).
Hedged values become :class:`~plateflow.model.quantities.Range` objects by the
conventions of the benchmark format, documented in one place (:func:`hedged`):

* ``1-2 hours``, ``5~20 min``, ``2-8 °C``: a range from the first to the second value;
* ``~20 min``, ``about``/``approximately``/``around``/``ca.``: 0.75x to 1.5x with the
  written value as nominal (temperatures: ±2 °C);
* ``at least 2 h``, ``≥ 2 h``, ``2 h or longer``: from the value to twice the value;
* ``up to 30 min``, ``≤``: from 0 to the value, nominal the value;
* ``overnight`` (``O/N``, ``ON``): 8 to 24 h unless the clause states hours;
* ``RT``/``room temperature``/``ambient``: :func:`room_temperature` (20 °C nominal),
  or the range written right after it (``room temperature (18-25 °C)``);
* ``5 or 25 µL``: the first value (alternatives are reported, not averaged).

Unit conversion goes through pint (:func:`plateflow.model.quantities.to_unit`); the
factor of each written unit is computed once and cached, so the parser stays fast.

The readers of each kind live in their own module (``volumes``, ``durations``,
``temperatures``, ``repeats_speeds``, ``wavelengths``; shared parts in ``quantity_hits``);
the rest of the parser imports them from here.
"""

from __future__ import annotations

from plateflow.parse.durations import _DURATION_HINT, find_durations, overnight_or_hours
from plateflow.parse.quantity_hits import OVERNIGHT, Found, hedged
from plateflow.parse.repeats_speeds import find_repeats, find_speeds
from plateflow.parse.temperatures import _TEMPERATURE_HINT, COLD_STORAGE, find_temperatures
from plateflow.parse.volumes import find_volumes
from plateflow.parse.wavelengths import find_wavelengths

__all__ = ["COLD_STORAGE", "OVERNIGHT", "Found", "find_durations", "find_repeats", "find_speeds",
           "find_temperatures", "find_volumes", "find_wavelengths", "hedged", "may_hold_quantity",
           "overnight_or_hours"]


def may_hold_quantity(text: str) -> bool:
    """Cheap test: could ``text`` state a time or a temperature ("overnight", "RT", "on ice")?"""
    return bool(_DURATION_HINT.search(text) or _TEMPERATURE_HINT.search(text))
