"""Builders of the waits: one incubation or shaking clause -> an incubate or shake step.

The clause's time (the first of written alternatives: "2-4 h at RT or overnight at 4 °C"),
temperature, shaking speed, cover and darkness fill the step; what the text does not
state stays unset with a warning.  A shake of five minutes or more is an incubation on
the shaker.  The other builders are in :mod:`plateflow.parse.steps`, which re-exports these.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import IncubateStep, ShakeStep
from plateflow.model.quantities import resolve
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import (
    find_durations,
    find_speeds,
    find_temperatures,
    overnight_or_hours,
)

LONG_SHAKE_S = 300.0
"""A shake of five minutes or more is an incubation on the shaker (benchmark convention)."""


SHAKING = lazy_re(r"shak|agitat|rotat|orbital|rocking|rocker|\bplatform\b|\bmixing\b", re.I)


DARK = lazy_re(r"\bdark\b|(?:protect|shield)\w*\s+(?:(?:the|your|it|them)\s+"
                  r"(?:(?:micro)?plates?\s+|wells?\s+|strips?\s+)?)?from\s+(?:the\s+)?light|"
                  r"away\s+from\s+light|"
                  r"\bin\s+(?:aluminium\s+|aluminum\s+|tin\s+)?foil\b|foil[- ]?(?:wrapped|covered)|"
                  r"(?:wrapped|covered)\s+(?:in|with)\s+(?:aluminium\s+|aluminum\s+|tin\s+)?foil|"
                  # "cover the plate with foil", "wrap it in aluminium foil" (a sealing foil
                  # is a lid: its word comes between)
                  r"\b(?:cover|wrap)\w*\s+(?:(?:the|your|it|them)\s+)?(?:(?:micro)?plates?\s+)?"
                  r"(?:in|with)\s+(?:aluminium\s+|aluminum\s+|tin\s+)?foil\b|"
                  r"light[- ](?:protected|tight|proof)|"
                  r"\bno\s+light\b|\blight\s+excluded\b|\bexclud\w*\s+(?:the\s+)?light\b|"
                  r"\bavoid\w*\s+(?:exposure\s+to\s+)?(?:the\s+)?light\b|\bout\s+of\s+"
                  r"(?:the\s+)?light\b", re.I)
"""Words that put an incubation in the dark (also "keep dark", "foil-wrapped")."""


NOT_DARK = lazy_re(
    r"\b(?:no\s+need|not\s+necessary|need\s+not|needn't|don't|do\s+not|without)\b[^.;]{0,25}"
    r"(?:dark|light|foil)", re.I)
"""'no need to keep it in the dark': the darkness words are negated."""


LID_FILM = r"(?:adhesive|sealing|sealer|seal|cover)\s+(?:plate\s+)?(?:strip|tape|film|foil)s?"
"""A lid named as a strip, tape or film ("an adhesive strip", "a sealing film"); one phrase for
the incubation's cover, the lid verbs (read_plate_ops) and a lid said alone (read_implicit)."""

_COVER = lazy_re(rf"\b(?:cover|covered|seal|sealed|sealer|lid|lidded|{LID_FILM})\b",
                    re.I)


_UNCOVERED = lazy_re(r"\buncovered\b|\bwithout\s+(?:a\s+|the\s+)?(?:lid|cover|seal)", re.I)


_ALTERNATIVE = lazy_re(
    r"\s+or\s+(?=(?:at|for|overnight|\d|room|rt\b|on\b|in\s+the|alternatively|ambient))", re.I)


_SHAKER_MODULE = lazy_re(r"\bheater[\s-]?shaker(?:\s+module)?\b", re.I)
"""The robot's module by its name: the plate sits there; it shakes only when shaking is said."""


def says_shaking(text: str) -> bool:
    """``text`` says the plate shakes: a shaking word beyond a module's name, or a speed
    ("on the Heater-Shaker at 25 °C for 5 min" is a place; "... at 500 rpm" shakes)."""
    if not SHAKING.search(text):
        return False
    if "haker" in text and _SHAKER_MODULE.search(text) and not find_speeds(text):
        return bool(SHAKING.search(_SHAKER_MODULE.sub(" ", text)))
    return True


_UNTIL = lazy_re(r"\s+(?:or\s+)?until\b.*$", re.I)


def _truncate_alternatives(clause: str) -> str:
    """Keep the first of "2-4 hours at RT or overnight at 4 °C" and drop "until ..."."""
    clause = _UNTIL.sub("", clause)
    match = _ALTERNATIVE.search(clause)
    if match and (find_durations(clause[:match.start()])
                  or find_temperatures(clause[:match.start()])):
        return clause[:match.start()]
    return clause


def build_incubate(clause: str, shaken: bool = False) -> IncubateStep:
    """Wait: duration, temperature, shaking speed, cover and darkness as the clause states."""
    text = _truncate_alternatives(clause)
    warnings: list[str] = []
    duration = overnight_or_hours(find_durations(text))
    until = _UNTIL.search(clause)
    if duration is None and until:
        # "until colour develops, max 30 min (about 15-20 min)": the robot cannot watch the
        # colour, so the time the condition comes with is the wait (the first one given)
        duration = overnight_or_hours(find_durations(until.group(0)))
        if duration is not None:
            warnings.append(f"the text waits {until.group(0).strip()[:60]!r}: the robot "
                            f"waits the time it gives ({duration.text})")
    temperatures = find_temperatures(text, bare_at=True)
    temperature = temperatures[0] if temperatures else None
    if temperature and temperature.alternatives:
        warnings.append(f"the text gives alternative temperatures; using {temperature.text}")
    speed = None
    if (shaken or says_shaking(text) or find_speeds(text)) and not re.search(
            r"\b(?:no|without|not)\s+(?:\w+\s+)?(?:shak|agitat|mixing)", text, re.I):
        speeds = find_speeds(text)
        speed = speeds[0].value if speeds else None
        if speed is None:
            warnings.append("shaking speed not stated; the robot will need one (rpm)")
    if duration is None:
        warnings.append("no incubation time stated")
    elif duration.alternatives:
        warnings.append(f"the text gives alternative times; using {duration.text}")
    return IncubateStep(
        duration_s=duration.value if duration else None,
        temperature_c=temperature.value if temperature else None,
        shake_rpm=speed,
        covered=False if _UNCOVERED.search(text) else True if _COVER.search(text) else None,
        dark=bool(DARK.search(text)) and not NOT_DARK.search(text),
        warnings=warnings,
    )


def build_shake(clause: str, resuspend: bool = False) -> ShakeStep | IncubateStep:
    """Mix on the shaker; five minutes or more is an incubation with shaking.

    ``resuspend``: the shaking brings beads or cells back into suspension ("resuspend the
    beads on a plate shaker for 5 min" before a read); that is a mix whatever its length,
    unless the text gives it a temperature.
    """
    duration = overnight_or_hours(find_durations(_truncate_alternatives(clause)))
    speeds = find_speeds(clause)
    seconds = (resolve(duration.value) or 0) if duration is not None else 0
    mix = resuspend and seconds < 3600 and not find_temperatures(clause)  # an hour: a wait
    if duration is not None and seconds >= LONG_SHAKE_S and not mix:
        step = build_incubate(clause, shaken=True)
        step.warnings = [w for w in step.warnings if not w.startswith("shaking speed")]
        return step
    return ShakeStep(duration_s=duration.value if duration else None,
                     speed_rpm=speeds[0].value if speeds else None)
