"""Assay order: "A must follow B" rules of ``assays/roles.yaml`` (check ``assay.role_order``).

A stop solution added before the substrate stops nothing; a substrate added before any
enzyme conjugate shows nothing.  Each rule names a step role and the role that must come
before it; a violation is a finding that names both steps (or says that no step of the
earlier role exists at all).  The roles are those of :func:`plateflow.assays.reagent_role`,
as :func:`plateflow.validate.assay.role_of` gives them; ``read`` is the read operation.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from plateflow.assays import Family, OrderRule, order_rules
from plateflow.validate.assay_steps import step_label as _label
from plateflow.validate.assay_steps import step_location
from plateflow.validate.findings import Finding

CHECK = "assay.role_order"


def _kind(step: Any, role_of: Callable[[Any], str]) -> str:
    return "read" if step.op == "read" else role_of(step)


def _applies(rule: OrderRule, family: Family) -> bool:
    return not rule.layers or (family.layers and family.samples_added)


def check_role_order(family: Family, steps: Sequence[Any],
                     role_of: Callable[[Any], str]) -> list[Finding]:
    """One finding per step that comes before the step its role must follow."""
    kinds = [_kind(s, role_of) for s in steps]
    out: list[Finding] = []
    for rule in order_rules():
        if not _applies(rule, family):
            continue
        for i, kind in enumerate(kinds):
            if kind != rule.step or steps[i].op not in ("dispense", "transfer", "read"):
                continue
            if rule.after in kinds[:i]:
                continue
            later = next((j for j in range(i + 1, len(steps)) if kinds[j] == rule.after), None)
            if later is not None:
                message = (f"{_label(steps[i], i)} comes before the {rule.after} of "
                           f"{_label(steps[later], later)}: {rule.why}")
                severity = rule.severity
            else:
                message = (f"{_label(steps[i], i)} has no {rule.after} step before it: "
                           f"{rule.why}")
                severity = rule.missing
            out.append(Finding(
                criterion="execution_order", check=CHECK, severity=severity,  # type: ignore[arg-type]
                location=step_location(steps[i], i),
                message=message, fix=rule.fix, source="assay"))
            break  # one finding per rule: the first step out of order
    return out
