"""Property: a correct translation, damaged at random, is never VERIFIED."""

from __future__ import annotations

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from verify_cases import GOOD, sample_layout  # noqa: E402

from plateflow.compile import compile_protocol  # noqa: E402
from plateflow.model.outcome import Outcome  # noqa: E402
from plateflow.model.platform import load_platform  # noqa: E402
from plateflow.parse import parse_protocol  # noqa: E402
from plateflow.simulate import simulate  # noqa: E402
from plateflow.validate.subject import Subject  # noqa: E402
from plateflow.validate.symbolic import SymbolicValidator  # noqa: E402

PLATFORM = load_platform("bioforge")
VALIDATOR = SymbolicValidator(PLATFORM)


def outcome_of(protocol) -> Outcome:  # noqa: ANN001
    layout = sample_layout()
    try:
        sequence = compile_protocol(protocol, layout, PLATFORM)
    except Exception:  # the compiler refuses it: certainly not VERIFIED
        return Outcome.REFUSED
    simulation = simulate(sequence, PLATFORM)
    verdict = VALIDATOR.validate(Subject(text=GOOD, layout=layout, protocol=protocol,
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
        if s.op == "incubate" and s.temperature_c is not None:
            out.append(("room", i))
    return out


GOOD_PROTOCOL = parse_protocol(GOOD)
DAMAGES = _damages(GOOD_PROTOCOL)


def test_the_undamaged_translation_is_verified() -> None:
    assert outcome_of(GOOD_PROTOCOL) is Outcome.VERIFIED


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(DAMAGES), st.sampled_from([405.0, 490.0, 562.0, 595.0, 650.0]))
def test_damaged_translations_are_never_verified(damage, wavelength: float) -> None:  # noqa: ANN001
    kind, index = damage
    protocol = GOOD_PROTOCOL.model_copy(deep=True)
    steps = protocol.instrument
    if kind in ("drop", "unwash"):
        del steps[index]
    elif kind == "wavelength":
        steps[index].wavelength_nm = wavelength
    elif kind == "room":
        steps[index].temperature_c = None
    assert outcome_of(protocol) is not Outcome.VERIFIED, (kind, index)
