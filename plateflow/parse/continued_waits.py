"""A wait told as the last one going on keeps that wait's temperature.

Methods prose says the temperature once: "allowed to attach overnight at 37 °C ...; the cells
were incubated for a further 48 h ... and the plates were returned to the incubator for 3-4 h".
Read alone, the 48 h and the 3-4 h have no temperature and would run at room temperature on
the deck.  An incubation with no temperature whose clause says it goes on ("a further",
"another", "returned to the incubator", "continue incubating": ``lexicon/continued_waits.yaml``)
takes the temperature, and the atmosphere where it names none, of the last incubation before
it that states one.  An incubation that says nothing of the kind is left as the text says it.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import IncubateStep
from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.context import Draft
from plateflow.parse.lexicons import lexicon


@cache
def _cues() -> tuple[re.Pattern[str], re.Pattern[str]]:
    table = lexicon("continued_waits.yaml")
    more = phrase_alternation(str(w).lower() for w in table["more"])
    back = phrase_alternation(str(w).lower() for w in table["back"])
    # "for a further 48 h", "another 30 min": the word, then a number (in the step's clause)
    return (re.compile(rf"(?<![\w-])(?:an?\s+)?(?:{more})\s+(?:~\s*)?\d", re.I),
            re.compile(rf"(?<![\w-])(?:{back})(?![\w-])", re.I))


def _continues(draft: Draft) -> bool:
    """The step's clause says the wait goes on; the words that put the plate back may be
    in its sentence ("continue incubating for 20 min" reaches the step as "incubate ...")."""
    more, back = _cues()
    said = draft.span.text if draft.span is not None else ""
    return bool(more.search(draft.clause) or back.search(draft.clause) or back.search(said))


def continued_wait_temperatures(drafts: list[Draft]) -> None:
    """Give each continued incubation with no temperature the last stated one (module doc)."""
    last: IncubateStep | None = None
    for draft in drafts:
        step = draft.step
        if not isinstance(step, IncubateStep):
            continue
        if step.temperature_c is None and last is not None and _continues(draft):
            step.temperature_c = last.temperature_c
            if step.atmosphere is None:
                step.atmosphere = last.atmosphere
        if step.temperature_c is not None:
            last = step
