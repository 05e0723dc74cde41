"""Assay logic: the checks a lab scientist applies to the order and values of the steps.

The family (``plateflow/assays/*.yaml``) says which checks apply and which ranges of
temperature, time and speed are plausible; ``chemistry.yaml`` says which read each
detection chemistry needs; ``roles.yaml`` tells a stop from a substrate from a binding
reagent.  Every finding carries its check id (``assay.<id>``, listed in
``docs/verification.md``), the 1-based step number, the source line and a fix that says
what to change in the protocol text.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

from plateflow.assays import Family, mentions, reagent_role, recognised_chemistries
from plateflow.model.protocol import StructuredProtocol
from plateflow.model.quantities import Range, resolve
from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.validate.assay_layers import (
    EMPTYING_OPS,
    check_layer_order,
    check_substrate_enzyme,
)
from plateflow.validate.assay_order import check_role_order
from plateflow.validate.assay_steps import assay_finding as _finding
from plateflow.validate.assay_steps import step_label as _label
from plateflow.validate.findings import Finding

_READ_WORDS = re_compile(
    r"\b\d{3}\s*nm\b|absorbance|optical density|\bOD\s*\d|\bread(?:ing)?\s+(?:the|at|it|plate)\b"
    r"|fluorescen|luminescen|\bRLU\b", re.I)
LIQUID_OPS = ("dispense", "transfer", "wash", "remove")
MIN_STOKES_NM = 20
"""A reader separates emission from excitation light only this far apart (filters and
monochromators alike); below it the read measures the lamp."""


def role_of(step: Any) -> str:
    """The assay role of a step's liquid: wash/stop/substrate/block/coat/binding or ''."""
    if step.op == "wash":
        return "wash"
    if step.op not in ("dispense", "transfer"):
        return ""
    if step.op == "dispense" and getattr(step, "from_layout", False):
        return "binding"
    return reagent_role(getattr(step, "reagent", "") or "")


def _substrates(steps: Sequence[Any]) -> list[tuple[int, Any]]:
    """The substrate additions of a run, with their indices."""
    return [(i, s) for i, s in enumerate(steps)
            if s.op == "dispense" and role_of(s) == "substrate"]


class AssayChecks:
    """Runs the family's checks on one structured protocol."""

    def __init__(self, family: Family, text: str) -> None:
        self.family, self.text = family, text
        self.chemistries = recognised_chemistries(text)

    def run(self, protocol: StructuredProtocol) -> list[Finding]:
        steps = list(protocol.instrument)
        findings: list[Finding] = []
        for check in self.family.checks:
            method = getattr(self, f"check_{check}", None)
            if method is not None:
                findings += method(steps)
        return findings

    # -- reads ------------------------------------------------------------------------
    def _text_wants_read(self) -> bool:
        """The text describes a measurement (a wavelength, 'read the plate', 'OD450' ...)."""
        return _READ_WORDS.search(self.text) is not None

    def check_read_present(self, steps: Sequence[Any]) -> list[Finding]:
        if any(s.op == "read" for s in steps) or not steps:
            return []
        stated = self._text_wants_read()
        return [_finding(
            "read_present", "completeness", None, None,
            f"a {self.family.name} ends in a plate read, but the run has no read step"
            + (" although the text describes one" if stated else ""),
            "write the read as an instruction on its own line, e.g. 'Read the absorbance at "
            "450 nm', or give --assay if this is not that kind of assay",
            "error" if stated else "warning")]

    def check_read_last(self, steps: Sequence[Any]) -> list[Finding]:
        reads = [i for i, s in enumerate(steps) if s.op == "read"]
        if not reads:
            return []
        last = reads[-1]
        out = []
        for i in range(last + 1, len(steps)):
            step = steps[i]
            if step.op not in LIQUID_OPS:
                continue
            role = role_of(step)
            severe = role in ("stop", "substrate") or step.op in EMPTYING_OPS
            out.append(_finding(
                "read_last", "execution_order", step, i,
                f"{_label(step, i)} comes after the last read (step [{last + 1}]): its effect "
                "is never measured", "move the read after this step in the text, or remove the "
                "step if it is clean-up after the measurement", "error" if severe else "warning"))
        return out

    def check_read_needs_liquid(self, steps: Sequence[Any]) -> list[Finding]:
        """A read of emptied wells measures nothing: something must be added after the
        last wash or removal that comes before the read."""
        out = []
        emptied: int | None = None
        for i, step in enumerate(steps):
            if step.op in EMPTYING_OPS and not _series_surplus(steps, i):
                emptied = i
            elif step.op in ("dispense", "transfer"):
                emptied = None
            elif step.op == "read" and emptied is not None:
                out.append(_finding(
                    "read_needs_liquid", "execution_order", steps[emptied], emptied,
                    f"{_label(steps[emptied], emptied)} empties the wells and nothing is added "
                    f"before the read of step [{i + 1}]",
                    "remove the emptying step before the read, or state what is added after "
                    "it (e.g. the substrate or the solubilising solution)"))
                emptied = None
        return out

    def check_incubation_present(self, steps: Sequence[Any]) -> list[Finding]:
        """An assay of the family develops over time: at least one incubation."""
        if not steps or any(s.op == "incubate" for s in steps):
            return []
        return [_finding(
            "incubation_present", "completeness", None, None,
            f"a {self.family.name} needs at least one incubation, and the run has none",
            "state the incubation (time and temperature) as its own instruction, e.g. "
            "'Incubate 30 minutes at 37 °C'")]

    # -- substrate, stop, read ---------------------------------------------------------
    def check_substrate_then_stop_or_read(self, steps: Sequence[Any]) -> list[Finding]:
        out = []
        for i, step in _substrates(steps):
            for j in range(i + 1, len(steps)):
                nxt = steps[j]
                if nxt.op == "read" or role_of(nxt) == "stop":
                    break
                if nxt.op in EMPTYING_OPS:
                    out.append(_finding(
                        "substrate_then_stop_or_read", "execution_order", nxt, j,
                        f"{_label(nxt, j)} empties the wells after the substrate of step "
                        f"[{i + 1}] and before any stop or read: the colour is thrown away",
                        "put the stop and the read right after the substrate incubation"))
                    break
            else:
                if any(s.op == "read" for s in steps):
                    continue
                out.append(_finding(
                    "substrate_then_stop_or_read", "completeness", step, i,
                    f"the substrate of {_label(step, i)} is followed by neither a stop nor a "
                    "read", "add the stop solution and the read to the text",
                    "warning"))
        return out

    def check_substrate_develops(self, steps: Sequence[Any]) -> list[Finding]:
        """A substrate needs time in the wells before its stop or read (an incubation or a
        shake in between); a kinetic read from the start times the reaction itself."""
        out = []
        for i, _ in _substrates(steps):
            for j in range(i + 1, len(steps)):
                nxt = steps[j]
                if nxt.op in ("incubate", "shake") or (
                        nxt.op == "read" and (getattr(nxt, "count", 1) or 1) > 1):
                    break
                if nxt.op == "read" or role_of(nxt) == "stop":
                    out.append(_finding(
                        "substrate_develops", "execution_order", nxt, j,
                        f"{_label(nxt, j)} comes right after the substrate of step [{i + 1}] "
                        "with no time for it to develop", "state the substrate's incubation "
                        "(time, temperature) between its addition and the stop or read",
                        "warning"))
                    break
        return out

    def check_stop_read_no_empty(self, steps: Sequence[Any]) -> list[Finding]:
        out = []
        for i, step in enumerate(steps):
            if role_of(step) != "stop" or step.op != "dispense":
                continue
            for j in range(i + 1, len(steps)):
                nxt = steps[j]
                if nxt.op == "read":
                    break
                if nxt.op in EMPTYING_OPS or (nxt.op == "transfer"):
                    out.append(_finding(
                        "stop_read_no_empty", "execution_order", nxt, j,
                        f"{_label(nxt, j)} empties or moves the wells between the stop "
                        f"(step [{i + 1}]) and the read", "read the plate right after the "
                        "stop; nothing may empty the wells in between"))
                    break
        return out

    def check_role_order(self, steps: Sequence[Any]) -> list[Finding]:
        """ "A must follow B" (``roles.yaml`` ``order:``): stop after substrate, ..."""
        return check_role_order(self.family, steps, role_of)

    # -- binding layers ----------------------------------------------------------------
    def check_layer_order(self, steps: Sequence[Any]) -> list[Finding]:
        """A layer bound and washed before the one it binds (``assay_layers``)."""
        return check_layer_order(steps)

    def check_substrate_enzyme(self, steps: Sequence[Any]) -> list[Finding]:
        """An enzyme substrate with no enzyme layer before it (``assay_layers``)."""
        return check_substrate_enzyme(steps)

    def check_binding_incubation(self, steps: Sequence[Any]) -> list[Finding]:
        if not self.family.layers:
            return []
        out = []
        for i, step in enumerate(steps):
            if step.op != "dispense" or role_of(step) not in ("binding", "coat", "block"):
                continue
            for j in range(i + 1, len(steps)):
                nxt = steps[j]
                if nxt.op in ("incubate", "shake") or nxt.op == "read":
                    break
                if (nxt.op in EMPTYING_OPS and not _series_surplus(steps, j)) or \
                        role_of(nxt) in ("substrate", "stop"):
                    out.append(_finding(
                        "binding_incubation", "completeness", step, i,
                        f"{_label(step, i)} is not followed by an incubation before "
                        f"{_label(nxt, j)}: nothing has time to bind",
                        "state the incubation after this addition (time and temperature), "
                        "e.g. 'Incubate 1 hour at room temperature'"))
                    break
        return out

    def check_wash_between_layers(self, steps: Sequence[Any]) -> list[Finding]:
        if not self.family.layers:
            return []
        out = []
        layer: tuple[int, str] | None = None  # the last incubated binding layer
        pending: tuple[int, str] | None = None
        unwashed: tuple[int, str] | None = None  # ... emptied, perhaps, but never washed
        for i, step in enumerate(steps):
            role = role_of(step)
            if step.op in EMPTYING_OPS:
                if step.op == "wash":
                    unwashed = None
                layer = pending = None
                continue
            if step.op in ("incubate", "shake"):
                if pending is not None:
                    layer = unwashed = pending
                    pending = None
                continue
            if step.op != "dispense" or role not in ("binding", "coat", "block", "substrate"):
                continue
            if layer is None and role == "substrate" and unwashed is not None:
                # Emptying the wells leaves a film of the conjugate: the substrate would
                # develop on every well, bound or not.  Only a wash takes it away.
                out.append(_finding(
                    "wash_between_layers", "execution_order", step, i,
                    f"{_label(step, i)} follows the incubated layer of step [{unwashed[0] + 1}]"
                    " with the wells only emptied, never washed: the unbound enzyme left in "
                    "them develops with the substrate",
                    "state the wash before this addition, e.g. 'Aspirate and wash 4 times with "
                    "300 µL wash buffer'", "error"))
                unwashed = None
                continue
            if layer is not None:
                # One-step kits add the conjugate onto the incubated sample without a wash,
                # so only a substrate on an unwashed layer is certainly wrong.
                soft = role != "substrate"
                out.append(_finding(
                    "wash_between_layers", "execution_order", step, i,
                    f"{_label(step, i)} follows the incubated layer of step [{layer[0] + 1}] "
                    "with no wash in between: unbound reagent is carried into the next layer",
                    "state the wash before this addition, e.g. 'Wash 3 times with 300 µL wash "
                    "buffer'", "warning" if soft else "error"))
                layer = None
            if role != "substrate":
                pending = (i, role)
            unwashed = None
        return out

    # -- chemistry and wavelength --------------------------------------------------------
    def check_chemistry_wavelength(self, steps: Sequence[Any]) -> list[Finding]:
        if not self.chemistries:
            return []
        out = []
        stopped_before = False
        for i, step in enumerate(steps):
            if role_of(step) == "stop":
                stopped_before = True
            if step.op != "read" or step.mode != "absorbance":
                continue
            value = resolve(step.wavelength_nm)
            if value is None:
                continue
            state = stopped_before if any(c.stopped for c in self.chemistries) else None
            fits = [c for c in self.chemistries
                    if any(a <= value <= b for a, b in c.bands(state))]
            if fits:
                continue
            near = [c for c in self.chemistries if any(a <= value <= b for a, b in c.tolerated)]
            names = ", ".join(c.name for c in self.chemistries)
            wanted = "; ".join(
                f"{c.name}: " + " or ".join(f"{a:g}-{b:g} nm" if a != b else f"{a:g} nm"
                                            for a, b in c.bands(state))
                for c in self.chemistries if c.bands(state))
            where = " (after the stop)" if state else (" (no stop before it)"
                                                      if state is False else "")
            out.append(_finding(
                "chemistry_wavelength", "parameter_accuracy", step, i,
                f"the read at {value:g} nm{where} does not fit the detection chemistry in the "
                f"text ({names}); it needs {wanted}",
                "correct the wavelength in the text, or the stop/read order",
                "warning" if near else "error"))
        return out

    def check_read_light(self, steps: Sequence[Any]) -> list[Finding]:
        """Light a reader can measure: emission longer than excitation, a reference apart."""
        out = []
        for i, step in enumerate(steps):
            if step.op != "read":
                continue
            ex, em = step.excitation_nm, step.emission_nm
            # (fluorescence only: an Alpha read's 680 nm laser makes light at 615 nm, shorter
            # by design, through singlet oxygen, which the luminescence mode names)
            if step.mode == "fluorescence" and ex is not None and em is not None and \
                    em - ex < MIN_STOKES_NM:
                out.append(_finding(
                    "read_light", "parameter_accuracy", step, i,
                    f"the read excites at {ex:g} nm and measures emission at {em:g} nm: "
                    + ("fluorescence is emitted at a longer wavelength than it is excited at"
                       if em <= ex else f"the reader cannot separate emission {em - ex:g} nm "
                       "from the excitation light"),
                    "check the text: excitation is the shorter wavelength (e.g. 'Ex 485 nm / "
                    "Em 528 nm'), at least 20 nm apart" if em <= ex else
                    # a dye's own peaks are often this close (resorufin 571/585): the text is
                    # right, the reader needs settings it can separate
                    f"these may be the dye's peaks; state the reader's settings, at least "
                    f"{MIN_STOKES_NM} nm apart (e.g. 'Ex {em - MIN_STOKES_NM - 10:g} nm / Em "
                    f"{em:g} nm', or the kit's filter pair), or accept the warning where your "
                    "reader separates them",
                    "error" if em <= ex else "warning"))
            value = resolve(step.wavelength_nm) if step.mode == "absorbance" else None
            if value is not None and value in step.reference_nm:
                out.append(_finding(
                    "read_light", "parameter_accuracy", step, i,
                    f"the reference wavelength {value:g} nm is the measurement wavelength: "
                    "subtracting it leaves zero in every well",
                    "give the reference the kit names (e.g. 570 or 630 nm for TMB at 450 nm)"))
        return out

    # -- ranges --------------------------------------------------------------------------
    def check_ranges(self, steps: Sequence[Any]) -> list[Finding]:
        out = []
        fields = {"incubate": ("temperature_c", "duration_s", "shake_rpm"),
                  "shake": ("duration_s", "speed_rpm")}
        units = {"temperature_c": "°C", "duration_s": "s", "shake_rpm": "rpm", "speed_rpm": "rpm"}
        for i, step in enumerate(steps):
            for name in fields.get(step.op, ()):
                value = getattr(step, name, None)
                if value is None:
                    continue
                key = "shake_rpm" if name == "speed_rpm" else name
                bounds = self.family.ranges.get(key)
                if bounds is None:
                    continue
                low, high = bounds
                points = [value.min, value.max] if isinstance(value, Range) else [float(value)]
                if all(low <= p <= high for p in points):
                    continue
                shown = resolve(value)
                out.append(_finding(
                    "ranges", "parameter_accuracy", step, i,
                    f"{_label(step, i)}: {name} {shown:g} {units[name]} is outside what a "
                    f"{self.family.name} uses ({low:g} to {high:g} {units[name]})",
                    "check the value and its unit in the text, or give --assay if the family "
                    "is wrong"))
        return out

    def check_overnight_covered(self, steps: Sequence[Any]) -> list[Finding]:
        """'overnight' or a 4 °C incubation in a procedure line must become such a step."""
        out = []
        wants_long = any(mentions(line, "overnight") and any(
            mentions(line, v) for v in ("incubat", "leave", "keep", "coat", "store the plate"))
            for line in self.text.splitlines())
        if wants_long and not any(
                s.op == "incubate" and (resolve(s.duration_s) or 0) >= 6 * 3600 for s in steps):
            out.append(_finding(
                "overnight_covered", "completeness", None, None,
                "the text describes an overnight incubation but no step incubates for 6 hours "
                "or more", "write the overnight incubation as its own instruction, e.g. "
                "'Incubate overnight at 4 °C'", "warning"))
        return out


def _series_surplus(steps: Sequence[Any], index: int) -> bool:
    """ "Discard 100 µL from column 11" right after a serial transfer: the chain's surplus
    leaves its last wells, which keep the rest (no emptying of the plate)."""
    step, before = steps[index], steps[index - 1] if index else None
    return step.op == "remove" and step.volume_ul is not None and before is not None and \
        before.op == "transfer" and isinstance(step.target, list) and \
        set(step.target) <= set(before.targets)
