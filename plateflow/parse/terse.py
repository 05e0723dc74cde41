"""Lab-note shorthand (separators, "@", "w/", checkboxes) rewritten as plain words."""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re


def terse_to_prose(text: str) -> str:
    """Lab-note shorthand as plain words: separators, "@", "w/", checkboxes, leading "+"."""
    if text.lstrip().startswith("["):
        text = re.sub(r"^\s*\[[ xX✓✔-]?\]\s*", "", text)
    if any(mark in text for mark in ("·", "•", "|", "->", "→", "=>", "--", "—", "–")):
        text = _SEPARATORS.sub(", ", text)
    if "@" in text:
        text = re.sub(r"\s+@\s*", " at ", text)
    if "w/" in text:
        text = re.sub(r"\bw/\s*", "with ", text)
    if text.lstrip().startswith("+"):
        text = re.sub(r"^\s*\+\s*(?=\d)", "add ", text)
    if "dupl" in text:
        text = re.sub(r"\bdupl\.?(?=\s|,|$)", "in duplicate", text)
    return text.strip(" ,")


_SEPARATORS = lazy_re(r"\s+(?:·|•|\||->|→|=>|--)\s*|(?<!\d)\s+[—–]\s+(?!\d)")
