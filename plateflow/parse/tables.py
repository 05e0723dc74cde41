"""Key-value blocks and table rows rewritten as step sentences, and table column roles."""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.clauses import is_base_verb_start
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.sentences import _split_sentences
from plateflow.parse.verbs import ACTIONS, clause_verb, lemma

_TIMED_ACTIONS = frozenset({"incubate", "shake", "mix", "agitate", "keep", "allow", "develop"})
"""Actions whose row's time and temperature are their own (a wait, a shake), not a new wait."""
_KV_ACTION = ("action", "step", "do", "operation", "task", "what", "procedure")


def key_value_sentences(cells: list[str]) -> list[str]:
    """A key-value block ("action: wash / cycles: 5 / volume: 250 uL") as step sentences."""
    pairs = [cell.split("\x1f", 1) for cell in cells]
    pairs = [(k.strip().lower(), v.strip()) for k, v in pairs if v.strip()]
    action = next((v for k, v in pairs if k in _KV_ACTION), None)
    if action is None:
        return [f"{k}: {v}" for k, v in pairs]
    values = dict(pairs)
    how = values.get("how") or values.get("method")
    text = how if how and is_base_verb_start(how) else action
    verb = (lemma(text.split()[0]) if text.split() else "") or ""
    reagent = next((values[k] for k in ("reagent", "liquid", "solution", "buffer", "what to add")
                    if k in values), None)
    if reagent:
        text += f" with {reagent}" if verb in {"wash", "rinse"} else f" {reagent}"
    for key in ("cycles", "repeats", "times", "washes"):
        if key in values:
            text += f" {values[key]} times"
    for key in ("volume", "vol", "amount"):
        if key in values:
            text += f" ({values[key]} per well)"
    for key in ("time", "duration", "for"):
        if key in values:
            text += f" for {values[key]}"
    for key in ("temperature", "temp", "at"):
        if key in values:
            text += f" at {values[key]}"
    for key in ("speed", "shaking", "rpm", "shake"):
        if key in values:  # ("Speed: 1000 x g" of a spin is a force, no shaking)
            force = re.search(r"\d\s*(?:x\s*)?g\b|\brcf\b", values[key], re.I)
            text += f" at {values[key]}" if force else f", shaking at {values[key]}"
    for key in ("wavelength", "wavelength_nm", "filter", "lambda"):
        if key in values:
            text += f" at {values[key]}"
    for key in ("reference", "ref", "correction"):
        if key in values:
            text += f", reference {values[key]}"
    for key in ("note", "notes", "other", "comment", "conditions", "remark"):
        if key in values:
            text += f", {values[key]}"
    return [text]


_COLUMN_WORDS = [
    ("number", lazy_re(r"^(?:step|#|no\.?|nr\.?|n)$", re.I)),
    ("action", lazy_re(r"action|procedure|description|operation|instruction|task|what|"
                          r"^step\s+\w+|^do$|^activity$", re.I)),
    ("reagent", lazy_re(r"reagent|liquid|solution|add\b", re.I)),
    ("volume", lazy_re(r"vol|amount|µl|ul\b", re.I)),
    ("wells", lazy_re(r"^(?:wells?|well\s*\(s\)|(?:target|destination)(?:\s+wells?)?|where|into|"
                      r"to|(?:plate\s+)?(?:positions?|locations?|area)|columns?\s*/\s*rows?)$",
                      re.I)),
    ("time", lazy_re(r"time|timing|duration|incubation|period|wait", re.I)),
    ("temperature", lazy_re(r"temp|°c|\bdeg", re.I)),
    ("speed", lazy_re(r"shak\w*[\s_(\[]*rpm|^rpm$|^speed\b", re.I)),  # "SHAKE_RPM", "rpm"
    ("note", lazy_re(r"^(?:notes?|comments?|remarks?)$", re.I)),
    ("other", lazy_re(r"other|note|condition|comment|remark|detail|shak|repeat|cycle|"
                         r"wavelength|mix", re.I)),
]


_CELL_QUANTITY = lazy_re(r"\d\s*(?:µ|μ|u)?[lL]\b|\d\s*(?:min|h|°)")
"""A volume or a time in a cell: a row of values, no header (compiled once: every row asks)."""


_SUM_CELL = lazy_re(r"\s*(?:total|sum|subtotal|gesamt|somme)\b", re.I)
_BARE_NUMBER = lazy_re(r"\d+(?:[.,]\d+)?")
"""A cell that is a number alone (a step's number, a volume in the header's unit)."""


def _column_roles(cells: list[str]) -> dict[int, str] | None:
    """Column roles of a step-table header row, or None when the row is no header."""
    if any(_CELL_QUANTITY.search(c) for c in cells) or any(_BARE_NUMBER.fullmatch(c.strip())
                                                           for c in cells):
        return None  # a row of values ("2 | FRAP reagent | 300 | ..."): no header
    roles: dict[int, str] = {}
    for index, cell in enumerate(cells):
        for role, regex in _COLUMN_WORDS:
            if regex.search(cell.strip()):
                roles[index] = role
                break
    if "action" not in roles.values() and "reagent" in roles.values():
        for index, role in roles.items():
            if role == "reagent":
                roles[index] = "action"
                break
    if "action" in roles.values() and len(roles) >= 2:
        return roles
    return None


_WASH_COUNT = lazy_re(
    r"(?:,\s*)?\b(?:(?P<n>\d{1,2})\s*(?:[x×]\s*)?(?:washes|wash\s+cycles|washings|cycles)|"
    r"wash(?:es)?\s*[x×]\s*(?P<m>\d{1,2}))\b", re.I)
"""A step-table cell that counts washes ("Wash Buffer, 4 washes", "wash x 3", "3x washes")."""


_CYCLES_VOLUME = lazy_re(r"^\s*(?P<n>\d{1,2})\s*[x×]\s*(?P<v>\d[\d.,]*\s*(?:µ|μ|u)?[lL]\b.*)$")
"""A volume cell that counts cycles: "2 x 400 µL", "4× 300 µl"."""
_WASH_WORD = lazy_re(r"\bwash|\brinse|\bpbs-?t\b|\btbs-?t\b|\bpbst\b|\btbst\b", re.I)
_ARROW_PAIRS = lazy_re(r"\s*[,;]\s*(?=[^,;]*->)")
"""Between the "liquid -> wells" pairs of one cell."""
_DEADLINE_CELL = lazy_re(r"^\s*(?:within|no\s+later\s+than|before|at\s+most|max(?:imum)?\.?)\b",
                         re.I)


@cache
def _when_cell() -> re.Pattern[str]:
    """A time cell that says when the row is done ("Day 2, 09:00", "Day 1 → Day 2", "Mon
    morning", "~16:00 (day 1)"): a day label, a weekday (``lexicon/weekdays.yaml``) or a part
    of the day, perhaps with a clock, and no length of time at all."""
    data = lexicon("weekdays.yaml")
    days = trie_alternation(data["days"] + data["parts_of_day"], gap=r"\s+")
    label = rf"(?:(?:day|d)\s*\d{{1,2}}|(?:{days})\b\.?)"
    clock = r"(?:[~≈]\s*)?(?:[01]?\d|2[0-3])[:.h][0-5]\d(?:\s*(?:am|pm|h)\b)?"
    piece = rf"(?:{label}|{clock})"
    return re.compile(rf"\W*(?:{piece}[\s,;/()~]*(?:(?:→|->|[-–—]|\bto\b|\buntil\b)[\s(]*)?)*"
                      rf"{label}[\s\W]*(?:{piece}[\s\W]*)*", re.I)


_COUNT_CELL = lazy_re(r"\s*(?:(?P<n>\d{1,2})\s*(?:[x×]|times|cycles|washes|rounds)"
                      r"|[x×]\s*(?P<m>\d{1,2}))\s*\.?", re.I)
"""A time cell that counts ("3x", "x 4", "2 cycles"): how often the row's action runs."""
_COUNTED = lazy_re(r"\d\s*(?:[x×]|times|cycles)(?!\w)", re.I)


def _row_sentence(cells: list[str], roles: dict[int, str]) -> str:
    """One step-table row as a sentence: "Add X (100 µL per well). Incubate 1 h at RT, ..."."""
    def cell(role: str) -> str:
        for index, name in roles.items():
            if name == role and index < len(cells):
                value = cells[index].strip()
                if value and not re.fullmatch(r"[-–—/]+|n/?a|none", value, re.I):
                    return value
        return ""

    if any(_SUM_CELL.match(c) for c in cells):
        return ""  # "| Total vol | 310 |": the table's sum, no step of its own
    action, volume, wells = cell("action"), cell("volume"), cell("wells")
    time, temperature, other = cell("time"), cell("temperature"), cell("other")
    reagent, speed = cell("reagent"), cell("speed")
    verb = clause_verb(action) if action else None
    if reagent and verb is not None:
        # "DISPENSE | INDUCTION BUFFER | 10": the action column's verb, the reagent column's
        # liquid ("WASH | PBS-T": a wash with it)
        action += f" with {reagent}" if ACTIONS.get(verb.lemma) == "wash" else f" {reagent}"
    note = cell("note")
    if note:
        # a "Notes" cell: its first sentence may say how ("orbital shaker, 450 rpm"); the
        # sentences after it are the writer's remarks ("If they are clumpy, check ...")
        first_end = _split_sentences(note)[0][1]
        other = ", ".join(t for t in (other, note[:first_end].strip().rstrip(".")) if t)
    cycles = _CYCLES_VOLUME.match(volume)
    if action and cycles and _WASH_WORD.search(action) and clause_verb(action) is None:
        # "Wash buffer | 4 x 400 µL": four washes of 400 µL, not an addition of the buffer
        action = f"Wash {cycles.group('n')} times with {cycles.group('v')} {action}"
        volume = ""
    if time and _when_cell().fullmatch(time):
        # "Day 2, 09:00 | Medium change: aspirate": a schedule's column of when, not a wait
        time = ""
    if _DEADLINE_CELL.match(time):
        # "Read 450 nm | - | within 30 min of step 9": a limit of the row's step, no wait
        other, time = ", ".join(t for t in (time, other) if t), ""
    counted = _COUNT_CELL.fullmatch(time)
    if counted and action and not _COUNTED.search(action):
        # "Wash | 250 µL | 3x | -": a count in the time column is how often, not how long
        action, time = f"{action} {counted.group('n') or counted.group('m')} times", ""
    if not time:
        temperature = ""  # a temperature with no time ("Wash | 300 µL | - | RT") times no wait
    if action and not is_base_verb_start(action) and clause_verb(action) is None:
        washes = _WASH_COUNT.search(action)
        if washes:
            # "Wash Buffer, 4 washes": the row is a wash of that liquid, not an addition of it
            count = washes.group("n") or washes.group("m")
            liquid = re.sub(r"^(?:with|of|in)\s+", "", (action[:washes.start()]
                            + action[washes.end():]).strip(" ,;:-"), flags=re.I)
            action = f"Wash {count} times" + (f" with {liquid}" if liquid else "")
        elif volume and not wells and len(pairs := _ARROW_PAIRS.split(action)) >= 2 and all(
                "->" in pair for pair in pairs):
            # "samples -> sample wells, buffer alone -> blank wells | 20 uL": one addition each
            return " ".join(f"Add {volume} {pair.strip()}." for pair in pairs)
        else:
            action = f"Add {action}"
    first = action
    if wells and re.fullmatch(r"all|every|each|(?:the\s+)?(?:entire|whole)\s+plate", wells, re.I):
        first += " to all wells"
    elif wells and not re.search(r"\b(?:wells?|columns?|cols?|rows?|[A-P]\d{1,2})\b", wells,
                                 re.I):
        first += f" to the {wells} wells"  # "standards", "S, U and B": names of well groups
    elif wells and not re.match(r"(?:to|into|in)\b", wells, re.I):
        first += f" to {wells}"  # "columns 1-11", "all wells", "the S wells"
    elif wells:
        first += f" {wells}"
    if volume:
        first += f" ({volume} per well)"
    wait = ""
    own = clause_verb(action) if action and (time or temperature) else None
    if speed and not re.search(r"\d", speed):
        other = ", ".join(x for x in (speed, other) if x)  # "orbital", "yes": a remark
    elif speed and verb is not None and ACTIONS.get(verb.lemma) in {"shake", "mix", "agitate"}:
        first += f" at {speed}"  # "SHAKE | 1 MIN | 600 rpm": the shake's own speed
    elif speed:
        other = ", ".join(x for x in (f"shaking at {speed}", other) if x)  # a shaken wait
    if own is not None and ACTIONS.get(own.lemma) in _TIMED_ACTIONS:
        # "incubate, lid on | - | 30 min | 37C", "mix on plate shaker | - | 30 s": the row's
        # own verb takes the time, no second wait after it
        first += (f" for {time}" if time else "") + (f" at {temperature}" if temperature else "")
        time = temperature = ""
    if time or temperature:
        wait = "Incubate" + (f" for {time}" if time else "") + (
            f" at {temperature}" if temperature else "") + (f", {other}" if other else "")
    elif other:
        first += f", {other}"
    return f"{first}. {wait}".strip()
