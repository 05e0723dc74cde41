"""The start set in a pattern's program (plateflow.parse.first_chars.start_program): ``_sre``
skips to the characters a match can start with, and every answer stays ``re``'s own."""

from __future__ import annotations

import gc
import re
import re._constants as sre
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from regex_answers import answers

from plateflow import regex_cache
from plateflow.parse import parse_protocol
from plateflow.parse.first_chars import guarded_source, start_program, start_set_program
from plateflow.parse.lazy import LazyPattern, lazy_re

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _started(pattern: str, flags: int = 0) -> re.Pattern[str]:
    return regex_cache.compile(pattern, flags, start=start_program)


def _has_start_set(compiled: re.Pattern[str]) -> bool:
    """Whether the compiled program's info block holds a set of first characters."""
    parsed = re._parser.parse(compiled.pattern, compiled.flags)
    program = list(map(int, re._compiler._code(parsed, compiled.flags)))
    return start_set_program(compiled.pattern, compiled.flags, parsed, program) is not None


def _parser_patterns() -> list[tuple[str, int]]:
    """Every lazy pattern of the parser, as written and behind its first-character guard, after
    the bundled examples were read (the patterns built from word tables exist then)."""
    for path in sorted(EXAMPLES.glob("*.txt")):
        parse_protocol(path.read_text(encoding="utf-8"))
    sources = {obj._source for obj in gc.get_objects() if isinstance(obj, LazyPattern)}
    return sorted({*sources, *((guarded_source(p, f), f) for p, f in sources)})


STARTED = [(p, f) for p, f in _parser_patterns() if _has_start_set(re.compile(p, f))]


def test_most_parser_patterns_get_a_start_set() -> None:
    assert len(STARTED) >= 150  # look-arounds, \b, repeats and guarded alternations




@settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck),
          derandomize=True)
@given(data=st.data())
def test_a_pattern_with_its_start_set_answers_as_re(data: st.DataObject) -> None:
    """Texts made from a parser pattern, in any case, with odd case folds and non-ASCII text
    around them: the same answers with the start set as with re's own program."""
    pattern, flags = data.draw(st.sampled_from(STARTED), label="pattern")
    plain = re.compile(pattern, flags)
    core = data.draw(st.from_regex(plain, fullmatch=False).map(lambda t: t[:160]), label="core")
    around = st.text(alphabet="aZ 1.,;-(µ°ſKİıé\n\t", max_size=8)
    text = data.draw(around) + data.draw(st.sampled_from(
        [core, core.upper(), core.lower(), core.title()])) + data.draw(around)
    assert answers(_started(pattern, flags), text) == answers(plain, text), text


@pytest.mark.parametrize(("pattern", "flags", "text", "found"), [
    (r"[A-Za-z]+", 0, "12 wells, 3 µL", ["wells", "L"]),  # a repeat: re skips nothing itself
    (r"\b(?:wells?|plates?)\b", re.I, "Two WELLS and a Plate; microplates", ["WELLS", "Plate"]),
    (r"(?<![\w.])\d+\s*µL", 0, "x100 µL, 25 µL, 1.5 µL and (5 µL)", ["25 µL", "5 µL"]),
    (r"(?=[ks])(?:kit|sample)", re.I, "\u212aIT and ſample", ["\u212aIT", "ſample"]),  # folds
    (r"(?<=\s)é\w+", 0, "un étalon", ["étalon"]),  # a non-ASCII start
])
def test_the_start_set_keeps_every_start(pattern: str, flags: int, text: str,
                                         found: list[str]) -> None:
    started = _started(pattern, flags)
    assert _has_start_set(started)
    assert started.findall(text) == re.findall(pattern, text, flags) == found


@pytest.mark.parametrize(("pattern", "flags"), [
    (r"^\s*wash", re.I),  # anchored: tried at one place
    (r"plate", 0),  # a literal start: re has its own prefix
    (r"[0-9]", 0),  # a plain set: re has its own
    (r"\d*", 0),  # can match empty
    (r"(?=\d)", 0),  # empty
    (r"(?i).ell", 0),  # any first character
])
def test_patterns_that_keep_their_program(pattern: str, flags: int) -> None:
    assert not _has_start_set(re.compile(pattern, flags))
    assert _started(pattern, flags) == re.compile(pattern, flags)  # the very same program


def test_a_lazy_pattern_compiles_with_its_start_set() -> None:
    lazy = lazy_re(r"\b(?:tubes?|vials?)\b", re.I)
    assert lazy.findall("Two tubes and a VIAL.") == ["tubes", "VIAL"]
    assert lazy.compiled != re.compile(lazy.compiled.pattern, re.I)  # its own program
    assert re.compile(lazy.compiled.pattern, re.I).findall("a tube") == ["tube"]  # re's intact


def test_the_info_block_is_what_sre_reads() -> None:
    parsed = re._parser.parse(r"\bwell", re.I)
    program = list(map(int, re._compiler._code(parsed, re.I)))
    started = start_program(r"\bwell", re.I, parsed, program)
    assert started is not None and started[0] == sre.INFO
    assert started[2] == sre.SRE_INFO_CHARSET
    assert started[1 + started[1]:] == program[1 + program[1]:]  # the code itself unchanged


def test_a_hook_of_another_version_writes_its_own_program(tmp_path, monkeypatch) -> None:
    """The hook's version is in the cache key: a program an older hook wrote is not read back
    for a newer one (each is compiled by its own hook)."""
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path))
    monkeypatch.setattr(regex_cache, "_started", {})
    monkeypatch.setattr(regex_cache._cache, "disk", None)  # the file is read again
    monkeypatch.setattr(regex_cache._cache, "learned", {})
    seen: list[int] = []

    def hook(version: int):
        def rewrite(pattern, flags, parsed, program):
            seen.append(version)
            return None  # re's own program
        rewrite.version = version
        return rewrite

    first = regex_cache.compile(r"zq\d+", 0, start=hook(1))
    second = regex_cache.compile(r"zq\d+", 0, start=hook(2))
    again = regex_cache.compile(r"zq\d+", 0, start=hook(1))
    assert seen == [1, 2] and again is first and second is not first
    assert first.findall("zq12 zq3") == second.findall("zq12 zq3") == ["zq12", "zq3"]
