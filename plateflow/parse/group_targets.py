"""Destinations that name layout groups: "into the NSB wells", "to every well except the
blanks", "to the standard, zero standard and sample wells".

The words live in ``lexicon/groups.yaml``; this module only splits a destination into
names and builds a :class:`WellSelection` (the compiler resolves it against the layout).
A destination made only of words the table does not know gives None, so that the other
rules of the parser decide (and the verifier's destination check looks at the result).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache

from plateflow.model.selection import WellSelection
from plateflow.parse.additions import is_blank_qualifier
from plateflow.parse.alternation import trie_alternation
from plateflow.parse.gate import folded
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.plate_moves import TO_WORDS

Named = tuple[str, tuple[str, ...]]
"""A selection name ("NSB", "standards") and the roles it falls back to."""


_FILLER = r"(?:(?:the|each|all|every|of|designated|respective)\s+)"
"""A word before a group's name that is no part of it ("the", "each", "respective")."""


@cache
def _table() -> dict:
    return lexicon("groups.yaml")


@cache
def _names() -> dict[str, Named]:
    """word -> (selection name, fallback role) for every group and role word."""
    table = _table()
    out: dict[str, Named] = {}
    for role, words in table["roles"].items():
        for word in words:
            out[word] = (role, ())
    for group, spec in table["groups"].items():
        for word in spec["words"]:
            out[str(word).lower()] = (group, tuple(spec.get("fallback") or ()))
    return out


@cache
def _patterns() -> tuple[re.Pattern[str], re.Pattern[str], re.Pattern[str]]:
    table = _table()
    item = rf"(?:{trie_alternation(map(str, _names()))})"
    sep = r"(?:\s*,\s*(?:and\s+|or\s+)?|\s+and\s+|\s+or\s+|\s*&\s*|\s*/\s*)"
    filler = rf"{_FILLER}*"
    listed = rf"{filler}{item}(?:s)?(?:{sep}{filler}{item}(?:s)?)*"
    named = re_compile(rf"\b(?P<list>{listed})\s+wells?\b", re.I)
    every = trie_alternation(map(str, table["every"]))
    leave = trie_alternation(map(str, table["except"]))
    # a name of one or two words of any kind: "every well except the vehicle wells"
    other = re_compile(
        rf"\b(?:{every})\s+(?:the\s+)?(?:other\s+)?wells?\s*[,(]?\s*(?:{leave})\s+"
        r"(?:in\s+|to\s+|into\s+)?(?:the\s+)?(?P<name>[A-Za-z][\w-]*(?:\s+[A-Za-z][\w-]*)?)"
        r"\s+wells?\b", re.I)
    excluded = re_compile(
        rf"\b(?:{every})\s+(?:the\s+)?(?:other\s+)?(?:(?:[\w-]*plate[\w-]*|used|coated|assay|"
        rf"test|reaction)\s+)?(?:wells?)?\s*[,(]?\s*(?:{leave})\s+"
        rf"(?:in\s+|to\s+|into\s+)?"
        rf"(?P<list>{listed})(?:\s+wells?)?\b", re.I)
    return named, excluded, other


def _split(listed: str) -> list[Named]:
    names = _names()
    parts = re.split(r"\s*,\s*(?:and\s+|or\s+)?|\s+and\s+|\s+or\s+|\s*&\s*|\s*/\s*", listed)
    out: list[Named] = []
    for part in parts:
        word = re.sub(rf"^{_FILLER}+", "",
                      part.strip(), flags=re.I)
        word = " ".join(word.lower().split())
        hit = names.get(word) or (names.get(word[:-1]) if word.endswith("s") else None)
        if hit is None:
            return []
        if hit not in out:
            out.append(hit)
    return out


def _selection(include: list[Named], exclude: list[Named],
               phrase: str) -> WellSelection:
    fallback = {n: list(f) for n, f in include + exclude if f}
    return WellSelection(include=[n for n, _ in include], exclude=[n for n, _ in exclude],
                         fallback=fallback, phrase=" ".join(phrase.split()))


def _is_group(pair: Named) -> bool:
    return pair[0] in _table()["groups"]


def group_selection(destination: str) -> WellSelection | str | None:
    """The wells a destination names, when it names groups or leaves some out.

    A selection for "every well except the X wells" and for a list that names a layout
    group (NSB, B0, TA) or several roles; a built-in target for one role; None when the
    destination names no group the table knows (the caller's other rules decide).
    """
    named, excluded, other_name = _patterns()
    if "(" in destination:  # "the B0 (maximum binding) wells": the gloss before "wells"
        destination = _GLOSS.sub("", destination)
    leave = excluded.search(destination)
    if leave:
        out = _split(leave.group("list"))
        if out:
            return _selection([], out, leave.group(0))
    other = other_name.search(destination)
    if other and (pair := _excluded_name(other.group("name"))):
        # "every well except the colour-blank wells", "... except the vehicle wells": a
        # group the table does not know is still left out (the compiler finds it in the
        # layout, or says that the layout lacks it), never dropped from the destination
        return _selection([], [pair], other.group(0))
    match = named.search(destination)
    if not match:
        return None
    include = _split(match.group("list"))
    if not include:
        return None
    if len(include) == 1 and not _is_group(include[0]):
        listed = match.group("list")
        filler = re.match(rf"{_FILLER}*", listed, re.I)
        qualified = qualified_role(destination, match.start("list") + filler.end(),
                                   include[0][0])
        return qualified if qualified is not None else include[0][0]
    if not any(_is_group(pair) for pair in include):
        return None  # roles only ("the standard and sample wells"): the role rules decide
    return _selection(include, [], match.group(0))


def _excluded_name(name: str) -> Named | None:
    """The group a left-out name means: a qualified role ("colour blank" -> the colour blank
    group, else the blanks) or a name of the layout's own ("vehicle"); None for words that
    narrow nothing ("the remaining wells")."""
    skip = {str(w).lower() for w in _table()["not_qualifiers"]}
    parts = name.split()
    if not parts or any(p.lower() in skip for p in parts):
        return None
    names = _names()
    last = parts[-1].lower().rsplit("-", 1)[-1]  # "colour-blank": a blank of its own kind
    role = names.get(last) or (names.get(last[:-1]) if last.endswith("s") else None)
    if role is not None:
        if len(parts) == 1 and "-" not in parts[0]:
            return role
        return " ".join(parts), (role[0],) if not _is_group(role) else role[1]
    return " ".join(parts), ()


_LAYOUT_NAMED = lazy_re(r"(?:^\s*|\b(?:to|into|in|onto)\s+)(?:the\s+|each\s+of\s+the\s+|each\s+)?"
                        r"(?P<name>[A-Za-z][\w-]*(?:\s+[A-Za-z][\w-]*)?)\s+wells?\b", re.I)


def layout_named(destination: str) -> WellSelection | None:
    """"to the zebra wells", "into the LPS wells", "to the laminin-1 wells": a name the
    tables do not know, which only the layout can resolve (a group, else a sample name).

    A selection of that name (the compiler refuses it, naming the phrase and the fix, when
    the layout has no such wells) instead of every well; None when a word of the name only
    describes wells ("the coated wells", "the remaining wells": ``not_qualifiers`` and
    ``not_names`` of ``lexicon/groups.yaml``)."""
    match = _LAYOUT_NAMED.search(destination)
    if match is None:
        return None
    skip = {str(w).lower() for w in (*_table()["not_qualifiers"], *_table()["not_names"])}
    parts = match.group("name").split()
    if any(p.lower() in skip or p.lower().rstrip("s") in skip for p in parts):
        return None
    name = " ".join(parts)
    return WellSelection(include=[name], phrase=f"the {name} wells")


_GLOSS = lazy_re(r"\s*\([^()]{1,40}\)(?=\s+wells?\b)")
"""A group name's gloss in brackets, right before "wells"."""
_WORD_BEFORE = lazy_re(r"([A-Za-z][\w-]*)\s+$")


def qualified_role(destination: str, at: int, role: str) -> WellSelection | None:
    """"to the maximum-release control wells": the group of the ``role`` (the word at
    ``at``) that the words before it name, with the role as its fallback; None when
    nothing but the table's ``not_qualifiers`` stands before the role word."""
    skip = {str(w).lower() for w in _table()["not_qualifiers"]}
    words: list[str] = []
    before = destination[:at]
    while len(words) < 3 and (word := _WORD_BEFORE.search(before)):
        if word.group(1).lower() in skip:
            break
        words.insert(0, word.group(1))
        before = before[:word.start()]
    if not words:
        return None
    rest = destination[at:]
    head = re.match(r"[A-Za-z]+", rest)
    name = " ".join([*words, head.group(0) if head else role.rstrip("s")])
    phrase = destination[len(before):].split(" wells")[0].split(" well")[0] + " wells"
    return WellSelection(include=[name], fallback={name: [role]}, phrase=" ".join(phrase.split()))


def reagent_selection(reagent: str) -> WellSelection | None:
    """The groups a layout dispense's liquid names when one of them is a layout group:
    "each standard, the zero standard and each sample" -> standards, B0, samples (the
    NSB wells, named nowhere, get nothing).  None when no layout group is named."""
    names = _names()
    text = re.sub(r"\([^()]*\)", " ", reagent)
    found: list[tuple[int, Named]] = []
    taken: list[tuple[int, int]] = []
    low = folded(text)
    for word in sorted(names, key=len, reverse=True):
        first = str(word).split()[:1]
        if low is not None and first and first[0].lower() not in low:
            continue  # the name's first word is nowhere in the text: the pattern cannot match
        pattern = r"\b" + trie_alternation([str(word)]) + r"s?\b"
        for hit in re_compile(pattern, re.I).finditer(text):  # one per name: kept on disk
            if any(a < hit.end() and hit.start() < b for a, b in taken):
                continue
            taken.append((hit.start(), hit.end()))
            found.append((hit.start(), names[word]))
    pairs: list[Named] = []
    for _, pair in sorted(found):
        if pair not in pairs:
            pairs.append(pair)
    if not any(_is_group(p) for p in pairs):
        return None
    return _selection(pairs, [], reagent)




@dataclass
class Chosen:
    """A dispense's destination as a selection, and whether its liquid is the layout's."""

    selection: WellSelection
    from_layout: bool


def _only_blanks(selection: WellSelection) -> bool:
    return bool(selection.include) and all(
        name == "blanks" or selection.fallback.get(name) == ["blanks"]
        for name in selection.include)


def named_groups(reagent: str, destination: str, layout_liquid: bool,
                 names_layout_liquid: bool) -> Chosen | None:
    """The selection of a dispense whose destination (or, for the layout's own liquids,
    whose liquid) names layout groups or leaves some out; None where the old rules decide.

    ``layout_liquid``: the other rules take the liquid for the layout's own (from its
    name or its destination); ``names_layout_liquid``: its name alone says so (standards,
    samples).  A destination selection goes by the name alone: a reservoir liquid ("assay
    buffer into the NSB wells", "antiserum to the calibrator and B0 wells") stays one.
    """
    selection = group_selection(destination)
    if not isinstance(selection, WellSelection):
        selection = reagent_selection(reagent) if layout_liquid else None
        return Chosen(selection, True) if selection is not None else None
    if layout_liquid and _qualified(selection):
        # "positive control serum to the positive control wells": that group's own liquid;
        # "Triton X-100 to the positive control wells": an addition from a reservoir
        own = names_layout_liquid or _own_liquid(reagent) or is_blank_qualifier(
            selection.include[0].rsplit(" ", 1)[0])
        return Chosen(selection, own)
    return Chosen(selection, names_layout_liquid)


def _qualified(selection: WellSelection) -> bool:
    """A selection :func:`qualified_role` made (a role's group the text names)."""
    groups = _table()["groups"]
    return bool(selection.fallback) and not any(name in groups for name in selection.include)


def sample_matrices() -> tuple[str, ...]:
    """The words for a sample's matrix (``sample_matrices`` in ``lexicon/groups.yaml``)."""
    return tuple(str(w) for w in _table()["sample_matrices"])


@cache
def _each_container() -> re.Pattern[str]:
    words = "|".join(sorted(map(re.escape, (str(w) for w in _table()["sample_containers"])),
                            key=len, reverse=True))
    return re.compile(rf"\b(?:each|every|individual)\s+(?:[\w-]+\s+){{0,2}}?(?:{words})\b",
                      re.I)


def each_sample_container(reagent: str) -> bool:
    """``reagent`` is drawn from each of the run's own containers ("200 µL of each cooled
    tube", "every reaction vial"): after a reaction off the plate, one per layout well
    (``sample_containers`` in ``lexicon/groups.yaml``)."""
    return _each_container().search(reagent) is not None


@cache
def _role_bracket() -> re.Pattern[str]:
    # (longest first, then by text: a set's order changes between processes, and the
    # pattern's text keys the on-disk regex cache)
    words = "|".join(sorted({re.escape(str(w)) for ws in _table()["roles"].values()
                             for w in ws}, key=lambda w: (-len(w), w)))
    role = rf"(?:(?:the|all|each)\s+)?(?:{words})"
    return re.compile(rf"\(\s*{role}(?:\s*(?:,|;|/|&|\+|\band\b|\bor\b)\s*{role})+\s*\)",
                      re.I)


def role_list_bracket(clause: str, liquid: str) -> str | None:
    """The layout roles a bracket lists, and nothing else, between ``liquid``'s name and the
    destination of ``clause`` ("the cooled reaction mixture from the strips (standards,
    blanks, samples)"): the liquid is each of those wells' own; None when no bracket there is
    such a list ("(diluted in sample buffer)", "to the wells (standards and samples)")."""
    at = clause.find(liquid)
    if at < 0:
        return None
    after = TO_WORDS.split(clause[at + len(liquid):], maxsplit=1)[0]
    match = _role_bracket().search(after)
    return match.group(0).strip("() ") if match else None


def _own_liquid(reagent: str) -> bool:
    """The liquid's name says it is a layout well's own: a role word or a sample matrix."""
    words = {w.lower() for w in re.findall(r"[A-Za-z]+", reagent)}
    own = {str(w) for ws in _table()["roles"].values() for w in ws} | set(sample_matrices())
    return bool(words & own)


def chosen_name(reagent: str, name: str, chosen: Chosen) -> str:
    """The liquid's name: "Assay Buffer (blank)" for a reservoir liquid that is the blank
    wells' own (drawn from a reservoir by the robot), so that coverage sees those wells
    receive their liquid."""
    if not chosen.from_layout and _only_blanks(chosen.selection) and reagent \
            and not re.search(r"blank", name, re.I):
        return f"{name} (blank)"
    return name


__all__ = ["Chosen", "chosen_name", "group_selection", "layout_named", "named_groups",
           "qualified_role",
           "reagent_selection", "sample_matrices"]
