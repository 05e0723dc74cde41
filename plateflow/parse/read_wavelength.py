"""A read whose step names no wavelength takes the one the text states elsewhere.

Robot texts often describe the measurement once ("... a signal measured on a microplate
reader at 450 nm") and later only say "move the plate to the reader". When the whole text
names exactly one absorbance wavelength, that is the read's; with none or several, the
read keeps its warning and the compiler asks for it.
"""

from __future__ import annotations

from plateflow.model.protocol import ReadStep
from plateflow.model.quantities import resolve
from plateflow.parse.context import Draft
from plateflow.parse.quantities import find_wavelengths


def fill_read_wavelengths(drafts: list[Draft], text: str) -> None:
    """Give each absorbance read without a wavelength the text's only one (with a warning)."""
    missing = [d.step for d in drafts if isinstance(d.step, ReadStep)
               and d.step.mode == "absorbance" and d.step.wavelength_nm is None
               and d.step.excitation_nm is None and d.step.emission_nm is None]
    if not missing:
        return
    stated = {float(resolve(w.value) or 0) for w in find_wavelengths(text) if w.role == ""}
    if len(stated) != 1:
        return
    wavelength = stated.pop()
    for step in missing:
        step.wavelength_nm = wavelength
        step.warnings = [w for w in step.warnings if not w.startswith("no read wavelength")]
        step.warnings.append(f"no wavelength in this step: using {wavelength:g} nm, the only "
                             "read wavelength the text states")
