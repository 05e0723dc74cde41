"""A robot protocol's runtime parameters, read at their defaults.

Opentrons Flex and OT-2 protocols describe their runtime parameters ("| num_sample_cols |
Number of sample columns | int | 4 | 1 - 10 |", "mix_rpm (default 1000)") and then
say their steps in those names: "into columns 3 to 2 + num_sample_cols", "shake 30 s at
mix_rpm", "sample column n into assay column 2 + n, for n = 1 .. num_sample_cols".  The
parameters are context; the run they describe is the one at the defaults.  So
:func:`with_parameter_defaults` writes each use of a parameter as its default value
(with a sum beside it worked out, and the unit the name ends in: ``mix_rpm`` is rpm), and
a line counted by a loop variable as the lines it runs over ("columns 3 to 6").  The
lines that define the parameters are left as written.  A text without the word "default"
(or an underscore and an "=") comes back unchanged at the cost of a few substring tests.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re

_NAME = r"[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)+"
"""A parameter's variable name: words joined by underscores ("num_sample_cols", "NUM_COLS")."""
_NUMBER = r"\d+(?:\.\d+)?"
_INLINE = lazy_re(
    rf"(?<![\w`])`?(?P<name>{_NAME})`?[^\n|]{{0,60}}?\bdefault(?:s|\s+value)?\b\s*"
    rf"(?:[:=]|is|of)?\s*`?(?P<value>{_NUMBER})(?![\w.])")
""" "num_sample_cols (int, default 4)", "`mix_rpm`: default = 1000"."""
_API_CALL = lazy_re(
    rf"\bvariable_name\s*=\s*[\"'](?P<name>{_NAME})[\"'][^\n)]*?\bdefault\s*=\s*"
    rf"(?P<value>{_NUMBER})(?![\w.])")
""" "parameters.add_int(variable_name="sample_cols", ..., default=3)": the Opentrons API's
own definition (its keyword names are no parameters)."""
_ASSIGNED = lazy_re(
    rf"^\s*(?:[-*•]\s*)?`?(?P<name>{_NAME})`?\s*[=:]\s*`?(?P<value>{_NUMBER})`?(?![\w.])")
""" "NUM_COLS = 6   # sample columns", "- `mix_rpm`: 1000": a definition line of its own."""
_CELLS = lazy_re(r"\s*\|\s*")
_UNITS = {"rpm": "rpm", "ul": "µL", "uL": "µL", "s": "s", "sec": "s", "secs": "s",
          "min": "min", "mins": "min", "h": "h", "c": "°C", "degc": "°C", "nm": "nm"}
"""The unit a parameter's name ends in ("mix_rpm", "vol_ul", "incubation_min")."""
_UNIT_NEXT = lazy_re(r"\s*(?:rpm|µl|ul|μl|s\b|sec|min|h\b|hours?|°|nm|x\s*g)", re.I)
_LOOP = lazy_re(
    r"\b(?P<kind>columns?|rows?)\s+(?:(?P<base>\d{1,2})\s*\+\s*)?(?P<var>[a-z])\b"
    r"(?P<mid>(?:(?!\b(?:columns?|rows?)\b)[^.;\n]){0,60}?)"
    r",?\s*(?:for\s+(?:each\s+)?|\(\s*)(?P=var)\s*(?:=|in)\s*(?P<lo>\d{1,2})\s*(?:\.\.\.?|…|to|-|–)\s*"
    r"(?P<hi>\d{1,2})\b\s*\)?")
""" "column 2 + n, for n = 1 .. 4": the columns 3 to 6, one per value of the loop (the
line nearest the loop: "sample column n to assay column n" counts the assay's)."""


def _table_defaults(lines: list[str]) -> tuple[dict[str, float], set[int]]:
    """Defaults of a table whose header has a "default" column, and its row numbers."""
    found: dict[str, float] = {}
    rows: set[int] = set()
    column = None
    for number, line in enumerate(lines):
        if "|" not in line:
            column = None
            continue
        cells = [c.strip().strip("`") for c in _CELLS.split(line.strip().strip("|"))]
        if column is None:
            column = next((i for i, c in enumerate(cells) if c.lower().startswith("default")),
                          None)
            if column is not None:
                rows.add(number)
            continue
        rows.add(number)
        if column < len(cells) and re.fullmatch(_NUMBER, cells[column]):
            name = next((c for c in cells if re.fullmatch(_NAME, c)), None)
            if name:
                found[name] = float(cells[column])
    return found, rows


def _number(value: float) -> str:
    return str(int(value)) if value == int(value) else f"{value:g}"


def _unit(name: str) -> str:
    return _UNITS.get(name.rsplit("_", 1)[-1], "")


def _use_pattern(names: list[str]) -> re.Pattern[str]:
    alternation = "|".join(sorted(map(re.escape, names), key=len, reverse=True))
    return re_compile(
        # a minus only with spaces round it: "columns 1-num_cols" is a range, not 1 - 3
        rf"(?:(?P<a>{_NUMBER})\s*(?P<op1>[+*×])\s*)?`?\b(?P<name>{alternation})\b`?"
        rf"(?:(?:\s*(?P<op2>[+*×])|\s+(?P<minus>-))\s*(?P<b>{_NUMBER})(?!\w|\.\d))?")


def _apply(op: str, a: float, b: float) -> float:
    return a + b if op == "+" else a - b if op == "-" else a * b


def with_parameter_defaults(text: str) -> str:
    """``text`` with its runtime parameters' uses written as their defaults (see above)."""
    if "efault" not in text and not ("_" in text and "=" in text):
        return text
    lines = text.split("\n")
    defaults, rows = _table_defaults(lines)
    for number, line in enumerate(lines):
        called = _API_CALL.search(line) if "variable_name" in line else None
        if called:
            defaults.setdefault(called.group("name"), float(called.group("value")))
            rows.add(number)
            continue
        for match in _INLINE.finditer(line):
            defaults.setdefault(match.group("name"), float(match.group("value")))
            rows.add(number)
        if "=" in line or ":" in line:
            assigned = _ASSIGNED.match(line)
            if assigned:
                defaults.setdefault(assigned.group("name"), float(assigned.group("value")))
                rows.add(number)
    if not defaults:
        return text
    use = _use_pattern(list(defaults))

    def value_of(match: re.Match[str]) -> str:
        name = match.group("name")
        value = defaults[name]
        if match.group("a"):
            value = _apply(match.group("op1"), float(match.group("a")), value)
        if match.group("b"):
            value = _apply(match.group("op2") or "-", value, float(match.group("b")))
        unit = _unit(name)
        follows = match.string[match.end():]
        return _number(value) + (f" {unit}" if unit and not _UNIT_NEXT.match(follows) else "")

    def loop(match: re.Match[str]) -> str:
        base, lo, hi = (int(match.group(k) or 0) for k in ("base", "lo", "hi"))
        kind = match.group("kind").rstrip("s") + "s"
        return f"{kind} {base + lo} to {base + hi}{match.group('mid')}"

    out = []
    for number, line in enumerate(lines):
        if number not in rows:
            line = use.sub(value_of, line)
            if " for " in line or "(" in line:
                line = _LOOP.sub(loop, line)
        out.append(line)
    return "\n".join(out)


__all__ = ["with_parameter_defaults"]
