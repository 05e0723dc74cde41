"""What the operator does meanwhile: "10 min at 37 °C while you finish the dilutions".

A "while you ..." clause after a step tells the person what to do in the meantime; it is no
part of the plate's step, and its verb ("finish", "prepare") made the verbless step before
it ("plate A to 37 deg for 10 min") read as that other action, which is no plate work.
:func:`strip_parallel_work` takes such a clause off (up to the next comma or the sentence's
end); one that opens the sentence ("While you wait, prepare ...") stays, since the main
clause follows it.
"""

from __future__ import annotations

from plateflow.parse.lazy import lazy_re

_MEANWHILE = lazy_re(r"(?<=\S)[ \t]*,?[ \t]+while[ \t]+(?:you|we|I|they)\b[^,;.]*")
"""A "while you ..." clause after the step's words, to the next comma or the end."""


def strip_parallel_work(text: str) -> str:
    """``text`` without a "while you ..." clause after its step (see module)."""
    if "while" not in text:
        return text
    return _MEANWHILE.sub("", text)
