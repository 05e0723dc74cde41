"""An INI-style method file ("[Step1]" over "Action=Dispense", "Volume=50"), written as the
sentences its step sections mean.

A plate method saved by a reader's or a robot's software is a Windows INI file::

    ; units: Volume in uL, Time in min unless a unit is written
    [Prep]
    Buffer=2X reaction buffer, add DTT right before use
    [Step1]
    Action=Dispense
    Reagent=Lysate
    Volume=50
    [Read1]
    Mode=Fluorescence
    Excitation=380

Read as prose, "Volume=50" was no volume, the ";" comment lines (a commented-out
";[Read2]" section among them) were read as steps and the [Prep] lines as plate work.
:func:`ini_methods_as_sentences` writes each step section (one whose "Action=" key, or whose
own name, "[Read1]", names a step kind; "Action=Read Absorbance" names the mode too) as its
sentence through the config step writer (:mod:`.step_sentences`, with
``lexicon/config_steps.yaml``'s keys), a bare number in the unit its key names ("Volume
(uL)=50") or else the one the header comment or a [Units] section declares ("Time in min");
a run of step sections goes under one heading of plate steps, a bench section ([Prep],
``lexicon/ini_methods.yaml``) under a preparation heading with its "Key=value" lines as "Key:
value", any other section ([General]) under its own name; the method's comment lines are
blanked.  Every line break is kept, so every line
number of the text stays valid.  A text with fewer than two step sections is unchanged; so
is a section with a line that is no "Key=value" line (prose under a "[Note]").
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.step_sentences import (
    padded,
    step_key,
    step_parameters,
    step_sentence,
    step_tables,
    step_verb,
    with_unit,
)

_HEADER = lazy_re(r"^[ \t]*\[(?P<name>[A-Za-z][^\]\n]*)\][ \t]*$")
_COMMENT = lazy_re(r"^[ \t]*[;#]")
_PAIR = lazy_re(r"^(?P<lead>[ \t]*)(?P<key>[A-Za-z][\w .()\[\]/°µ-]*?)[ \t]*=[ \t]*(?P<value>.*?)"
                r"[ \t]*$")
_INLINE_COMMENT = lazy_re(r"[ \t]+;.*$")  # "Volume=50   ; per well"
_KEY_UNIT = lazy_re(r"^(?P<key>.*?)[ \t]*[(\[](?P<unit>[^()\[\]]{1,12})[)\]]$")  # "Volume (uL)"
_NUMBERED = lazy_re(r"[\s_-]*\d+$")  # "[Read1]", "[Wash_2]": the kind is the name's words


@dataclass
class _Section:
    """One "[Name]" section: its header line and the lines under it (indices of lines)."""

    name: str
    header: int
    body: list[int] = field(default_factory=list)
    ini: bool = True  # every line under it is blank, a comment or a "Key=value" line


@dataclass(frozen=True)
class _Tables:
    """``lexicon/ini_methods.yaml``, built for reading."""

    bench: frozenset[str]  # names of bench sections ("prep")
    units_sections: frozenset[str]  # names of a section that declares units ("units")
    bench_heading: str
    steps_heading: str
    declared: re.Pattern[str]  # "Time in min" in a comment line
    units: dict[str, str]  # a unit's word (lower case) -> the unit the writer spells
    title_keys: frozenset[str]  # "Name=": the method's name


@cache
def _tables() -> _Tables:
    data = lexicon("ini_methods.yaml")
    units = {word.lower(): unit for unit, words in data["units"].items() for word in words}
    params = step_tables()[2]
    # a parameter with units ("volume", "duration") by any of its keys but those that are a
    # unit themselves ("secs": its numbers are in it anyway)
    measured = {name for name, unit in params.values() if unit}
    keys = [re.escape(key).replace("_", "[ _-]") for key, (name, _) in params.items()
            if name in measured and key not in units]
    declared = re.compile(
        rf"(?i)\b(?P<key>{'|'.join(sorted(keys, key=len, reverse=True))})s?\s+in\s+"
        rf"(?P<unit>{'|'.join(sorted(map(re.escape, units), key=len, reverse=True))})\b")
    return _Tables(frozenset(step_key(name) for name in data["bench_sections"]),
                   frozenset(step_key(name) for name in data["units_sections"]),
                   data["bench_heading"], data["steps_heading"], declared, units,
                   frozenset(step_key(key) for key in data["title_keys"]))


def _kind_name(section: _Section) -> str:
    """The section's name as the tables spell it, without its number ("Read1" -> "read")."""
    return step_key(_NUMBERED.sub("", section.name))


def _declared_units(lines: list[str], sections: list[_Section]) -> dict[str, str]:
    """The unit each parameter's bare numbers are in, as the comment lines ("Volume in uL")
    or a units section ("[Units]" over "Time=min") declare it."""
    tables = _tables()
    params = step_tables()[2]
    found: dict[str, str] = {}
    for line in lines:
        if _COMMENT.match(line):
            for match in tables.declared.finditer(line):
                name = params[step_key(match.group("key"))][0]
                found.setdefault(name, tables.units[match.group("unit").lower()])
    for section in sections:
        if section.ini and _kind_name(section) in tables.units_sections:
            for key, value in _pairs(section, lines):
                entry, unit = params.get(step_key(key)), tables.units.get(value.lower())
                if entry and unit:
                    found.setdefault(entry[0], unit)
    return found


def _sections(lines: list[str]) -> list[_Section]:
    sections: list[_Section] = []
    for index, line in enumerate(lines):
        header = _HEADER.match(_body(line))
        if header:
            sections.append(_Section(header.group("name").strip(), index))
        elif sections:
            sections[-1].body.append(index)
            if line.strip() and not _COMMENT.match(line) and not _PAIR.match(_body(line)):
                sections[-1].ini = False
    return sections


def _pairs(section: _Section, lines: list[str]) -> list[tuple[str, str]]:
    """The section's (key, value) pairs; a unit in the key ("Volume (uL)=50", "Time [min]")
    goes onto a bare number of its value ("50 µL"), the key is the words before it."""
    units = _tables().units
    found = []
    for index in section.body:
        pair = _PAIR.match(_body(lines[index]))
        if pair and not _COMMENT.match(lines[index]):
            key, value = pair.group("key"), _INLINE_COMMENT.sub("", pair.group("value"))
            unit = _KEY_UNIT.match(key)
            if unit:
                key = unit.group("key")
                value = with_unit(value, units.get(unit.group("unit").strip().lower(), ""))
            found.append((key, value))
    return found


def _op(value: str) -> tuple[str, str] | None:
    """(verb, the words after it) of an op key's value: "Dispense", "Read Absorbance"."""
    verb = step_verb(value)
    if verb:
        return verb, ""
    first, _, rest = value.strip().partition(" ")
    verb = step_verb(first) if first else None
    return (verb, rest.strip()) if verb else None


def _step(section: _Section, lines: list[str]) -> tuple[str, list[tuple[str, str]]] | None:
    """(verb, parameter pairs) of a step section, or None when it names no step kind."""
    if not section.ini:
        return None
    pairs = _pairs(section, lines)
    _, op_keys, params = step_tables()
    for key, value in pairs:
        found = _op(value) if step_key(key) in op_keys else None  # (not "Step=1")
        if found:
            verb, rest = found
            others = [p for p in pairs if p[0] != key]
            if rest and verb == "Read" and not any(
                    params.get(step_key(k), ("",))[0] == "mode" for k, _ in others):
                others.append(("mode", rest))  # "Action=Read Absorbance"
            return verb, others
    verb = step_verb(_kind_name(section))
    return (verb, pairs) if verb and pairs else None


def _title(section: _Section, lines: list[str]) -> str:
    """A section's heading: the name it gives the method ("Name=Caspase-3 assay" under
    [General]: the text's title) or else its own."""
    keys = _tables().title_keys
    return next((value for key, value in _pairs(section, lines)
                 if step_key(key) in keys and value), section.name)


def _comment_lines(lines: list[str], sections: list[_Section]) -> list[int]:
    """The comment lines above the first section and in the method's own sections (a "#"
    line of a section of prose may be its Markdown heading)."""
    first = sections[0].header if sections else len(lines)
    own = [i for section in sections if section.ini for i in section.body]
    return [i for i in [*range(first), *own] if _COMMENT.match(lines[i])]


def _body(line: str) -> str:
    """The line without its ending ("\n", or a Windows file's "\r\n")."""
    return line.rstrip("\r\n")


def _as(words: str, line: str) -> str:
    """``words`` in place of ``line``, with the line's own ending."""
    return words + line[len(_body(line)):]


def _blank(line: str) -> str:
    return _as(" " * len(_body(line)), line)


def ini_methods_as_sentences(text: str) -> str:
    """``text`` with each step section of an INI method file written as its sentence, its
    bench sections as preparation and its comments blank (module doc); ``text`` itself when
    it is no such file."""
    if "[" not in text or "=" not in text:
        return text
    lines = text.splitlines(keepends=True)
    sections = _sections(lines)
    steps = [(section, _step(section, lines)) for section in sections]
    if sum(step is not None for _, step in steps) < 2:
        return text
    declared = _declared_units(lines, sections)
    tables = _tables()
    unit_words = frozenset(tables.units)
    out = list(lines)
    for index in _comment_lines(lines, sections):
        out[index] = _blank(lines[index])
    after_step = False
    for section, step in steps:
        if not section.ini:
            after_step = False
            continue
        bench = step is None and _kind_name(section) in tables.bench
        # a section that opens a run of steps, and each other section, gets a Markdown
        # heading: it ends the section above it (a bench section's scope ends at the first
        # step; a heading per step, "Shake1", was read as a step of its own)
        first = section.header
        if step is None or not after_step:
            name = tables.bench_heading.format(name=section.name) if bench else (
                tables.steps_heading if step is not None else _title(section, lines))
            out[section.header] = _as(f"## {name}", lines[section.header])
            first += 1
        after_step = step is not None
        if step is not None:
            verb, pairs = step
            sentence = step_sentence(verb, step_parameters(pairs, declared, unit_words))
            last = max(i for i in section.body if lines[i].strip())
            source = "".join(lines[first:last + 1]).rstrip("\r\n")
            for offset, part in enumerate(padded(sentence, source).split("\n")):
                out[first + offset] = _as(part, lines[first + offset])  # the breaks stay
        elif bench:
            for index in section.body:
                pair = _PAIR.match(_body(lines[index]))
                if pair and not _COMMENT.match(lines[index]):
                    out[index] = _as(f"{pair.group('lead')}{pair.group('key')}: "
                                     f"{pair.group('value')}", lines[index])
    return "".join(out)
