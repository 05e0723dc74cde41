""""Dissolve the formazan crystals in 100 µL DMSO per well", "Solubilize the protein-bound dye
in 200 µl of 10 mM Tris base": dissolving what lies in the wells puts the liquid into them.

Read as bench work (a "dissolve" verb prepares a solution) the step was lost, or read as a
volume without a verb its liquid was named "Solubilize the bound dye".  A clause that starts
with a verb of dissolving (``lexicon/dissolving.yaml``), whose object names something in the
wells (a dye, crystals, the cells), and that gives the liquid after "in", "with" or "using"
with a volume in µL is read as the addition it means: "Add 200 µl of 10 mM Tris base to
solubilize the protein-bound dye".  "Dissolve the powder in 10 mL water" is left as written.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon


@cache
def _passive() -> re.Pattern[str]:
    """The passive clause: "the formazan crystals were dissolved in 100 µL DMSO per well",
    "..., which were then solubilized with 150 µL DMSO": at the sentence's start or after a
    clause's comma, semicolon or "and"."""
    # (a verb's base: "dissolved" is "dissolve" + "d", "solubilized" "solubilize" + "d")
    verbs = "|".join(sorted((re.escape(v.rstrip("e")) for v in lexicon("dissolving.yaml")
                             ["verbs"]), key=len, reverse=True))
    return re_compile(
        r"(?:^|(?<=[,;])|(?<=\band))\s*"
        r"(?P<what>(?:(?!\b(?:and|was|were|is|are)\b)[^,;()]){2,80}?)\s+(?:was|were|is|are)\s+"
        r"(?:(?:then|subsequently|next|finally|carefully|completely)\s+)*"
        rf"(?P<verb>{verbs})\w*\s+(?:in|with|using|by\s+adding)\s+"
        rf"(?P<liquid>\d[\d.,]*\s*(?:µ|μ|u)l\b[^,;]*?)"
        r"(?P<rest>(?:\s+(?:by|on|for|with|under|in\s+the)\b|[,;]|\s+and\s+|\.?\s*$).*)$",
        re.I | re.S)


@cache
def _pattern() -> tuple[re.Pattern[str], frozenset[str]]:
    data = lexicon("dissolving.yaml")
    verbs = "|".join(sorted(map(re.escape, data["verbs"]), key=len, reverse=True))
    pattern = re_compile(
        rf"^(?P<lead>\s*(?:(?:then|now|gently|carefully|next)\s+)*)(?P<verb>(?:{verbs})\w*)\s+"
        rf"(?P<what>[^,;()]{{2,80}}?)\s+(?:in|with|using|by\s+adding)\s+"
        rf"(?P<liquid>\d[\d.,]*\s*(?:µ|μ|u)l\b[^,;]*?)(?P<rest>(?:[,;]|\s+and\s+|\.?\s*$).*)$",
        re.I | re.S)
    return pattern, frozenset(data["in_wells"])


def dissolving_as_addition(text: str) -> str:
    """``text`` with a clause that dissolves what is in the wells in a stated liquid written
    as the addition of that liquid (see module); other text unchanged."""
    low = text.lower()
    if "solv" not in low and "solubili" not in low and "elut" not in low and \
            "extract" not in low and "desorb" not in low:
        return text
    pattern, in_wells = _pattern()
    match = pattern.match(text)
    if match is None:
        return _passive_as_addition(text, in_wells)
    words = set(re.findall(r"[\w-]+", (match.group("what") + " " + match.group("liquid")).lower()))
    if not words & in_wells:
        return text
    return (f"{match.group('lead')}Add {match.group('liquid').strip()} to "
            f"{match.group('verb').lower()} {match.group('what').strip()}{match.group('rest')}")


def _passive_as_addition(text: str, in_wells: frozenset[str]) -> str:
    """``text`` with a passive clause of dissolving what is in the wells ("the crystals were
    dissolved in 100 µL DMSO", "..., which were dissolved in ...") as the addition."""
    match = _passive().search(text)
    if match is None:
        return text
    what = match.group("what").strip()
    # "which" / "these" / "they": what the clause before it names
    named = text[max(0, match.start() - 60):match.start()] if what.lower() in _PRONOUNS else what
    words = set(re.findall(r"[\w-]+", (named + " " + match.group("liquid")).lower()))
    if not words & in_wells:
        return text
    obj = "them" if what.lower() in _PRONOUNS else re.sub(r"^The\b", "the", what)
    head = re.sub(r"(?:[,;]|\s+and)\s*$", "", text[:match.start()].rstrip())
    lead = f"{head}, then " if head else ""
    add = "add" if head else "Add"
    verb = next(v for v in lexicon("dissolving.yaml")["verbs"]
                if v.rstrip("e") == match.group("verb").lower())
    return f"{lead}{add} {match.group('liquid').strip()} to {verb} {obj}{match.group('rest')}"


_PRONOUNS = frozenset({"which", "these", "they", "those", "it", "this"})
