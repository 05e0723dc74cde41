"""``to_bench``: a structured protocol as the benchmark's prediction format.

The format (``shared/benchmark/FORMAT.md``) wants plain numbers in fixed units, the
reagent as text and only its seven operations: ranges are resolved to the robot's
number by :func:`plateflow.model.quantities.resolve`, room temperature becomes
20 °C, and lid steps are dropped.  A step aimed at explicit wells carries them as
``"wells"`` (FORMAT.md v1.1; for a transfer, its destination wells).
"""

from __future__ import annotations

from typing import Any

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    ReadStep,
    RemoveStep,
    ShakeStep,
    StructuredProtocol,
    TransferStep,
    WashStep,
)
from plateflow.model.quantities import resolve


def _put(out: dict[str, Any], key: str, value: Any) -> None:
    number = resolve(value) if value is not None and not isinstance(value, str) else value
    if number is not None:
        out[key] = number


def step_to_bench(step) -> dict[str, Any] | None:
    """One instrument step as a prediction dict, or None for steps the format does not score."""
    out: dict[str, Any] = {"op": step.op}
    if isinstance(step, DispenseStep | TransferStep):
        out["reagent"] = step.reagent
        _put(out, "volume_ul", step.volume_ul)
    elif isinstance(step, RemoveStep):
        pass
    elif isinstance(step, WashStep):
        out["repeats"] = step.repeats
        _put(out, "volume_ul", step.volume_ul)
        out["reagent"] = step.reagent
    elif isinstance(step, IncubateStep):
        _put(out, "duration_s", step.duration_s)
        _put(out, "temperature_c", step.temperature_c)
        _put(out, "shake_rpm", step.shake_rpm)
    elif isinstance(step, ShakeStep):
        _put(out, "duration_s", step.duration_s)
        _put(out, "speed_rpm", step.speed_rpm)
    elif isinstance(step, ReadStep):
        out["mode"] = step.mode
        _put(out, "wavelength_nm", step.wavelength_nm)
        if step.reference_nm:
            out["reference_nm"] = (step.reference_nm[0] if len(step.reference_nm) == 1
                                   else list(step.reference_nm))
        _put(out, "excitation_nm", step.excitation_nm)
        _put(out, "emission_nm", step.emission_nm)
    else:
        return None
    wells = _explicit_wells(step)
    if wells:
        out["wells"] = wells
    return out


def _explicit_wells(step) -> list[str]:
    """FORMAT.md v1.1 ``wells``: a step's explicit wells (a transfer's destinations)."""
    if isinstance(step, TransferStep):
        return list(step.targets)
    target = getattr(step, "target", None)
    return list(target) if isinstance(target, list) else []


def to_bench(protocol: StructuredProtocol) -> dict[str, list[dict[str, Any]]]:
    """The prediction ``{"instrument": [...]}`` of FORMAT.md for ``protocol``."""
    steps = [step_to_bench(step) for step in protocol.instrument]
    return {"instrument": [s for s in steps if s is not None]}
