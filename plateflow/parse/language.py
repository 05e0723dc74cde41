"""Kit procedures in German, French, Spanish, Italian, Portuguese, Dutch, Swedish, Polish or
Czech, read by the same grammar as English.

:func:`text_language` decides a text's language from its marker words; :func:`to_english`
rewrites one sentence word by word with the tables of ``lexicon/languages_*.yaml`` (verbs,
prepositions, units, plate words, common reagents) and turns decimal commas into points.
The source text and its spans are untouched: only the reader's copy is rewritten.
"""

from __future__ import annotations

import re
from collections import Counter
from functools import cache
from importlib import resources

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.object_first import object_first_pattern, verb_before_object
from plateflow.parse.verb_final import verb_first
from plateflow.yamlio import safe_load

_WORD = lazy_re(r"[^\W\d_]+(?:'[^\W\d_]*)?")
_LATIN1_LETTERS = "A-Za-zª²³µ¹º¼-¾À-ÖØ-öø-ÿ"
"""The characters below U+0100 that ``[^\\W\\d_]`` matches (tests/parse/test_languages.py
checks it): as a plain set, one bitmap test per character instead of Unicode category
look-ups."""
_LATIN1_WORD = lazy_re(rf"[{_LATIN1_LETTERS}]+(?:'[{_LATIN1_LETTERS}]*)?")
"""_WORD for a text of characters below U+0100 only (the same words there)."""
_DECIMAL_COMMA = lazy_re(r"(?<![\d,])(\d+),(\d{1,3})(?![\d,])")
_ELISION = lazy_re(r"(?<![\w'])([dlDL]|[dDnNsS]ell|[sS]ull|[aA]ll|[dD]all|[uU]n)['’]"
                   r"(?=[^\W\d_])")
"""French "d'étalon", "l'absorbance", Italian "dell'uso", "nell'ultimo", "un'ora": the article
or preposition as a word of its own."""
_HOURS_MINUTES = lazy_re(r"(?<![\w.,:/-])(\d{1,2})\s?h\s?([0-5]\d)(?:\s?min\b|(?![\w]))")
""""1h30", "1h30min", "2 h 15": hours and minutes run together (Portuguese, French and Spanish
clocks of a step's length), as the reader's "1 h 30 min"."""
_NUMBER_SUFFIX = lazy_re(r"(\d)\s*-\s*(?=[a-zäöüßéèàç])")
"""German "4-mal", "2-stündig": the number and its word apart."""


_BEFORE_DURATION = (r"(?=\s*\d+(?:[.,]\d+)?\s*(?:[-–]\s*\d+(?:[.,]\d+)?\s*)?"
                    r"(?:min|h\b|hours?|heures?|horas?|std|stunden?|godz|hod|s\b|sec|sek|seg))")
"""A number and a time unit next: "30 minutes", "1-2 h", "15 Min.", "10 segundos", "2 godziny",
"1 hodinu"."""


def _alternative(phrase: str) -> str:
    """One table phrase as a pattern: its words apart by any space; a phrase that ends in
    ``#`` stands only before a duration ("dans les #": "dans les 30 minutes" is "within 30
    minutes"; "dans les puits" and "dans les 96 puits" are not); one that ends in ``#n`` only
    before a number (Portuguese "a #n": "a 37 °C" is "at 37 °C", "a solução" is "the
    solution")."""
    if phrase.endswith(" #n"):
        body = r"\s+".join(map(re.escape, phrase[:-3].split()))
        return rf"{body}(?![\w])(?=\s*\d)"
    before_number = phrase.endswith(" #")
    words = phrase[:-2].split() if before_number else phrase.split()
    body = r"\s+".join(map(re.escape, words))
    return rf"{body}(?![\w])" + (_BEFORE_DURATION if before_number else "")


_TOKEN = lazy_re(r"[\w']+|[^\w\s]")
"""A word (with its elided apostrophe: "d'") or one mark: where a table phrase may start."""


def _by_first_token(phrases: list[str]) -> dict[str, list[tuple[re.Pattern[str], str]]]:
    """Each phrase's pattern under its first token, longest phrase first: a sentence is
    read token by token and only the phrases that open with that token are tried (one
    alternation of hundreds of phrases at every position costs seven times as much)."""
    index: dict[str, list[tuple[re.Pattern[str], str]]] = {}
    for phrase in phrases:
        first = _TOKEN.match(phrase)
        if first is not None:
            index.setdefault(first.group(0), []).append(
                (re_compile(_alternative(phrase), re.I), phrase))  # kept on disk
    return index


@cache
def _data() -> dict[str, dict]:
    """Each language's table as ``lexicon/languages_*.yaml`` give it (a language's words
    may be spread over two files)."""
    data: dict[str, dict] = {}
    for path in sorted(resources.files("plateflow.parse").joinpath("lexicon").iterdir(),
                       key=lambda p: p.name):
        if path.name.startswith("languages_") and path.name.endswith(".yaml"):
            for lang, table in safe_load(path.read_text("utf-8")).items():
                words = _with_forms(table)
                if lang in data:  # a language's words spread over two files
                    data[lang]["words"] = data[lang]["words"] | words
                    data[lang]["verbs"] = data[lang].get("verbs", {}) | table.get("verbs", {})
                else:
                    data[lang] = table | {"words": words}
    return data


def _with_forms(table: dict) -> dict:
    """A table's ``words`` with its ``forms`` and ``verbs`` spelled out: under those each
    English word lists the words that read as it, the forms an inflected noun or verb takes
    by its case or person (Polish "dołek", "dołka", "dołku": "well"), one line instead of one
    per form.  A word of ``words`` wins over a form."""
    forms = {form: english for key in ("verbs", "forms")
             for english, spelled in (table.get(key) or {}).items() for form in spelled}
    return forms | (table.get("words") or {})


@cache
def table_words() -> frozenset[str]:
    """Every phrase of every language's word table, lower case (the sentence splitter's
    abbreviations are those that end in a full stop)."""
    return frozenset(str(word).lower() for table in _data().values() for word in table["words"])


@cache
def _markers() -> dict[str, frozenset[str]]:
    """Each table language's marker words: all that deciding a text's language needs (an
    English text never builds the phrase patterns of :func:`_table`)."""
    return {lang: frozenset(table["markers"]) for lang, table in _data().items()}


@cache
def _table(lang: str) -> dict | None:
    """The rewriting table of ``lang`` (None for a language without one), built the first
    time a sentence of that language is read: its phrase patterns are most of the tables'
    cost and a run reads one language."""
    table = _data().get(lang)
    if table is None:
        return None
    words = {" ".join(_ELISION.sub(r"\1' ", k.lower()).split()): ("" if v is None else str(v))
             for k, v in table["words"].items()}
    # longer phrases first; of two equal ones, the one before a number first
    phrases = sorted(words, key=lambda p: (-len(p.removesuffix(" #n").removesuffix(" #")),
                                           not p.endswith(("#", "#n"))))
    return {
        "markers": _markers()[lang],
        "decimal_comma": bool(table.get("decimal_comma")),
        "final_verbs": frozenset(v.lower() for v in table.get("final_verbs", ())),
        "openers": frozenset(v.lower() for v in table.get("openers", ())),
        "fronted": frozenset(v.lower() for v in table.get("fronted", ())),
        "auxiliaries": frozenset(v.lower() for v in table.get("auxiliaries", ())),
        "enclitics": _enclitics(table.get("enclitics", ())),
        "ranges": _range_words(table.get("range_words", ())),
        "objects": object_first_pattern(
            table.get("fronted_objects", ()),
            (form for spelled in (table.get("verbs") or {}).values() for form in spelled),
            table.get("openers", ())),
        "words": words,
        "first": _by_first_token(phrases),
    }


def _range_words(words) -> re.Pattern[str] | None:
    """The pattern of a range's middle word between two numbers, wells or rows ("2 a 8 °C",
    "B2 a G11", "A t/m G"), or None."""
    if not words:
        return None
    alternation = "|".join(sorted(map(re.escape, words), key=len, reverse=True))
    # (between two row letters too: "rij A t/m G", "fileiras A a D")
    # (a row is one capital on its own: "incube-a a 37 °C" holds a pronoun)
    return re_compile(rf"(?:(?<=\d)|(?<=[ \t(](?-i:[A-P])))[ \t]+(?:{alternation})[ \t]+"
                      rf"(?=[A-Pa-p]?\d|(?-i:[A-P])\b)", re.I)


def _enclitics(words) -> re.Pattern[str] | None:
    """The pattern of a verb's hyphenated object pronouns ("-la", "-les"), or None."""
    if not words:
        return None
    alternation = "|".join(sorted(map(re.escape, words), key=len, reverse=True))
    return re_compile(rf"(?<=[^\W\d_]{{3}})-(?:{alternation})(?![\w-])", re.I)


_ENGLISH = frozenset({"the", "and", "to", "of", "each", "well", "wells", "with", "for", "add",
                      "at", "plate", "minutes", "incubate", "wash"})


_SLASHED_W = lazy_re(r"(?<=/)[wW]\b|\b[wW](?=/)")


def head_counts(text: str) -> Counter[str]:
    """Lower-case word counts of the text's first 6000 characters (the language's evidence)."""
    head = text[:6000]
    if "/w" in head or "w/" in head or "/W" in head or "W/" in head:
        # "100 ul/w", "1 % (w/v)", "w/ BSA": shorthand, not the Polish "w"
        head = _SLASHED_W.sub(" ", head)
    # lower-case first (one call, not one per word); "İ" lower-cases to two characters
    if "İ" in head:
        return Counter(w.lower() for w in _WORD.findall(head))
    low = head.lower()
    try:
        low.encode("latin-1")  # (in C: whether every character is below U+0100)
    except UnicodeEncodeError:
        return Counter(_WORD.findall(low))
    return Counter(_LATIN1_WORD.findall(low))


def text_language(text: str, counts: Counter[str] | None = None) -> str:
    """``"de"``, ``"fr"``, ``"es"``, ``"it"``, ``"pt"``, ``"nl"``, ``"sv"``, ``"pl"``, ``"cs"``
    when the text is mostly in that language, else ``"en"``.

    ``counts`` are :func:`head_counts` of ``text`` when the caller has them already."""
    counts = head_counts(text) if counts is None else counts
    english = sum(counts[w] for w in _ENGLISH)
    best, score = "en", english
    for lang, markers in _markers().items():
        hits = sum(counts[w] for w in markers)
        if hits > score and hits >= 3:
            best, score = lang, hits
    return best


def read_markers() -> dict[str, frozenset[str]]:
    """Each read language's marker words, English included (for :mod:`.unread_language`)."""
    return {"en": _ENGLISH} | _markers()


def to_english(sentence: str, lang: str) -> str:
    """``sentence`` rewritten into the reader's English (unchanged for ``"en"``)."""
    table = _table(lang)
    if table is None:
        return sentence
    if table["decimal_comma"]:
        sentence = _DECIMAL_COMMA.sub(r"\1.\2", sentence)
    if "h" in sentence:
        sentence = _HOURS_MINUTES.sub(r"\1 h \2 min", sentence)
    sentence = _NUMBER_SUFFIX.sub(r"\1 ", _ELISION.sub(r"\1' ", sentence))
    if table["ranges"] is not None:
        sentence = table["ranges"].sub(" to ", sentence)  # "de 2 a 8 °C": "de 2 to 8 °C"
    if table["enclitics"] is not None and "-" in sentence:
        sentence = table["enclitics"].sub("", sentence)  # "lavez-les 4 fois": "lavez 4 fois"
    sentence = verb_before_object(sentence, table["objects"])  # "Płytkę przemyć": wash it
    sentence = verb_first(sentence, table["final_verbs"], table["openers"], table["fronted"],
                          table["auxiliaries"])
    return " ".join(_rewrite(sentence, table["words"], table["first"]).split())


def _rewrite(sentence: str, words: dict[str, str],
             first: dict[str, list[tuple[re.Pattern[str], str]]]) -> str:
    """``sentence`` with each table phrase replaced by its English, left to right."""
    out: list[str] = []
    done = 0
    last: tuple[int, int, int] | None = None  # the last word rewritten: its out index, span
    for token in _TOKEN.finditer(sentence):
        start = token.start()
        if start < done:
            continue
        candidates = first.get(token.group(0).lower())
        if not candidates or (token.group(0)[0] != "," and start and sentence[start - 1] == "-"):
            continue  # "TMB-Substratlösung": a compound's part is no word of its own
        for pattern, phrase in candidates:
            hit = pattern.match(sentence, start)
            if hit is None:
                continue
            word = words[phrase]
            kept = _name_goes_on(sentence, start, hit.end(), first, last, out) \
                if word.startswith("of") and hit.group(0).lower() in _CONNECTIVES else None
            if kept is not None:
                # "réactif de travail", "point de la gamme": a name the tables do not know
                # stays whole in its language, not "reagent of travail"
                if last is not None and last[2] == start - 1:
                    out[last[0]] = sentence[last[1]:last[2]]
                out.append(sentence[done:kept])
                done, last = kept, None
                break
            if start == 0 and word and hit.group(0)[:1].isupper():  # German nouns: no
                word = word[:1].upper() + word[1:]
            out.append(sentence[done:start])
            out.append(word)
            last = (len(out) - 1, start, hit.end())
            done = hit.end()
            break
    out.append(sentence[done:])
    return "".join(out)


_NEXT_WORD = lazy_re(r"[ \t]+(?:(?:la|le|les|l'|el|il|lo)[ \t]+)?([^\W\d_][\w'-]*)")


_CONNECTIVES = frozenset({"de", "d'", "di"})
"""The connectives inside a name ("réactif de travail"); "des", "du", "del" are articles too
and follow a verb ("réaliser des dilutions")."""
_PREVIOUS_WORD = lazy_re(r"([^\W\d_][\w'-]*)[ \t]$")
_FUNCTION = frozenset({"in", "into", "to", "of", "the", "at", "with", "for", "and", "or", "each",
                       "all", "per", "on", "from", "by", "a", "an", "then", "after", "before",
                       "within", "without", "under", "over", "as", "is", "are", ""})


def _name_goes_on(sentence: str, start: int, end: int,
                  first: dict[str, list[tuple[re.Pattern[str], str]]],
                  last: tuple[int, int, int] | None, out: list[str]) -> int | None:
    """Where the untranslated name goes on to (the start of its next word), when a
    connective ("de", "di") from ``start`` to ``end`` joins two parts of one name: a noun
    before it (a table's content word, or a word no table knows) and, after it (and an
    article: "de la"), a lower-case word no table rewrites.  None when it joins none."""
    after = _NEXT_WORD.match(sentence, end)
    if after is None:
        return None
    word = after.group(1)
    if len(word) < 3 or not word[:1].islower() or any(
            pattern.match(sentence, after.start(1))
            for pattern, _ in first.get(word.lower(), ())):
        return None  # (a word a table rewrites: "de chaque", "de réactif")
    if last is not None and last[2] == start - 1:
        # "réactif" (reagent) before it, not "dans" (in), nor the verb that opens the
        # sentence ("Retirez de ...")
        opens = not sentence[:last[1]].strip(" \t-*•0123456789.)")
        return None if opens or out[last[0]].lower() in _FUNCTION else after.start(1)
    before = _PREVIOUS_WORD.search(sentence, max(0, start - 40), start)
    # "point de gamme": a word no table rewrote before it
    return after.start(1) if before is not None and len(before.group(1)) >= 3 else None
