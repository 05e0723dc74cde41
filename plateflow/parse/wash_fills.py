"""A fill said after a wash is the wash's fill volume, not a dispense of another liquid.

Kit inserts tell the wash in one sentence and how each cycle fills the wells in the next:
"Aspirate each well and wash, for a total of four washes. Fill each well with 300 µL using a
squirt bottle, manifold dispenser or automated washer."  Read alone, the fill has a volume
and no liquid, and took the last liquid the text had named (a detection antibody of the
preparation list) as a 300 µL dispense after every wash.  :func:`fill_of_last_wash` gives
such a fill to the wash just before it in the same paragraph or list item: a fill that names
no liquid, or the wash's own liquid, or a tool that fills wells only in a wash
(``lexicon/wash_fills.yaml``).  A fill that names another liquid stays a dispense.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import WashStep
from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_volumes


@cache
def _patterns() -> tuple[re.Pattern[str], re.Pattern[str]]:
    data = lexicon("wash_fills.yaml")
    verbs = phrase_alternation(str(v) for v in data["verbs"])
    tools = phrase_alternation(str(t) for t in data["tools"])
    return (re.compile(rf"^\s*(?:then\s+|and\s+)?(?:each\s+cycle\s+|please\s+)?(?:{verbs})\b",
                       re.I),
            re.compile(rf"(?<![\w-])(?:{tools})(?![\w-])", re.I))


_NAMED_LIQUID = lazy_re(
    r"\bwith\s+(?:\d[\d.,]*\s*(?:µ|μ|u)l\s+(?:of\s+)?)?(?P<liquid>[A-Za-z][\w -]{1,40}?)"
    r"(?=\s*(?:\(|,|\.|;|$|\s+(?:using|with|by|per|each|to|from)\b))", re.I)


def fill_of_last_wash(ctx: ParseContext, text: str, block: int) -> bool:
    """True when ``text`` is the fill of the wash just before it (module doc); the wash gets
    its volume where it had none."""
    verb, tool = _patterns()
    if not verb.match(text) or not ctx.drafts:
        return False
    last = ctx.drafts[-1]
    if not isinstance(last.step, WashStep) or last.block != block:
        return False
    volumes = [v for v in find_volumes(text) if v.per != "other"]
    named = _NAMED_LIQUID.search(text)
    liquid = named.group("liquid").strip().lower() if named else ""
    own = not liquid or liquid in {"it", "them"} or "wash" in liquid or \
        liquid == (last.step.reagent or "").lower() or bool(tool.search(text))
    if not own:
        return False
    if volumes and last.step.volume_ul is None:
        last.step.volume_ul = float(volumes[0].value) \
            if isinstance(volumes[0].value, int | float) else last.step.volume_ul
    return True
