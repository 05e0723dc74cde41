"""In-plate serial dilutions, as the layout check sees them.

A standard curve built in the plate (diluent into rows B-G, the top standard into row A,
a chained transfer A->B->...->G) fills its lower calibrant wells by transfer, not by a
dispense of their own liquid, and leaves a blank row with diluent only.  This module reads
the simulator's well ledgers to say

* which calibrant wells a serial chain fills (the chain's head, its top standard, and every
  calibrant well it reaches): their liquid is their own, not "meant for other wells";
* which liquids diluted the series (what the targets held before the transfer): a blank
  well that holds only such a liquid is a blank the layout may call one;
* ``layout.dilution_level`` (error): the calibrant fraction the plate will hold in each
  chain well (replayed from the ledger to the end of the transfer) against the layout's
  concentrations: a dilution that runs into the wrong rows, or whose volumes make another
  factor than the layout's levels, is refused with the wells and the two figures.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from plateflow.model.concentration import ConcentrationError
from plateflow.model.layout import PlateLayout, WellRole
from plateflow.model.protocol import StructuredProtocol, TransferStep
from plateflow.simulate.result import SimulationResult
from plateflow.validate.findings import Finding, Location

TOLERANCE = 0.05
"""Relative difference between the plate's and the layout's concentration that is refused."""


@dataclass
class Series:
    """The serial chains of a run: the wells they fill and the liquids that diluted them."""

    calibrant_wells: set[str] = field(default_factory=set)
    diluents: set[str] = field(default_factory=set)
    findings: list[Finding] = field(default_factory=list)


def _composition(simulation: SimulationResult, well: str, last_step: int) -> dict[str, float]:
    """A well's liquids at the end of instrument step ``last_step``."""
    ledger = simulation.wells.get(well)
    return ledger.contents_after(last_step) if ledger else {}


def _before(simulation: SimulationResult, well: str, step: int) -> set[str]:
    ledger = simulation.wells.get(well)
    return {e.liquid for e in (ledger.entries if ledger else [])
            if e.kind == "add" and e.step is not None and e.step < step}


def dilution_series(layout: PlateLayout, protocol: StructuredProtocol | None,
                    simulation: SimulationResult) -> Series:
    """The calibrant wells and diluents of every serial chain, and the level findings."""
    series = Series()
    if protocol is None:
        return series
    for index, step in enumerate(protocol.instrument):
        if not isinstance(step, TransferStep) or not step.sources:
            continue
        pairs = list(zip(step.sources, step.targets, strict=False))
        targets = {t for _, t in pairs}
        if not any(s in targets for s, _ in pairs):
            continue  # a plain transfer, no chain
        head: dict[str, str] = {}
        for source, target in pairs:
            head[target] = head.get(source, source)
        heads = set(head.values())
        roles = {w: layout.get(w) for w in heads | targets}
        if _sample_titration(roles, head) and all(
                roles[h].liquid() in _composition(simulation, h, index - 1) for h in heads):
            # (the heads hold their own samples: one trough of "serum" in them is no titration
            # of the layout's sera, the coverage check refuses it)
            # "each serum 1:100 into column 1, then 2-fold across the row": the layout's
            # samples at their dilutions, made by the chain
            series.diluents |= {liquid for t in targets for liquid in _before(
                simulation, t, index)} - {liquid for h in heads for liquid in _composition(
                    simulation, h, index - 1)}
            series.calibrant_wells |= heads | targets
            series.findings += _dilutions(layout, simulation, index, head)
            continue
        if not all(a is not None and a.role is WellRole.CALIBRANT for a in roles.values()):
            continue  # a chain into non-calibrant wells: the coverage check says so
        diluted = {liquid for t in targets for liquid in _before(simulation, t, index)}
        top = {liquid for h in heads for liquid in _composition(simulation, h, index - 1)}
        series.diluents |= diluted - top
        series.calibrant_wells |= heads | targets
        series.findings += _levels(layout, simulation, index, head, top - diluted)
    return series


def _sample_titration(roles: dict, head: dict[str, str]) -> bool:
    """Every chain well is a sample or control of its line's head sample, with a dilution."""
    for target, start in head.items():
        want, base = roles.get(target), roles.get(start)
        if want is None or base is None or want.role not in _TITRATED or \
                base.role is not want.role or want.sample != base.sample or \
                want.dilution is None or base.dilution is None:
            return False
    return bool(head)


_TITRATED = frozenset({WellRole.SAMPLE, WellRole.CONTROL})


def _dilutions(layout: PlateLayout, simulation: SimulationResult, index: int,
               head: dict[str, str]) -> list[Finding]:
    """``layout.dilution_level`` for a titration: a well's share of its line's first
    liquid against the layout's dilutions (1:200 from 1:100 holds half of it)."""
    wrong: list[str] = []
    detail = ""
    for target, start in head.items():
        first = set(_composition(simulation, start, index - 1))
        if not first:
            continue
        start_parts, parts = (_composition(simulation, w, index) for w in (start, target))
        start_share = sum(v for k, v in start_parts.items() if k in first) / (
            sum(start_parts.values()) or 1)
        share = sum(v for k, v in parts.items() if k in first) / (sum(parts.values()) or 1)
        base, want = layout.get(start), layout.get(target)
        if not start_share or base is None or want is None:
            continue
        plate = base.dilution * start_share / share if share else float("inf")
        if abs(plate - want.dilution) > TOLERANCE * want.dilution:
            wrong.append(target)
            detail = detail or (f"{target} will be at 1:{plate:.4g} where the layout says "
                                f"1:{want.dilution:g} (from {start} at 1:{base.dilution:g})")
    return _level_finding(index, wrong, detail, "sample", "dilution",
                          "the wells the dilution runs over, or correct the layout's dilutions")


def _levels(layout: PlateLayout, simulation: SimulationResult, index: int,
            head: dict[str, str], top: set[str]) -> list[Finding]:
    """``layout.dilution_level``: chain wells whose calibrant share disagrees with the layout."""
    if not top:
        return []

    def share(well: str) -> float:
        parts = _composition(simulation, well, index)
        total = sum(parts.values())
        return sum(v for k, v in parts.items() if k in top) / total if total else 0.0

    wrong: list[str] = []
    detail = ""
    for target, start in head.items():
        want, base = layout.get(target), layout.get(start)
        if want is None or base is None or want.concentration is None or not base.concentration:
            continue
        try:  # the layout may write the chain's wells in units of one kind (ng/mL, pg/mL)
            wanted = want.concentration_as(base.unit)
        except ConcentrationError:
            continue  # of two kinds: the layout reader's own check, not a dilution's
        top_share = share(start)
        if top_share <= 0 or wanted is None:
            continue
        plate = base.concentration * share(target) / top_share
        if abs(plate - wanted) > TOLERANCE * max(wanted, 1e-9):
            wrong.append(target)
            unit = f" {base.unit}" if base.unit else ""
            detail = detail or (f"{target} will hold {plate:.4g}{unit} where the layout says "
                                f"{want.concentration_text()} (from {start} at "
                                f"{base.concentration_text()})")
    return _level_finding(index, wrong, detail, "calibrant", "concentration",
                          "the rows the dilution runs over (a 2-fold step moves as much as the "
                          "diluent in the next well), or correct the layout's concentrations")


def _level_finding(index: int, wrong: list[str], detail: str, role: str, measure: str,
                   check_what: str) -> list[Finding]:
    """``layout.dilution_level`` for the ``wrong`` wells of the chain of step ``index``."""
    if not wrong:
        return []
    return [Finding(
        criterion="parameter_accuracy", check="layout.dilution_level", source="layout",
        location=Location(step=index, wells=wrong),
        message=f"the serial dilution of step [{index + 1}] leaves {len(wrong)} {role} "
                f"well(s) at another {measure} than the layout's: {detail}",
        fix=f"check the transfer and diluent volumes and {check_what}")]
