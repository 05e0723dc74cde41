"""Languages that close a clause with its verb: German kit procedures write the infinitive last.

"Dreimal mit 300 µl Waschpuffer waschen" and "100 µl Substrat zugeben, 15 Minuten
inkubieren" put each clause's verb at its end; the reader's grammar looks for the verb
first.  :func:`verb_first` moves such a clause-final verb (a word of the language's
``final_verbs`` table) to the front of its clause, before the sentence is rewritten word by
word, so "100 µl Substrat zugeben" is read as "zugeben 100 µl Substrat" -> "add 100 µl
substrate".  A clause that already opens with a verb ("Geben Sie 100 µl ...") is left alone.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re

_CLAUSE_END = r"(?=\s*(?:\([^()]*\)\s*)?(?:[.;:,]|$|\s+(?:und|oder|dann|danach|anschließend)\b))"
"""After the verb: the sentence's or clause's end, an optional parenthesis before it
("... messen (Referenz 620 nm)."), a comma or a conjunction that opens the next clause."""
_GAP = lazy_re(r"(?:\s*(?:[,;]|(?:und|oder|dann|danach|anschließend)\b))*\s*", re.I)
"""What separates the end of one clause from the start of the next."""
_WORD = lazy_re(r"[^\W\d_]+")
_NOUN_MARKS = frozenset({"zum", "beim", "vom", "das", "dem", "des", "im", "zur", "nach", "vor",
                         "ohne", "unter", "kein", "mit"})
"""Words before a verb's form that make it a noun: "zum Waschen", "nach dem Pipettieren",
"ohne Schütteln", "unter Schütteln" (no shaking, with shaking: the verb is no instruction)."""
_OPENER = lazy_re(r"([^\W\d_]+)\s*,?\s*")


@cache
def _verb_pattern(verbs: frozenset[str]) -> re.Pattern[str]:
    alternation = "|".join(sorted(map(re.escape, sorted(verbs)), key=len, reverse=True))
    return re_compile(rf"(?<![\w-])(?:{alternation})(?![\w-]){_CLAUSE_END}", re.I)


@cache
def _any_verb(verbs: frozenset[str]) -> re.Pattern[str]:
    alternation = "|".join(sorted(map(re.escape, sorted(verbs)), key=len, reverse=True))
    return re_compile(rf"(?<![\w-])(?:{alternation})(?![\w-])", re.I)


_SEPARATOR = lazy_re(r"\s*(?:[,;]|\b(?:und|oder|dann|danach|anschließend)\b)\s*", re.I)


def _last_separated_verb(body: str, verbs: frozenset[str]) -> int:
    """Where the clause after a verb of ``body`` and its separator starts (0: none). A list
    before one verb ("50 µl Standard, Kontrolle und Probe pipettieren") holds no verb."""
    ends = [m.end() for m in _any_verb(verbs).finditer(body)]
    if not ends:
        return 0
    separator = _SEPARATOR.search(body, ends[-1])
    return separator.end() if separator else 0


@cache
def _fronted(phrases: frozenset[str]) -> re.Pattern[str]:
    alternation = "|".join(r"\s+".join(map(re.escape, p.split()))
                           for p in sorted(sorted(phrases), key=len, reverse=True))
    return re_compile(rf"((?:{alternation})\s+[^\W\d_]+)\s*,?\s*", re.I)


def verb_first(sentence: str, verbs: frozenset[str],
               openers: frozenset[str] = frozenset(),
               fronted: frozenset[str] = frozenset()) -> str:
    """``sentence`` with each clause-final verb of ``verbs`` moved to its clause's front.

    The front is after the clause's ``openers`` ("Anschließend 50 µl X zugeben" ->
    "Anschließend zugeben 50 µl X"): sequence words stay first, where the reader skips them;
    and after a ``fronted`` phrase of time and its noun, with a comma ("Nach dem Waschen
    100 µl X zugeben" -> "Nach dem Waschen, zugeben 100 µl X").
    """
    if not verbs:
        return sentence
    pattern = _verb_pattern(verbs)
    out: list[str] = []
    start = 0
    for match in pattern.finditer(sentence):
        gap = _GAP.match(sentence, start)
        clause_start = gap.end() if gap else start
        while (word := _OPENER.match(sentence, clause_start)) and \
                word.group(1).lower() in openers and word.end() < match.start():
            clause_start = word.end()
        time = _fronted(fronted).match(sentence, clause_start) if fronted else None
        if time and time.end() < match.start():
            out.append(sentence[start:time.end(1)] + ", ")  # "Nach dem Waschen, zugeben ..."
            start = clause_start = time.end()
        body = sentence[clause_start:match.start()]
        earlier = _last_separated_verb(body, verbs)
        if earlier:
            # "4x waschen mit 300 µl WP, danach gut ausklopfen": the body holds a clause with
            # its own verb; this verb's clause starts after the separator that ends that one
            clause_start += earlier
            while (word := _OPENER.match(sentence, clause_start)) and \
                    word.group(1).lower() in openers and word.end() < match.start():
                clause_start = word.end()
        out.append(sentence[start:clause_start])
        body = sentence[clause_start:match.start()].rstrip()
        first = _WORD.match(body)
        if not body or (first and first.group(0).lower() in verbs) or \
                body.rsplit(None, 1)[-1].lower() in _NOUN_MARKS:
            # "Abdecken", "Geben Sie ... geben", "Puffer zum Waschen" (a noun: no verb)
            out.append(sentence[clause_start:match.end()])
        else:
            verb = match.group(0)
            words = body.split()
            if "nicht" in (words[0].lower(), words[-1].lower()):
                # "Die Platte nicht schütteln": a prohibition; its "nicht" opens the clause
                rest = " ".join(w for i, w in enumerate(words)
                                if not (w.lower() == "nicht" and i in (0, len(words) - 1)))
                out.append(f"Nicht {verb} {rest}")
            else:
                out.append(f"{verb[:1].upper()}{verb[1:]} {body}")
        start = match.end()
    out.append(sentence[start:])
    return "".join(out)
