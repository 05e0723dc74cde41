"""Reads through emission filters.

A luminescence read has no reference wavelength: each wavelength it states is an emission
filter ("donor luminescence, 450 nm emission", "luminescence at 460 and 618 nm" in a BRET
assay).  A two-filter read written as one step stays one read with its first filter as
``emission_nm`` (as docs/benchmark-format.md labels it) and the others in
``extra_emission_nm``; two reads written as two steps stay two.
"""

from __future__ import annotations

from plateflow.model.protocol import ReadStep
from plateflow.model.quantities import resolve
from plateflow.parse.context import Draft
from plateflow.parse.quantities import find_wavelengths


def _emissions(step: ReadStep, clause: str) -> list[float]:
    """The emission filters of a luminescence or fluorescence read, in the order written."""
    hits = find_wavelengths(clause)
    if step.mode == "luminescence":
        chosen = [h for h in hits if h.role in ("", "emission")]
    else:
        first = next((i for i, h in enumerate(hits) if h.role == "emission"), None)
        # "emission 620 nm and 665 nm": the numbers after the first emission filter
        chosen = [] if first is None else [h for h in hits[first:] if h.role in ("", "emission")]
    values: list[float] = []
    for hit in chosen:
        values.append(float(resolve(hit.value) or 0))
        said = clause[hit.start:hit.end]
        if hit.alternatives and " and " in said and "between" not in clause[:hit.start][-20:]:
            # "emission 620 nm and 665 nm" is two filters, "between 530 and 560 nm" one band
            values += [float(resolve(v) or 0) for v in hit.alternatives]
    return [v for i, v in enumerate(values) if v and v not in values[:i]]


def luminescence_filters(drafts: list[Draft]) -> list[Draft]:
    """A luminescence read's stated wavelength is its emission filter, never a reference
    ("luminescence at 460 nm (donor) and 618 nm (acceptor)": one read through both filters,
    the first kept as ``emission_nm``, the others as ``extra_emission_nm``).  Reads the text
    states as steps of their own stay apart (:func:`~.read_passes.merge_reads`)."""
    for draft in drafts:
        step = draft.step
        if isinstance(step, ReadStep) and step.mode == "fluorescence":
            _more_emissions(step, draft.clause)
            continue
        if not isinstance(step, ReadStep) or step.mode != "luminescence" or step.count > 1:
            continue
        emissions = _emissions(step, draft.clause)
        if not emissions or step.emission_nm not in (None, emissions[0]):
            continue
        if step.emission_nm is None:
            step.emission_nm, step.reference_nm = emissions[0], []
        step.extra_emission_nm = emissions[1:]
    return drafts


def _more_emissions(step: ReadStep, clause: str) -> None:
    """"excitation 337 nm, emission 620 and 665 nm" (HTRF, TR-FRET): the read keeps its first
    filter as ``emission_nm`` and the others, which the ratio needs, as
    ``extra_emission_nm``: every output names them all."""
    emissions = _emissions(step, clause)
    if step.emission_nm is None or len(emissions) < 2 or emissions[0] != step.emission_nm:
        return
    step.extra_emission_nm = emissions[1:]
