"""Robot pauses: "The robot pauses for 35 min for the user to incubate the plate".

A robot protocol hands the plate to a person by pausing; what the person does in that
time is the step.  :func:`pause_purpose` splits a pause's object into the purpose ("incubate
the plate with shaking") and the pause's own time ("for 35 minutes"), so the purpose is read
as a clause of its own with the pause's time.  A pause with a time and no purpose
("pause 10 min") is a wait; any other pause ("Pause point: ...") is no step.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_PERSON = r"(?:the\s+)?(?:user|operator|technician|scientist|person|you)s?"
_PURPOSE = lazy_re(
    rf"(?:,\s*)?\b(?:for\s+{_PERSON}\s+to|so\s+that\s+{_PERSON}\s+(?:can|may|could)|"
    rf"while\s+{_PERSON}|to\s+(?:let|allow)\s+{_PERSON}\s+(?:to\s+)?)\s+(?P<what>[^.;]+)",
    re.I)
_PLAIN_WAIT = lazy_re(r"^\s*(?:for\s+)?(?:about\s+|approximately\s+|~\s*)?\d", re.I)


_MESSAGE = lazy_re(
    r"\b(?:with|showing|displaying)\s+(?:the\s+|a\s+)?(?:message|prompt|comment|text|note)"
    r"\s*:?\s*[\"“'](?P<what>[^\"”]{3,300}?)\s*(?:and\s+(?:then\s+)?(?:resume|continue|press)\b"
    r"[^\"”]*)?[\"”']", re.I)
""" "pauses with the message "Move the plate to the reader (ex 485 / em 528) and resume"":
the message tells the person's step; resuming is the robot's."""


def pause_purpose(obj: str) -> tuple[str, str] | None:
    """``(purpose, time text)`` of a pause's object, or None when it names no purpose."""
    said = _MESSAGE.search(obj) if "message" in obj or "prompt" in obj else None
    if said is not None:
        return said.group("what").strip(" .,;"), ""
    match = _PURPOSE.search(obj)
    if match is None:
        return None
    return match.group("what").strip(), obj[:match.start()].strip(" ,")


def is_plain_wait(obj: str) -> bool:
    """ "pause for 10 min", "pause 2 h": the object starts with the pause's time."""
    return bool(_PLAIN_WAIT.match(obj))
