"""Assay families as data: one YAML file per family, plus chemistries and reagent roles.

A family file names the words that recognise it (with weights), whether it is built of
binding layers separated by washes (ELISA-like), whether it needs a read, the checks
that apply (ids documented in ``docs/verification.md``) and the ranges of temperature,
time and shaking speed that an assay of the family uses.  ``chemistry.yaml`` gives the
read each detection chemistry needs; ``roles.yaml`` the words that tell what a reagent
does (wash, stop, substrate, block, coat, binding).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache
from importlib import resources

from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.yamlio import safe_load

GENERIC = "generic"
DATA_FILES = ("chemistry.yaml", "roles.yaml", "words.yaml", "reagent_care.yaml")
"""The files of this package that are not assay families."""


@dataclass(frozen=True)
class Family:
    """One assay family as its YAML file describes it."""

    id: str
    name: str
    recognise: dict[str, float]
    layers: bool
    needs_read: bool
    samples_added: bool
    checks: tuple[str, ...]
    ranges: dict[str, tuple[float, float]]


@dataclass(frozen=True)
class Chemistry:
    """A detection chemistry and the absorbance bands (nm) its read must fall in."""

    id: str
    name: str
    words: tuple[str, ...]
    stopped: tuple[tuple[float, float], ...] = ()
    unstopped: tuple[tuple[float, float], ...] = ()
    any: tuple[tuple[float, float], ...] = ()
    reference: tuple[tuple[float, float], ...] = field(default_factory=tuple)
    tolerated: tuple[tuple[float, float], ...] = ()
    """Bands some labs use although they are not the chemistry's peak (a warning)."""

    def bands(self, stopped: bool | None) -> tuple[tuple[float, float], ...]:
        """Accepted main-wavelength bands; ``stopped`` None accepts either state."""
        if stopped is None:
            return self.any + self.stopped + self.unstopped
        return self.any + (self.stopped if stopped else self.unstopped)


def _read(name: str) -> dict:
    text = (resources.files("plateflow.assays") / name).read_text("utf-8")
    data = safe_load(text)
    if not isinstance(data, dict):
        raise ValueError(f"plateflow/assays/{name} is not a mapping")
    return data


def _bands(value: object) -> tuple[tuple[float, float], ...]:
    return tuple((float(a), float(b)) for a, b in (value or []))  # type: ignore[union-attr]


@cache
def families() -> dict[str, Family]:
    """Every family file of this package, by id (the generic family included)."""
    out: dict[str, Family] = {}
    folder = resources.files("plateflow.assays")
    for entry in sorted(folder.iterdir(), key=lambda e: e.name):
        if not entry.name.endswith(".yaml") or entry.name in DATA_FILES:
            continue
        data = _read(entry.name)
        out[data["id"]] = Family(
            id=data["id"], name=data["name"],
            recognise={str(k).lower(): float(v) for k, v in (data.get("recognise") or {}).items()},
            layers=bool(data.get("layers")), needs_read=bool(data.get("needs_read")),
            samples_added=bool(data.get("samples_added")),
            checks=tuple(data.get("checks") or ()),
            ranges={k: (float(v[0]), float(v[1])) for k, v in (data.get("ranges") or {}).items()})
    return out


@cache
def chemistries() -> tuple[Chemistry, ...]:
    """The detection chemistries of ``chemistry.yaml``."""
    items = []
    for data in _read("chemistry.yaml")["chemistries"]:
        absorbance = data.get("absorbance") or {}
        items.append(Chemistry(
            id=data["id"], name=data["name"], words=tuple(w.lower() for w in data["words"]),
            stopped=_bands(absorbance.get("stopped")),
            unstopped=_bands(absorbance.get("unstopped")),
            any=_bands(absorbance.get("any")), reference=_bands(data.get("reference")),
            tolerated=_bands(absorbance.get("tolerated"))))
    return tuple(items)


@dataclass(frozen=True)
class OrderRule:
    """ "A must follow B": a step of role ``step`` needs one of role ``after`` before it."""

    id: str
    step: str
    after: str
    severity: str = "error"
    missing: str = "warning"
    layers: bool = False
    why: str = ""
    fix: str = ""


@cache
def order_rules() -> tuple[OrderRule, ...]:
    """The assay-order rules of ``roles.yaml`` (``order:``)."""
    return tuple(OrderRule(**item) for item in _read("roles.yaml").get("order") or ())


@cache
def roles() -> dict[str, tuple[str, ...]]:
    """Reagent role -> words, in the order they are tried."""
    return {k: tuple(w.lower() for w in v) for k, v in _read("roles.yaml")["roles"].items()}


@cache
def _word_re(word: str) -> re.Pattern[str]:
    # A word matches at a word start ("antibod" matches "antibodies", "tmb" not "atmb").
    return re_compile(r"(?<![a-z0-9])" + re.escape(word))


def mentions(text: str, word: str) -> bool:
    """Whether ``word`` starts a word of ``text`` (both case folded)."""
    return _word_re(word.lower()).search(text.lower()) is not None


@cache
def _any_re(words: tuple[str, ...]) -> re.Pattern[str]:
    # One pattern for a word list (longest first, so "capture antibody" beats "capture").
    # (a tie in the order of the text, not of the set: the same pattern in every process,
    # so that its program comes from the pattern cache)
    ordered = sorted({w.lower() for w in words}, key=lambda w: (-len(w), w))
    return re_compile(r"(?<![a-z0-9])(?:" + "|".join(map(re.escape, ordered)) + ")")


def mentions_any(text: str, words: tuple[str, ...]) -> bool:
    """Whether any of ``words`` starts a word of ``text`` (one regex per word list)."""
    return bool(words) and _any_re(words).search(text.lower()) is not None


def count(text: str, word: str) -> int:
    return len(_word_re(word.lower()).findall(text.lower()))


@cache
def layer_words() -> dict[str, tuple[str, ...]]:
    """ELISA layer -> words (``roles.yaml`` ``layers:``), plus ``enzyme_substrates``."""
    data = _read("roles.yaml")
    words = {k: tuple(w.lower() for w in v) for k, v in (data.get("layers") or {}).items()}
    words["enzyme_substrates"] = tuple(w.lower() for w in data.get("enzyme_substrates") or ())
    return words


@cache
def reagent_layer(name: str) -> str:
    """The ELISA layer of a reagent name: enzyme, avidin, detection, analyte, or ''."""
    words = layer_words()
    # A conjugate carries the enzyme unless it is a biotin conjugate: "detection conjugate"
    # is the enzyme-labelled detection antibody, "Biotin-Conjugate" a detection layer only.
    weak_first = not mentions_any(name, words.get("biotin", ()))
    order = (("enzyme", "enzyme"), ("avidin", "avidin")) + (
        (("enzyme", "enzyme_weak"), ("detection", "detection")) if weak_first else
        (("detection", "detection"), ("enzyme", "enzyme_weak"))) + (("analyte", "analyte"),)
    for layer, key in order:
        if mentions_any(name, words.get(key, ())):
            return layer
    return ""


_SOLVENT = re_compile(r"\s+(?:dissolved\s+|prepared\s+|diluted\s+|made\s+up\s+)?in\s+.*$",
                      re.I | re.S)
_SOLVENT_BRACKET = re_compile(r"\([^()]*\bin\b[^()]*\)", re.I)
_BRACKETS = re_compile(r"\(([^()]*)\)|\[([^\[\]]*)\]")


def without_solvent(name: str) -> str:
    """A liquid's name without what it is dissolved in ("sulfanilamide solution (1 % in 5 %
    phosphoric acid)" -> "sulfanilamide solution"): the solvent says nothing of its role."""
    return _SOLVENT.sub("", _SOLVENT_BRACKET.sub(" ", name))


def _role_words(name: str) -> str:
    for role, words in roles().items():
        if mentions_any(name, words):
            return role
    return ""


@cache
def reagent_role(name: str) -> str:
    """The role of a reagent name ("" when no word of roles.yaml occurs in it).

    What the liquid is dissolved in says nothing of its role: "sulfanilamide reagent (1 %
    in 5 % phosphoric acid)" is no stop solution.  The name outside brackets decides; a
    bracket decides only where the name says nothing and the bracket is no solvent
    ("Reagent C (stop solution)")."""
    bare = _SOLVENT.sub("", _BRACKETS.sub(" ", name)).strip()
    role = _role_words(bare)
    if role:
        return role
    for match in _BRACKETS.finditer(name):
        inside = match.group(1) or match.group(2) or ""
        if not re.search(r"\bin\b", inside, re.I) and (role := _role_words(inside)):
            return role
    return ""


def recognise(text: str) -> tuple[Family, dict[str, float]]:
    """The family whose words weigh most in ``text`` (generic when none occurs)."""
    low = text.lower()
    words = tuple({w for f in families().values() for w in f.recognise})
    found: dict[str, int] = {}
    for word in words:  # only the words that occur at all are counted exactly
        if word in low:
            found[word] = len(_word_re(word).findall(low))
    scores: dict[str, float] = {}
    for family in families().values():
        scores[family.id] = sum(w * min(found.get(word, 0), 3)
                                for word, w in family.recognise.items())
    best = max(scores, key=lambda k: (scores[k], k != GENERIC))
    if scores[best] <= 0:
        best = GENERIC
    return families()[best], scores


def family(name: str) -> Family:
    """A family by id or name (``--assay``); unknown names raise ValueError listing ids."""
    key = name.strip().lower().replace("-", "_").replace(" ", "_")
    found = families().get(key)
    if found is None:
        for item in families().values():
            if item.name.lower() == name.strip().lower():
                return item
        raise ValueError(f"unknown assay family '{name}' (use one of "
                         f"{', '.join(sorted(families()))})")
    return found


def recognised_chemistries(text: str) -> list[Chemistry]:
    """The chemistries whose words occur in ``text``."""
    return [c for c in chemistries() if mentions_any(text, c.words)]
