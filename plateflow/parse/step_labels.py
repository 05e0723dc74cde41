"""A worksheet's step labels look like wells: "every well you used in B1 and B2 (A1-B7, C1-D4)".

Course worksheets and some SOPs label their steps with a part letter and a number ("A1.",
"B3."), and then cite them: "the wells used in B1 and B2", "as in A3", "see B6".  Read as
wells, "B1 and B2" became the target of the step.  :func:`cite_step_labels` writes each
cited label that is one of the text's own step labels as ``step_B1``, which no well reader
takes for a well; the wells the step names itself ("(A1-B7, C1-D4)") stay its target.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_LABEL = lazy_re(r"[A-Z]\d{1,2}")
_CITED = lazy_re(r"\b(?P<lead>in|from|of|see|as\s+in|steps?|after|before|than)\s+"
                 r"(?P<labels>[A-Z]\d{1,2}(?:\s*(?:,|and|or|&)\s*[A-Z]\d{1,2})*)\b(?![-–:])")


def step_labels(marks: list[str]) -> frozenset[str]:
    """The text's step labels of a part letter and a number ("B3." -> "B3"), when it has
    two or more of them (one such mark may be a well's line)."""
    labels = {m.rstrip(".") for m in marks if _LABEL.fullmatch(m.rstrip("."))}
    return frozenset(labels) if len(labels) >= 2 else frozenset()


def cite_step_labels(text: str, labels: frozenset[str]) -> str:
    """``text`` with each cited step label written ``step_B1`` (module doc)."""
    if not labels:
        return text

    def cite(match: re.Match[str]) -> str:
        cited = match.group("labels")
        found = _LABEL.findall(cited)
        if not all(label in labels for label in found):
            return match.group(0)
        return match.group("lead") + " " + _LABEL.sub(lambda m: f"step_{m.group(0)}", cited)

    return _CITED.sub(cite, text)
