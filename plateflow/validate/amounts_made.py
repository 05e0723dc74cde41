"""What the text makes of a liquid against what the run needs of it (check
``plan.amount_made``).

A preparation that says how much it makes ("CPRG working solution: 1 mg/mL in substrate
buffer, 11 mL") sets what the person pours: a run that draws more from that liquid's
reservoir, or needs more in it with the reservoir's dead volume, runs short in its last
wells (a reviewer found a VERIFIED run asking for 11.6 mL of an 11 mL working solution).
The check compares each reservoir liquid of the bill of materials with the preparation
items (MANUAL) that name it at their start ("<name>: ...", "Make/Prepare ... <name>") and
state a volume of a millilitre or more; a shortfall is a warning naming both amounts and
the fix.  Layout liquids (tubes, source wells) are the layout's; they are not compared.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import StructuredProtocol
from plateflow.model.quantities import resolve
from plateflow.simulate.result import SimulationResult
from plateflow.validate.findings import Finding, Location

CHECK = "plan.amount_made"
_NAMED = re.compile(r"^\W*(?:(?:make|prepare|mix|dilute|reconstitute)\s+(?:up\s+)?)?"
                    r"(?:\d[\d.,]*\s*m[lL]\s+(?:of\s+)?)?(?P<name>[A-Za-z0-9][^:;,(]{2,60}?)"
                    r"\s*(?::|\(|,|;|$)", re.I)
_GENERIC = frozenset({"solution", "buffer", "reagent", "working", "fresh", "diluted", "warm",
                      "cold", "stock", "final", "make", "prepare", "each", "well", "wells",
                      "liquid", "mix", "the", "and", "for", "with", "into"})
_MOVED = re.compile(r"^\W*(?:add|pipette|pipet|transfer|pour|put|dispense|use)\b", re.I)
"""An item that moves an amount ("add 1 mL buffer into the enzyme bottle"): the amount is
what goes in, not a batch of the liquid made."""
_MIN_UL = 1000.0
"""Amounts under a millilitre are a stock's aliquot or a per-well volume, not a batch."""


def _words(name: str) -> set[str]:
    return {w for w in re.findall(r"[a-z0-9]+", name.lower()) if len(w) >= 3}


def _made(protocol: StructuredProtocol) -> list[tuple[set[str], float, str, int | None]]:
    """(name words, µL made, the item's words, its line) of each preparation that states
    its amount."""
    found = []
    for item in protocol.manual:
        match = None if _MOVED.match(item.text) else _NAMED.match(item.text)
        volumes = [resolve(q.value) for q in item.quantities if q.kind == "volume"]
        volumes = [v for v in volumes if isinstance(v, int | float) and v >= _MIN_UL]
        if match is None or len(volumes) != 1:
            continue  # no name first, or several amounts: no one batch is sure
        found.append((_words(match.group("name")), float(volumes[0]), item.text[:60],
                      item.span.line if item.span else None))
    return found


def _ml(microlitres: float) -> str:
    return f"{microlitres / 1000:.1f} mL"


def check_amounts_made(protocol: StructuredProtocol | None,
                       simulation: SimulationResult | None) -> list[Finding]:
    """One warning per reservoir liquid the text makes less of than the run needs."""
    if protocol is None or simulation is None or not protocol.manual:
        return []
    made = _made(protocol)
    findings: list[Finding] = []
    for load in simulation.bill_of_materials.reservoirs:
        if load.sample_well:
            continue
        liquid = _words(load.liquid)
        distinctive = liquid - _GENERIC
        match = next(((amount, said, line) for words, amount, said, line in made
                      if words and (words <= liquid or len(words & liquid) >= 2)
                      and words & distinctive), None)
        if match is None:
            continue
        amount, said, line = match
        if load.load_ul <= amount:
            continue
        short = "draws" if load.drawn_ul > amount else "needs, with its dead volume,"
        findings.append(Finding(
            criterion="physical", severity="warning", check=CHECK,
            location=Location(line=line),
            message=f"the run {short} {_ml(load.load_ul if short != 'draws' else load.drawn_ul)}"
                    f" of {load.liquid} ({load.place or f'position {load.position}'}: "
                    f"{_ml(load.drawn_ul)} drawn + {_ml(load.dead_volume_ul)} dead volume); "
                    f"the text makes {_ml(amount)} ('{said}')",
            fix=f"make at least {_ml(load.load_ul)} of it, or load it into a container with "
                "less dead volume"))
    return findings


__all__ = ["CHECK", "check_amounts_made"]
