"""A read whose step names no wavelength takes the one the text states elsewhere.

Robot texts often describe the measurement once ("... a signal measured on a microplate
reader at 450 nm") and later only say "move the plate to the reader". When the whole text
names exactly one absorbance wavelength, that is the read's; with none or several, the
read keeps its warning and the compiler asks for it.  A run sheet that sets the reader up
once ("ex 440 / em 480, bottom, gain 1500") and then says "read ThT" reads fluorescence:
a read that names neither a wavelength nor its mode (or names fluorescence) takes the text's
one excitation and one emission wavelength first.
"""

from __future__ import annotations

from plateflow.model.protocol import ReadStep
from plateflow.model.quantities import resolve
from plateflow.parse.context import Draft
from plateflow.parse.quantities import find_wavelengths


def _fill_excitation_pair(drafts: list[Draft], text: str) -> None:
    """Give each read with no wavelength and no other mode the text's one ex/em pair."""
    missing = [d.step for d in drafts if isinstance(d.step, ReadStep)
               and (d.step.mode == "fluorescence" or not d.mode_named)
               and d.step.wavelength_nm is None and d.step.excitation_nm is None
               and d.step.emission_nm is None]
    if not missing or "m" not in text:
        return
    stated = find_wavelengths(text)
    pair = [{float(resolve(w.value) or 0) for w in stated if w.role == role}
            for role in ("excitation", "emission")]
    if any(len(values) != 1 for values in pair):
        return
    excitation, emission = (values.pop() for values in pair)
    for step in missing:
        step.mode, step.excitation_nm, step.emission_nm = "fluorescence", excitation, emission
        step.warnings = [w for w in step.warnings if not w.startswith("no read wavelength")]
        step.warnings.append(f"no wavelength in this step: reading fluorescence at ex "
                             f"{excitation:g} / em {emission:g} nm, the text's only pair")


def fill_read_wavelengths(drafts: list[Draft], text: str) -> None:
    """Give each read without a wavelength the text's only ex/em pair or absorbance
    wavelength (with a warning)."""
    _fill_excitation_pair(drafts, text)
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
