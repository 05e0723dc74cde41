"""Benchmark cases: a protocol text, its expected steps (FORMAT.md v1) and a plate layout.

A cases folder holds ``NAME.txt`` + ``NAME.json`` pairs, optionally with a layout
``NAME_layout.csv`` (or ``NAME_layout.json``) beside them.  A case without a
layout runs on :func:`plateflow.model.layout.default_layout` (the whole 96-well
plate as one pooled sample), so third-party sets that ship no layouts still run.

Expected results are checked against the benchmark format when loaded, so a typo
in a label (``"volume_ml"``, ``"temperature": 37``) is reported with its file and
step instead of silently scoring as "not stated".
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from plateflow.errors import InputError, LayoutError
from plateflow.evaluation.score import OP_PARAMS, PHRASE_PARAMS
from plateflow.evaluation.score_wells import well_set
from plateflow.model.layout import PlateLayout, default_layout
from plateflow.model.layout_io import read_layout

FORMAT_PARAMS: dict[str, frozenset[str]] = {op: frozenset(params)
                                              for op, params in OP_PARAMS.items()}
"""The operations of the format (v1.1) and the parameters each may state: the score's own
table (:data:`plateflow.evaluation.score.OP_PARAMS`), so that a case the score can read is
never refused as malformed (v1.1 added ``wells``)."""


CASE_KEYS = frozenset({"id", "source", "assay", "notes", "manual", "instrument"})

EXCLUDE_MARK = "EXCLUDE"
"""A case whose ``notes`` start with this word is kept as a negative example, not scored."""


@dataclass(frozen=True)
class Case:
    """One benchmark case, loaded and checked."""

    id: str
    text: str
    expected: dict[str, Any]
    layout: PlateLayout
    path: Path
    layout_path: Path | None = None
    excluded: bool = False
    meta: dict[str, Any] = field(default_factory=dict)
    layout_error: str | None = None
    """Why the case's layout file did not read (only when loaded with ``keep_layout_error``;
    :attr:`layout` is then the default layout): a score reports it as the case's error."""

    @property
    def expected_steps(self) -> list[dict[str, Any]]:
        return list(self.expected.get("instrument", []))


def _is_number(value: Any) -> bool:
    return (isinstance(value, int | float) and not isinstance(value, bool)
            and math.isfinite(value))


def _value_problem(param: str, value: Any) -> str | None:
    """Why ``value`` is not a valid expected form for ``param`` (None when it is)."""
    if param in PHRASE_PARAMS:
        if not isinstance(value, list) or not value:
            return "must be a non-empty list of lowercase phrases"
        for phrase in value:
            if not isinstance(phrase, str) or not phrase.strip():
                return f"phrase {phrase!r} is not a non-empty string"
            if phrase != phrase.lower():
                return f"phrase {phrase!r} must be lowercase"
        return None
    if param == "wells":
        if isinstance(value, list) and value and well_set(value) is not None:
            return None
        return 'must be a non-empty list of well names or ranges ("A1", "B02", "B2-G11")'
    if param == "temperature_c" and value == "RT":
        return None
    if _is_number(value):
        return None
    if isinstance(value, list):
        if value and all(_is_number(v) for v in value):
            return None
        return "a list must hold one or more plain numbers"
    if isinstance(value, dict):
        if set(value) != {"min", "max"}:
            return 'a range must have exactly the keys "min" and "max"'
        low, high = value["min"], value["max"]
        if not (_is_number(low) and _is_number(high)):
            return "range bounds must be numbers"
        if low > high:
            return f"range min {low} is above max {high}"
        return None
    hint = ' (or "RT")' if param == "temperature_c" else ""
    return f"must be a number, a list of numbers or {{\"min\": A, \"max\": B}}{hint}"


def format_problems(data: Any) -> list[str]:
    """Every way ``data`` departs from the case format, v1.1 (empty when valid)."""
    if not isinstance(data, dict):
        return ["the case must be a JSON object"]
    problems: list[str] = []
    for key in ("id", "instrument"):
        if key not in data:
            problems.append(f"missing key '{key}'")
    for key in sorted(set(data) - CASE_KEYS):
        problems.append(f"unknown key '{key}' (allowed: {', '.join(sorted(CASE_KEYS))})")
    for key in ("id", "source", "assay", "notes"):
        if key in data and not isinstance(data[key], str):
            problems.append(f"'{key}' must be a string")
    manual = data.get("manual", [])
    if not isinstance(manual, list) or not all(isinstance(m, str) for m in manual):
        problems.append("'manual' must be a list of strings")
    steps = data.get("instrument", [])
    if not isinstance(steps, list):
        return [*problems, "'instrument' must be a list of steps"]
    for number, step in enumerate(steps, start=1):
        where = f"instrument step {number}"
        if not isinstance(step, dict) or "op" not in step:
            problems.append(f"{where}: must be an object with an 'op'")
            continue
        op = step["op"]
        if op not in FORMAT_PARAMS:
            problems.append(f"{where}: unknown op {op!r} (use one of {', '.join(FORMAT_PARAMS)})")
            continue
        for param, value in step.items():
            if param == "op":
                continue
            if param not in FORMAT_PARAMS[op]:
                allowed = ", ".join(sorted(FORMAT_PARAMS[op])) or "none"
                problems.append(f"{where} ({op}): unknown parameter '{param}' (allowed: {allowed})")
                continue
            problem = _value_problem(param, value)
            if problem:
                problems.append(f"{where} ({op}): {param} {problem}")
    return problems


def find_layout(protocol_path: Path) -> Path | None:
    """The layout file beside a case (``NAME_layout.csv`` or ``.json``), if any."""
    for suffix in ("_layout.csv", "_layout.json"):
        candidate = protocol_path.with_name(protocol_path.stem + suffix)
        if candidate.is_file():
            return candidate
    return None


def load_case(protocol_path: Path, *, keep_layout_error: bool = False) -> Case:
    """Load one case from its ``NAME.txt`` path; raises InputError naming the file.

    ``keep_layout_error``: a layout that does not read is kept as the case's
    :attr:`Case.layout_error` instead (a score needs the text, not the layout, and one bad
    layout must not stop a set)."""
    json_path = protocol_path.with_suffix(".json")
    if not json_path.is_file():
        raise InputError(f"case {protocol_path.stem}: {json_path.name} (expected steps) is missing")
    try:
        text = protocol_path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise InputError(f"{protocol_path} is not UTF-8 text") from None
    try:
        expected = json.loads(json_path.read_text(encoding="utf-8-sig"))
    except json.JSONDecodeError as exc:
        raise InputError(f"{json_path}: line {exc.lineno}: {exc.msg}") from None
    problems = format_problems(expected)
    if problems:
        shown = "; ".join(problems[:3]) + (f" (+{len(problems) - 3} more)" if len(problems) > 3
                                            else "")
        raise InputError(f"{json_path}: not in the benchmark format: {shown}")
    layout_path = find_layout(protocol_path)
    layout, layout_error = default_layout(), None
    if layout_path is not None:
        try:
            layout = read_layout(layout_path)
        except LayoutError as exc:
            if not keep_layout_error:
                raise InputError(f"{layout_path}: {exc}") from None
            layout_error = f"LayoutError: {exc}"
    notes = expected.get("notes", "")
    return Case(
        id=str(expected.get("id") or protocol_path.stem),
        text=text,
        expected=expected,
        layout=layout,
        path=protocol_path,
        layout_path=layout_path,
        excluded=notes.lstrip().upper().startswith(EXCLUDE_MARK),
        layout_error=layout_error,
    )


def load_cases(directory: Path, *, include_excluded: bool = False,
               only: list[str] | None = None, keep_layout_errors: bool = False) -> list[Case]:
    """All cases of a folder in name order; EXCLUDE-marked ones only when asked
    (``keep_layout_errors``: see :func:`load_case`).

    ``only`` keeps the cases whose id is listed (unknown ids are an error, so a
    typo never silently shrinks a sweep).
    """
    directory = Path(directory)
    if not directory.is_dir():
        raise InputError(f"cases folder {directory} does not exist")
    texts = sorted(p for p in directory.glob("*.txt") if p.with_suffix(".json").is_file())
    if not texts:
        raise InputError(
            f"{directory} holds no cases: expected NAME.txt + NAME.json pairs (FORMAT.md v1)"
        )
    cases = [load_case(p, keep_layout_error=keep_layout_errors) for p in texts]
    if only:
        known = {c.id for c in cases}
        unknown = [name for name in only if name not in known]
        if unknown:
            raise InputError(f"unknown case id(s): {', '.join(unknown)} in {directory}")
        cases = [c for c in cases if c.id in only]
    if not include_excluded:
        cases = [c for c in cases if not c.excluded]
    return cases
