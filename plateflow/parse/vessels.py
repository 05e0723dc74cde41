"""Work in a culture vessel (a flask or dish) is bench work, even next to plate steps.

"Pull off the medium from the cells in the T75 flask and add fresh medium", "wash the dish
with PBS, add trypsin for 2 min": cells are made ready in their own vessel before they go
onto the plate.  :func:`is_vessel_work` says whether a sentence works in such a vessel and
not in the plate; the sentences after it in the same paragraph that name no plate
("Return to the incubator for 30 min") belong to the same vessel work.
"""

from __future__ import annotations

import re

from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re

_CULTURE_VESSEL = gated(
    r"\b(?:T[- ]?(?:25|75|150|175|225)(?:\s*cm2?)?\b|(?:culture\s+|tissue\s+culture\s+)?flasks?\b|"
    r"(?:petri|culture|cell\s+culture)\s+dish(?:es)?\b|\bdish(?:es)?\b)",
    ("flask", "dish"), re.I, probes=(r"t[- ]?(?:25|75|150|175|225)",))
_PLATE = gated(r"\b(?:wells?|(?:micro)?plates?|strips?)\b", ("well", "plate", "strip"), re.I)
_REPLICATE_NOTE = lazy_re(
    r"^\s*(?:(?:in|as)\s+)?(?:single(?:ts?)?|duplicates?|triplicates?|quadruplicates?|"
    r"replicates?)(?:\s+or\s+(?:duplicate|triplicate|quadruplicate)s?)?\s*[.;]?\s*$", re.I)


def is_vessel_work(text: str) -> bool:
    """A sentence that works in a flask or culture dish and names no well or plate."""
    return bool(_CULTURE_VESSEL.search(text)) and not _PLATE.search(text)


def is_replicate_note(obj: str) -> bool:
    """ "Coat in triplicate or quadruplicate": how many wells, said after the dispense."""
    return bool(_REPLICATE_NOTE.match(obj))
