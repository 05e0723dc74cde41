"""The binding layers of an ELISA, in their order (checks ``assay.layer_order`` and
``assay.substrate_enzyme``).

A sandwich ELISA builds its signal layer on layer: the analyte binds the capture
antibody, the detection antibody binds the analyte, the enzyme label binds (or is) the
detection antibody, and the substrate shows the enzyme.  A layer that is bound and washed
before the one it needs has nothing to hold on to; a substrate with no enzyme layer
before it shows nothing.  Both runs would pass every volume and time check and still
give a blank plate, so they are refused here.

Layers come from words in the reagent's name (``assays/roles.yaml`` ``layers:``) and, for
a detection reagent, from its source line: "Detection antibody (HRP-labelled)" carries
the enzyme, "Det Ab (biotin, 1:60)" needs a streptavidin layer after it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from plateflow.assays import layer_words, mentions_any, reagent_layer
from plateflow.validate.assay_steps import assay_finding
from plateflow.validate.assay_steps import step_label as _label
from plateflow.validate.findings import Finding, Severity

_RANK = {"analyte": 0, "detection": 1, "enzyme": 2}
EMPTYING_OPS = ("wash", "remove")


def _finding(check: str, step: Any, index: int, message: str, fix: str,
             severity: Severity = "error") -> Finding:
    return assay_finding(check, "execution_order", step, index, message, fix, severity)


def _line_text(step: Any) -> str:
    span = getattr(step, "span", None)
    return getattr(span, "text", "") or ""


def step_layer(step: Any) -> str:
    """The layer a dispense adds (enzyme, detection, analyte) or ''."""
    if step.op != "dispense":
        return ""
    if getattr(step, "from_layout", False):
        return "analyte"
    layer = reagent_layer(getattr(step, "reagent", "") or "")
    if layer in ("detection", "avidin") and mentions_any(_line_text(step),
                                                         layer_words()["enzyme"]):
        return "enzyme"  # "detection antibody (HRP-conjugated)": the label is in the line
    return layer


def _labelled_in_line(step: Any) -> bool:
    """A dispense whose line names an enzyme label, whatever the liquid is called ("Antibody
    Cocktail (capture antibody + HRP-conjugated detector antibody)")."""
    return step.op == "dispense" and mentions_any(_line_text(step), layer_words()["enzyme"])


def _biotin_only(step: Any) -> bool:
    """A detection reagent whose name or line says biotin: no enzyme of its own."""
    words = layer_words()
    return step_layer(step) == "detection" and (
        mentions_any(getattr(step, "reagent", "") or "", words["biotin"])
        or mentions_any(_line_text(step), words["biotin"]))


def check_layer_order(steps: Sequence[Any]) -> list[Finding]:
    """A layer bound and washed before the layer it binds to."""
    layers = [step_layer(s) for s in steps]
    for i, earlier in enumerate(layers):
        if earlier not in _RANK:
            continue
        washed = False
        for j in range(i + 1, len(steps)):
            if steps[j].op in EMPTYING_OPS:
                washed = True
            later = layers[j]
            if washed and later in _RANK and _RANK[later] < _RANK[earlier]:
                return [_finding(
                    "layer_order", steps[i], i,
                    f"{_label(steps[i], i)} is bound and washed off before {later} "
                    f"{_label(steps[j], j)} is added: the {earlier} layer binds the {later} "
                    "layer, so it must come after it (analyte, then detection antibody, then "
                    "the enzyme label)",
                    f"put {_label(steps[i], i)} and its incubation after {_label(steps[j], j)} "
                    "and its wash in the text")]
    return []


def check_substrate_enzyme(steps: Sequence[Any]) -> list[Finding]:
    """An enzyme substrate needs an enzyme layer (or an enzyme-labelled reagent) before it."""
    substrates = layer_words()["enzyme_substrates"]
    for i, step in enumerate(steps):
        if step.op != "dispense" or not mentions_any(getattr(step, "reagent", "") or "",
                                                     substrates):
            continue
        before = steps[:i]
        if any(step_layer(s) in ("enzyme", "avidin") or _labelled_in_line(s) for s in before):
            return []
        biotin = next((j for j, s in enumerate(before) if _biotin_only(s)), None)
        if biotin is not None:
            return [_finding(
                "substrate_enzyme", step, i,
                f"{_label(step, i)} follows the biotinylated {_label(steps[biotin], biotin)} "
                "with no enzyme layer in between: biotin carries no enzyme, so the substrate "
                "shows nothing",
                "add the streptavidin-enzyme step (e.g. 'Add 100 µL streptavidin-HRP, "
                "incubate 20 min, wash') before the substrate")]
        return [_finding(
            "substrate_enzyme", step, i,
            f"{_label(step, i)} has no enzyme-labelled reagent (an HRP or AP conjugate, "
            "streptavidin-HRP) added before it: the substrate needs the enzyme bound in the wells",
            "add the conjugate step before the substrate, or name the reagent that carries the "
            "enzyme (e.g. 'HRP-conjugated detection antibody')", "warning")]
    return []
