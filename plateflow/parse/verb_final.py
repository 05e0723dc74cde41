"""Languages that close a clause with its verb: German and Dutch kit procedures write the
infinitive last.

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

_CONJUNCTIONS = r"und|oder|dann|danach|anschließend|en|of|daarna|vervolgens"
"""The words that open a next clause (German, Dutch)."""
_EXTRAPOSED = r"(?P<after>(?:\s+(?:aan|naar|uit|met|bij|op)\s+[^.;:,()]{1,60}?)?)"
"""A Dutch phrase put after the verb ("80 µl reagens toevoegen aan kolom 1 t/m 6"): the verb
still closes its clause, and the next clause starts after the phrase."""
_CLAUSE_END = (rf"(?={_EXTRAPOSED}\s*(?:\([^()]*\)\s*)?(?:[.;:,]|$|"
               rf"\s+(?:{_CONJUNCTIONS})\b))")
"""After the verb: the sentence's or clause's end, an optional parenthesis before it
("... messen (Referenz 620 nm)."), a comma or a conjunction that opens the next clause."""
_GAP = lazy_re(rf"(?:\s*(?:[,;]|(?:{_CONJUNCTIONS})\b))*\s*", re.I)
"""What separates the end of one clause from the start of the next."""
_WORD = lazy_re(r"[^\W\d_]+")
_NOUN_MARKS = frozenset({"zum", "beim", "vom", "das", "dem", "des", "im", "zur", "nach", "vor",
                         "ohne", "unter", "kein", "mit", "het", "te", "zonder"})
"""Words before a verb's form that make it a noun: "zum Waschen", "nach dem Pipettieren",
"ohne Schütteln", "unter Schütteln" (no shaking, with shaking: the verb is no instruction);
Dutch "na het lyseren", "zonder schudden", and the infinitive after "te" ("hoeven niet mee
te schudden": need not be shaken)."""
_NEGATIONS = frozenset({"nicht", "niet"})
_LABEL_END = lazy_re(r"^.*:\s+", re.S)
"""A label before the clause ("Hinweis: ...", "Let op: ..."): the clause starts after it."""
_OPENER = lazy_re(r"([^\W\d_]+)\s*,?\s*")


@cache
def _verb_pattern(verbs: frozenset[str]) -> re.Pattern[str]:
    alternation = "|".join(sorted(map(re.escape, sorted(verbs)), key=len, reverse=True))
    return re_compile(rf"(?<![\w-])(?:{alternation})(?![\w-]){_CLAUSE_END}", re.I)


@cache
def _any_verb(verbs: frozenset[str]) -> re.Pattern[str]:
    alternation = "|".join(sorted(map(re.escape, sorted(verbs)), key=len, reverse=True))
    return re_compile(rf"(?<![\w-])(?:{alternation})(?![\w-])", re.I)


_SEPARATOR = lazy_re(rf"\s*(?:[,;]|\b(?:{_CONJUNCTIONS})\b)\s*", re.I)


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


def _after_auxiliary(body: str, auxiliaries: frozenset[str]) -> int:
    """Where the last passive auxiliary of ``body`` ends ("De plaat werd 2 uur ..."), or 0."""
    ends = [w.end() for w in _WORD.finditer(body) if w.group(0).lower() in auxiliaries]
    return ends[-1] if ends else 0


def verb_first(sentence: str, verbs: frozenset[str],
               openers: frozenset[str] = frozenset(),
               fronted: frozenset[str] = frozenset(),
               auxiliaries: frozenset[str] = frozenset()) -> str:
    """``sentence`` with each clause-final verb of ``verbs`` moved to its clause's front.

    The front is after the clause's ``openers`` ("Anschließend 50 µl X zugeben" ->
    "Anschließend zugeben 50 µl X"): sequence words stay first, where the reader skips them;
    and after a ``fronted`` phrase of time and its noun, with a comma ("Nach dem Waschen
    100 µl X zugeben" -> "Nach dem Waschen, zugeben 100 µl X").  A participle that closes a
    passive goes right after the clause's auxiliary of ``auxiliaries`` instead ("De plaat werd
    2 uur geïncubeerd" -> "De plaat werd geïncubeerd 2 uur": "the plate was incubated 2 h").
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
        if ":" in sentence[clause_start:match.start()] and (
                label := _LABEL_END.match(sentence, clause_start, match.start())):
            clause_start = label.end()  # "Let op: 50 µl X toevoegen": "Let op: toevoegen ..."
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
            negation = next((w for w in (words[0], words[-1]) if w.lower() in _NEGATIONS), "")
            if negation:
                # "Die Platte nicht schütteln", "Niet op de cellaag pipetteren": a
                # prohibition; its "nicht" opens the clause
                rest = " ".join(w for i, w in enumerate(words)
                                if not (w.lower() in _NEGATIONS and i in (0, len(words) - 1)))
                out.append(f"{negation[:1].upper()}{negation[1:].lower()} {verb} {rest}")
            elif auxiliaries and (after := _after_auxiliary(body, auxiliaries)):
                out.append(f"{body[:after]} {verb} {body[after:].lstrip()}".rstrip())
            else:
                out.append(f"{verb[:1].upper()}{verb[1:]} {body}")
        out.append(match.group("after"))
        start = match.end() + len(match.group("after"))
    out.append(sentence[start:])
    return "".join(out)
