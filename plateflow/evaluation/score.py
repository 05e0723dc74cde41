"""The benchmark score of FORMAT.md v1.1: normalization, alignment, T/C/P, per-op misses.

This is the one implementation of the structured-layer score; ``plateflow score``,
the evaluation harness (:mod:`plateflow.evaluation.metrics`) and reports all call it.

* :func:`normalize` applies the format's six rules, in the v1.1 order, to a list of steps
  (expected and predicted alike): unknown ops dropped, wash liquid added then removed
  becomes a wash, a remove before a wash dropped, consecutive washes of one volume and
  the same wells merge (repeats add up), consecutive sample-like dispenses of one volume
  merge, and a merged step's ``wells`` is the union of its parts' wells.
* :func:`score_case` aligns the two lists in order with a dynamic program that
  maximizes the credit C (ties: the smaller penalty P), a pair needing the same op;
  a pair earns 1 plus 1 per expected parameter the prediction satisfies; every
  unpaired prediction costs 1 plus 1 per parameter it states; the case scores
  ``max(C - P, 0) / T``.  A case with no expected step (a negative example such as
  a text that stops before any plate step) scores 1 for an empty prediction and 0
  otherwise.
* :func:`score_dir` scores a folder of ``NAME.txt`` + ``NAME.json`` cases with any
  prediction function.

Values: an expected number must be matched within relative 1e-6, a list of numbers
by any one of them, ``{"min": A, "max": B}`` by a value inside, ``"RT"`` by 18-25 °C,
phrase lists by a predicted text containing one phrase (case, white space and
hyphens folded), ``wells`` by a predicted list naming exactly the same set of wells
(order ignored, ``A01`` = ``A1``; a written range ``B2-G11`` is its rectangle).  A
predicted list satisfies an expectation when all its elements do; a predicted range
when both its ends do.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

from plateflow.evaluation.score_wells import _merge_wells, _same_wells, stated, well_set
from plateflow.model.scoring import CaseScore, OpMisses, ScoreSummary

OP_PARAMS: dict[str, tuple[str, ...]] = {
    "dispense": ("reagent", "volume_ul", "wells"),
    "transfer": ("reagent", "volume_ul", "wells"),
    "remove": ("wells",),
    "wash": ("repeats", "volume_ul", "reagent", "wells"),
    "incubate": ("duration_s", "temperature_c", "shake_rpm"),
    "shake": ("duration_s", "speed_rpm"),
    "read": ("mode", "wavelength_nm", "reference_nm", "excitation_nm", "emission_nm"),
}
"""The operations of the format and the parameters each one may state."""

PHRASE_PARAMS = frozenset({"reagent", "mode"})
REL_TOL = 1e-6
ROOM_TEMPERATURE = (18.0, 25.0)
SAMPLE_LIKE = ("standard", "sample", "calibrant", "calibrator", "blank", "control", "specimen",
               "unknown")


def fold(text: str) -> str:
    """Lower case, hyphens and white space folded to single spaces."""
    return " ".join(re.sub(r"[-\s]+", " ", text.lower()).split())


def _phrases(value: Any) -> list[str]:
    if isinstance(value, str):
        return [value]
    if isinstance(value, list):
        return [v for v in value if isinstance(v, str)]
    return []


def _mentions(value: Any, word: str) -> bool:
    return any(word in fold(p) for p in _phrases(value))


def _sample_like(value: Any) -> bool:
    phrases = _phrases(value)
    return bool(phrases) and any(w in fold(p) for p in phrases for w in SAMPLE_LIKE)


def _params(step: dict[str, Any]) -> list[str]:
    return [p for p in OP_PARAMS.get(step.get("op"), ()) if stated(step, p)]


# --- normalization ------------------------------------------------------------------------

def _add_counts(a: Any, b: Any) -> Any:
    """Sum of two repeat counts in any expected form (number, list, range)."""
    a = 1 if a is None else a
    b = 1 if b is None else b
    if isinstance(a, dict) or isinstance(b, dict):
        lo_a, hi_a = (a["min"], a["max"]) if isinstance(a, dict) else (_lo(a), _hi(a))
        lo_b, hi_b = (b["min"], b["max"]) if isinstance(b, dict) else (_lo(b), _hi(b))
        return {"min": lo_a + lo_b, "max": hi_a + hi_b}
    if isinstance(a, list) or isinstance(b, list):
        left = a if isinstance(a, list) else [a]
        right = b if isinstance(b, list) else [b]
        sums = sorted({x + y for x in left for y in right if _is_number(x) and _is_number(y)})
        return sums if sums else a
    if _is_number(a) and _is_number(b):
        return a + b
    return a


def _lo(value: Any) -> float:
    return min(value) if isinstance(value, list) and value else value


def _hi(value: Any) -> float:
    return max(value) if isinstance(value, list) and value else value


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _join_reagents(a: Any, b: Any) -> Any:
    if isinstance(a, list) or isinstance(b, list):
        merged = list(_phrases(a))
        for phrase in _phrases(b):
            if phrase not in merged:
                merged.append(phrase)
        return merged
    if a is None:
        return b
    if b is None or fold(str(a)) == fold(str(b)):
        return a
    return f"{a} / {b}"


def normalize(steps: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The format's normalization rules 1-6, in the v1.1 order, on a copy of ``steps``."""
    out = [dict(s) for s in steps if isinstance(s, dict) and s.get("op") in OP_PARAMS]
    # 2. wash liquid dispensed, then removed, is one wash (v1.1: before rule 3, so that
    #    "remove, then dispense wash buffer and remove it" is one wash, as written)
    folded: list[dict[str, Any]] = []
    index = 0
    while index < len(out):
        step = out[index]
        if (step["op"] == "dispense" and _mentions(step.get("reagent"), "wash")
                and index + 1 < len(out) and out[index + 1]["op"] == "remove"):
            wash = {"op": "wash", "repeats": 1, "reagent": step.get("reagent")}
            for param in ("volume_ul", "wells"):
                if stated(step, param):
                    wash[param] = step[param]
            folded.append(wash)
            index += 2
            continue
        folded.append(step)
        index += 1
    # 3. a remove directly followed by a wash is dropped
    folded = [s for i, s in enumerate(folded)
              if not (s["op"] == "remove" and i + 1 < len(folded)
                      and folded[i + 1]["op"] == "wash")]
    # 4. consecutive washes of equal (or unstated) volume and wells merge (6: wells unite)
    merged: list[dict[str, Any]] = []
    for step in folded:
        last = merged[-1] if merged else None
        if step["op"] == "wash" and last is not None and last["op"] == "wash" and (
                not stated(step, "volume_ul") or not stated(last, "volume_ul")
                or step["volume_ul"] == last["volume_ul"]) and _same_wells(last, step):
            last["repeats"] = _add_counts(last.get("repeats"), step.get("repeats"))
            _merge_wells(last, step)
            if not stated(last, "volume_ul") and stated(step, "volume_ul"):
                last["volume_ul"] = step["volume_ul"]
            if stated(step, "reagent"):
                last["reagent"] = _join_reagents(last.get("reagent"), step["reagent"])
            continue
        merged.append(step)
    # 5. consecutive sample-like dispenses of one volume merge (6: their wells unite)
    result: list[dict[str, Any]] = []
    for step in merged:
        last = result[-1] if result else None
        if (step["op"] == "dispense" and last is not None and last["op"] == "dispense"
                and step.get("volume_ul") == last.get("volume_ul")
                and _sample_like(step.get("reagent")) and _sample_like(last.get("reagent"))):
            last["reagent"] = _join_reagents(last.get("reagent"), step.get("reagent"))
            _merge_wells(last, step)
            continue
        result.append(step)
    return result


# --- value matching -----------------------------------------------------------------------

def _number(value: Any) -> float | None:
    if _is_number(value):
        return float(value)
    if isinstance(value, str):
        try:
            number = float(value.strip())
        except ValueError:
            return None
        return number if math.isfinite(number) else None
    return None


def _close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=REL_TOL, abs_tol=1e-9)


def _accepts(expected: Any, value: float, param: str) -> bool:
    if param == "temperature_c" and expected == "RT":
        low, high = ROOM_TEMPERATURE
        return low - 1e-9 <= value <= high + 1e-9
    if isinstance(expected, dict):
        low, high = _number(expected.get("min")), _number(expected.get("max"))
        if low is None or high is None:
            return False
        slack = REL_TOL * max(abs(low), abs(high), 1.0)
        return low - slack <= value <= high + slack
    if isinstance(expected, list):
        return any(_accepts(e, value, param) for e in expected)
    number = _number(expected)
    return number is not None and _close(number, value)


def satisfies(param: str, expected: Any, predicted: Any) -> bool:
    """Whether a predicted value satisfies an expected one (see the module doc)."""
    if predicted is None:
        return False
    if param == "wells":
        wanted, named = well_set(expected), well_set(predicted)
        return wanted is not None and named is not None and wanted == named
    if param in PHRASE_PARAMS:
        if isinstance(predicted, list):
            predicted = " ".join(str(p) for p in predicted)
        if not isinstance(predicted, str):
            return False
        text = fold(predicted)
        return any(fold(phrase) in text for phrase in _phrases(expected) if fold(phrase))
    if param == "temperature_c" and isinstance(predicted, str) and fold(predicted) in {
            "rt", "room temperature", "ambient", "ambient temperature", "r.t."}:
        predicted = 20.0
    if isinstance(predicted, dict):
        ends = [_number(predicted.get("min")), _number(predicted.get("max"))]
        return all(e is not None and _accepts(expected, e, param) for e in ends)
    if isinstance(predicted, list):
        numbers = [_number(v) for v in predicted]
        return bool(numbers) and all(n is not None and _accepts(expected, n, param)
                                     for n in numbers)
    number = _number(predicted)
    return number is not None and _accepts(expected, number, param)


# --- alignment ----------------------------------------------------------------------------

def _pair_credit(expected: dict[str, Any], predicted: dict[str, Any]) -> tuple[int, list[str]]:
    missed = [p for p in _params(expected) if not satisfies(p, expected[p], predicted.get(p))]
    return 1 + len(_params(expected)) - len(missed), missed


def _cost(step: dict[str, Any]) -> int:
    return 1 + len(_params(step))


def align(expected: list[dict[str, Any]], predicted: list[dict[str, Any]]
          ) -> list[tuple[int, int]]:
    """Order-preserving pairs (i, j) of equal op that maximize C, then minimize P."""
    n, m = len(expected), len(predicted)
    credit = [[_pair_credit(e, p)[0] if e["op"] == p["op"] else None for p in predicted]
              for e in expected]
    best = [[(0, 0)] * (m + 1) for _ in range(n + 1)]
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            options = [best[i - 1][j], best[i][j - 1]]
            gain = credit[i - 1][j - 1]
            if gain is not None:
                c, kept = best[i - 1][j - 1]
                options.append((c + gain, kept + _cost(predicted[j - 1])))
            best[i][j] = max(options)
    pairs: list[tuple[int, int]] = []
    i, j = n, m
    while i > 0 and j > 0:
        gain = credit[i - 1][j - 1]
        if gain is not None:
            c, kept = best[i - 1][j - 1]
            if best[i][j] == (c + gain, kept + _cost(predicted[j - 1])):
                pairs.append((i - 1, j - 1))
                i, j = i - 1, j - 1
                continue
        if best[i][j] == best[i - 1][j]:
            i -= 1
        else:
            j -= 1
    return pairs[::-1]


def _steps(data: Any) -> list[dict[str, Any]]:
    if isinstance(data, dict):
        data = data.get("instrument", [])
    return [s for s in data if isinstance(s, dict)] if isinstance(data, list) else []


def score_case(expected: dict[str, Any] | list[dict[str, Any]],
               predicted: dict[str, Any] | list[dict[str, Any]], case: str = "") -> CaseScore:
    """Score one prediction against one expected result (both FORMAT.md dicts or step lists).

    Returns T, C, P, the score ``max(C - P, 0) / T``, the alignment and per-op misses.
    """
    exp = normalize(_steps(expected))
    pred = normalize(_steps(predicted))
    pairs = align(exp, pred)
    misses: dict[str, OpMisses] = {}
    t = sum(_cost(s) for s in exp)
    c = 0
    paired_e = {i for i, _ in pairs}
    paired_p = {j for _, j in pairs}
    for i, j in pairs:
        gain, missed = _pair_credit(exp[i], pred[j])
        c += gain
        for param in missed:
            entry = misses.setdefault(exp[i]["op"], OpMisses())
            entry.params[param] = entry.params.get(param, 0) + 1
    for i, step in enumerate(exp):
        if i not in paired_e:
            misses.setdefault(step["op"], OpMisses()).missing += 1
    p = 0
    for j, step in enumerate(pred):
        if j not in paired_p:
            p += _cost(step)
            misses.setdefault(step["op"], OpMisses()).extra += 1
    score = (1.0 if not pred else 0.0) if t == 0 else max(c - p, 0) / t
    return CaseScore(case=case, t=t, c=c, p=p, score=score, negative=t == 0, misses=misses,
                     pairs=pairs, expected=exp, predicted=pred)


PredictFn = Callable[[str], Any]
"""Protocol text -> a FORMAT.md prediction dict (or a StructuredProtocol)."""


def summarize(cases: list[CaseScore]) -> ScoreSummary:
    """The mean score and the count of exact cases of a list of case scores."""
    mean = sum(c.score for c in cases) / len(cases) if cases else 0.0
    return ScoreSummary(cases=cases, mean=mean, exact=sum(1 for c in cases if c.exact))


def score_dir(cases_dir: str | Path, predict_fn: PredictFn) -> ScoreSummary:
    """Score ``predict_fn`` on every ``NAME.txt`` + ``NAME.json`` case of a folder.

    Negative examples (no expected step, e.g. marked EXCLUDE) are scored too: an empty
    prediction is right.  A prediction that raises scores as an empty prediction and
    keeps the error message in :attr:`CaseScore.error`; so does a case whose layout does
    not read (the other cases are still scored).
    """
    from plateflow.evaluation.cases import load_cases
    from plateflow.model.protocol import StructuredProtocol
    from plateflow.parse.bench import to_bench

    scores: list[CaseScore] = []
    for case in load_cases(Path(cases_dir), include_excluded=True, keep_layout_errors=True):
        error = case.layout_error  # a broken case file: its row says so, like a parse error
        prediction: Any = {"instrument": []}
        try:
            if error is None:
                prediction = predict_fn(case.text)
                if isinstance(prediction, StructuredProtocol):
                    prediction = to_bench(prediction)
        except Exception as exc:  # one failing case must not stop a benchmark run
            prediction = {"instrument": []}
            error = f"{type(exc).__name__}: {exc}"
        result = score_case(case.expected, prediction, case=case.id)
        result.error = error
        scores.append(result)
    return summarize(scores)
