"""The three outcomes of a translation, defined once for every part of plateflow.

* ``VERIFIED``: the physics and the assay checks pass and nothing in the text is
  unaccounted for; the run may be released to a robot.
* ``NEEDS_REVIEW``: no error, but warnings a person must read; releasing it needs an
  explicit acknowledgement of each warning.
* ``REFUSED``: at least one error; never released.

The release rules, ``plateflow translate`` (console and exit code), the run store,
the web review and the export headers all use this enum.
"""

from __future__ import annotations

from collections.abc import Iterable
from enum import StrEnum


class Outcome(StrEnum):
    """What a translation's verification concluded (stored as the lower-case value)."""

    VERIFIED = "verified"
    NEEDS_REVIEW = "needs_review"
    REFUSED = "refused"

    @property
    def label(self) -> str:
        """How people see it: ``VERIFIED``, ``NEEDS REVIEW``, ``REFUSED``."""
        return self.value.replace("_", " ").upper()

    @property
    def exit_code(self) -> int:
        """``plateflow translate``'s exit status: 0 verified, 3 needs review, 1 refused."""
        return {Outcome.VERIFIED: 0, Outcome.NEEDS_REVIEW: 3, Outcome.REFUSED: 1}[self]

    @classmethod
    def from_severities(cls, severities: Iterable[str]) -> Outcome:
        """REFUSED with any error, NEEDS_REVIEW with only warnings, else VERIFIED."""
        seen = set(severities)
        if "error" in seen:
            return cls.REFUSED
        if "warning" in seen:
            return cls.NEEDS_REVIEW
        return cls.VERIFIED

    @classmethod
    def parse(cls, value: str | None) -> Outcome | None:
        """An outcome from its stored value or label (None for None or unknown text)."""
        if value is None:
            return None
        key = value.strip().lower().replace(" ", "_")
        try:
            return cls(key)
        except ValueError:
            return None
