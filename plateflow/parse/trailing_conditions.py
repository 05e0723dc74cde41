"""A clause after a semicolon that runs only on a condition is not executed.

"The colour turns yellow; if it looks green or uneven, tap again", "Tap the plate; if bubbles
remain, tap again": the second clause is what the person does when they see something the
robot cannot see.  A sentence that opens with "If ..." is already a remark the run does not
execute (with a warning that says so); this does the same for the clause after a semicolon.
"""

from __future__ import annotations

import re
from typing import Any

from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import lazy_re

_CONDITION = lazy_re(r"^\s*(?:if|unless|in\s+case|should\s+(?:it|the|you|there)|otherwise)\b",
                     re.I)
"""The opening of a clause that runs only on a condition ("if bubbles remain, tap again")."""


def without_trailing_condition(ctx: ParseContext, text: str, line: int) -> str:
    """``text`` up to the first semicolon clause that runs on a condition (module doc); a
    warning names what was left out."""
    if ";" not in text:
        return text
    head, _, tail = text.partition(";")
    while tail:
        piece, _, rest = tail.partition(";")
        if _CONDITION.match(piece):
            said = " ".join(piece.split())
            said = said if len(said) <= 90 else said[:89] + "…"
            ctx.warn(f"line {line}: conditional or optional remark not executed: '{said}'")
            return head.rstrip() + "."
        head, tail = f"{head};{piece}", rest
    return text


_OPTIONAL_BRACKET = lazy_re(
    r"[(\[](?![^()\[\]]*\b(?:always|recommended|advised|strongly)\b)"
    r"[^()\[\]]{0,40}\b(?:optional|if\s+time\s+permits|only\s+if)\b[^()\[\]]{0,40}[)\]]\W*",
    re.I)
"""A bracket that makes a list item optional: "(Only if time permits - optional)"."""


def marks_optional(raw: str) -> bool:
    """A sentence that is only a bracket making its list item optional ("(optional)")."""
    stripped = raw.strip()
    return stripped[:1] in ("(", "[") and bool(_OPTIONAL_BRACKET.fullmatch(stripped))


def optional_item(state: Any, block: int, line: int, text: str) -> str:
    """``text`` marked "Optional:" when a bracket alone before it in the same list item made
    the item optional ("B7. (Only if time permits) Read the plate again ..."), so that it is
    not executed, with a warning; ``state`` (the reader) remembers the bracket's block
    (:func:`marks_optional`)."""
    if getattr(state, "optional_block", None) != block:
        return text
    ctx = state.ctx
    said = " ".join(text.split())
    ctx.warn(f"line {line}: optional step not executed: "
             f"'{said if len(said) <= 90 else said[:89] + '…'}'")
    return "Optional: " + text
