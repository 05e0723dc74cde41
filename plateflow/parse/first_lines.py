"""A text's first line is its title or the first line of its prose: :func:`prose_line`
tells, from the line and the one after it."""

from __future__ import annotations

from plateflow.parse.verbs import clause_verb


def prose_line(body: str, following: str | None) -> bool:
    """A first line that is prose, not a title: its sentence runs on into the next line, which
    goes on in lower case ("Cells were kept in plate T. 20 µL of medium were" / "removed
    from each well ..."); a line ending in a bracket is prose only when it says what was
    done ("Glucose was measured by the GOD-POD method (Trinder)" / "with ..."), for a title
    too may end in one ("IL-6 ELISA (96 tests)")."""
    stripped = body.strip()
    nxt = (following or "").strip()
    if not nxt or not nxt[:1].islower() or stripped.endswith((".", ":", "!", "?")):
        return False
    if stripped.endswith(")"):
        hit = clause_verb(stripped)
        return hit is not None and hit.form in ("passive", "subject")
    return True
