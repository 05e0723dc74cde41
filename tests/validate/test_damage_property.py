"""Property: a correct translation, damaged at random, is never VERIFIED."""

from __future__ import annotations

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from verify_cases import GOOD, sample_layout  # noqa: E402

from plateflow.compile import compile_protocol  # noqa: E402
from plateflow.errors import InputError  # noqa: E402
from plateflow.model.outcome import Outcome  # noqa: E402
from plateflow.model.platform import load_platform  # noqa: E402
from plateflow.parse import parse_protocol  # noqa: E402
from plateflow.simulate import simulate  # noqa: E402
from plateflow.validate.subject import Subject  # noqa: E402
from plateflow.validate.symbolic import SymbolicValidator  # noqa: E402

PLATFORM = load_platform("bioforge")
VALIDATOR = SymbolicValidator(PLATFORM)


def _no_reference(text: str):  # noqa: ANN202
    raise InputError("no offline reference")


# Without the offline parse as reference: the raw-text accounting, the layout and the
# assay checks alone must catch every damage (the parser cannot vouch for itself).
RAW_VALIDATOR = SymbolicValidator(PLATFORM, reference=_no_reference)


WARM = GOOD.replace("5. Incubate for 1 hour at room temperature.",
                    "5. Incubate for 1 hour at 37 °C on a shaker at 500 rpm.")
TEXTS = {"room": GOOD, "warm": WARM}


def outcome_of(protocol, text: str = GOOD,  # noqa: ANN001
               validator: SymbolicValidator = VALIDATOR) -> Outcome:
    layout = sample_layout()
    try:
        sequence = compile_protocol(protocol, layout, PLATFORM)
    except Exception:  # the compiler refuses it: certainly not VERIFIED
        return Outcome.REFUSED
    simulation = simulate(sequence, PLATFORM)
    verdict = validator.validate(Subject(text=text, layout=layout, protocol=protocol,
                                         sequence=sequence, simulation=simulation))
    return Outcome.from_severities(f.severity for f in verdict.findings)


def _damages(protocol):  # noqa: ANN001, ANN202
    steps = protocol.instrument
    out = []
    for i in range(len(steps)):
        out.append(("drop", i))
    for i, s in enumerate(steps):
        if s.op == "read":
            out.append(("wavelength", i))
        if s.op == "wash":
            out.append(("unwash", i))
        if s.op == "incubate" and isinstance(s.temperature_c, float):
            out.append(("unheated", i))  # the qualifier "at 37 °C" ignored
        if s.op == "incubate" and s.shake_rpm is not None:
            out.append(("static", i))  # the qualifier "on a shaker at 500 rpm" ignored
    return out


PROTOCOLS = {name: parse_protocol(text) for name, text in TEXTS.items()}
DAMAGES = [(name, *d) for name, p in PROTOCOLS.items() for d in _damages(p)]


@pytest.mark.parametrize("name", sorted(TEXTS))
@pytest.mark.parametrize("validator", [VALIDATOR, RAW_VALIDATOR], ids=["reference", "raw"])
def test_the_undamaged_translations_are_verified(name: str, validator) -> None:  # noqa: ANN001
    assert outcome_of(PROTOCOLS[name], TEXTS[name], validator) is Outcome.VERIFIED


def test_every_kind_of_damage_is_drawn() -> None:
    assert {d[1] for d in DAMAGES} == {"drop", "wavelength", "unwash", "unheated", "static"}


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(DAMAGES), st.sampled_from([405.0, 490.0, 562.0, 595.0, 650.0]),
       st.sampled_from([VALIDATOR, RAW_VALIDATOR]))
def test_damaged_translations_are_never_verified(damage, wavelength: float,  # noqa: ANN001
                                                 validator) -> None:  # noqa: ANN001
    name, kind, index = damage
    protocol = PROTOCOLS[name].model_copy(deep=True)
    steps = protocol.instrument
    if kind in ("drop", "unwash"):
        del steps[index]
    elif kind == "wavelength":
        steps[index].wavelength_nm = wavelength
    elif kind == "unheated":
        steps[index].temperature_c = None
    elif kind == "static":
        steps[index].shake_rpm = None
    assert outcome_of(protocol, TEXTS[name], validator) is not Outcome.VERIFIED, \
        (name, kind, index, validator.reference(TEXTS[name]) is None)
