"""The shape of a parse for tests that compare step lists: op and the values they check."""

from __future__ import annotations

from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol


def shapes(text: str, *, temperature: bool = False, read: str = "wavelength") -> list[tuple]:
    """(op, values) per instrument step of ``text``: a dispense's volume, an incubation's time
    (and temperature when ``temperature``), a read's wavelength (``read="wavelength"``), its
    mode and first wavelength (``"mode"``) or nothing (``"none"``); other ops bare."""
    out: list[tuple] = []
    for step in parse_protocol(text).instrument:
        if step.op == "dispense":
            out.append(("dispense", step.volume_ul))
        elif step.op == "incubate":
            out.append(("incubate", resolve(step.duration_s), resolve(step.temperature_c))
                       if temperature else ("incubate", resolve(step.duration_s)))
        elif step.op == "read" and read == "wavelength":
            out.append(("read", step.wavelength_nm))
        elif step.op == "read" and read == "mode":
            out.append(("read", step.mode, step.wavelength_nm or step.excitation_nm))
        else:
            out.append((step.op,))
    return out


def shake_ops(*lines: str) -> list[tuple]:
    """(op, values) per step of the numbered ``lines``: a shake's time and speed, an
    incubation's time and shaking speed, other ops bare."""
    body = "\n".join(f"{n}. {line}" for n, line in enumerate(lines, start=1))
    out: list[tuple] = []
    for step in parse_protocol(f"Protocol\n\n{body}\n").instrument:
        if step.op == "shake":
            out.append(("shake", resolve(step.duration_s), resolve(step.speed_rpm)))
        elif step.op == "incubate":
            out.append(("incubate", resolve(step.duration_s), resolve(step.shake_rpm)))
        else:
            out.append((step.op,))
    return out
