"""Patterns compiled on first use (plateflow.parse.lazy): the same answers, nothing at import."""

from __future__ import annotations

import re
import subprocess
import sys

from plateflow.parse.lazy import LazyPattern, lazy_re


def test_a_lazy_pattern_answers_as_the_compiled_one() -> None:
    source, text = r"(?P<n>\d+)\s*(?:µL|ul)\b", "Add 100 µL, then 50 ul and 7 mL."
    plain, lazy = re.compile(source, re.I), lazy_re(source, re.I)
    assert lazy.pattern == source  # the source text needs no compiling
    assert "_compiled" not in vars(lazy)
    assert lazy.search(text).span() == plain.search(text).span()
    assert lazy.match(text) is None and plain.match(text) is None
    assert [m.group("n") for m in lazy.finditer(text)] == ["100", "50"]
    assert lazy.findall(text) == plain.findall(text)
    assert lazy.sub("#", text) == plain.sub("#", text)
    assert lazy.subn("#", text, count=1) == plain.subn("#", text, count=1)
    assert lazy.split(text, maxsplit=1) == plain.split(text, maxsplit=1)
    assert lazy.fullmatch("12 ul").group("n") == "12"
    assert (lazy.flags, lazy.groups, dict(lazy.groupindex)) == \
        (plain.flags, plain.groups, dict(plain.groupindex))


def test_after_its_first_use_a_lazy_pattern_calls_the_compiled_methods_directly() -> None:
    lazy = LazyPattern(r"\bwells?\b")
    assert lazy.findall("two wells, one well") == ["wells", "well"]
    compiled = lazy.compiled
    plain = re.compile(r"\bwells?\b")
    # the same pattern as re's, with the set of its possible first characters in its
    # program (plateflow.parse.first_chars.start_program): so not re's own object
    assert (compiled.pattern, compiled.flags) == (plain.pattern, plain.flags)
    assert compiled is not plain and compiled != plain
    assert lazy.search.__self__ is compiled and lazy.sub.__self__ is compiled
    assert lazy.compiled is compiled  # compiled once


def test_a_method_used_first_compiles_for_all() -> None:
    lazy = lazy_re(r"plate", re.I)
    assert lazy.split("one PLATE two") == ["one ", " two"]
    assert lazy.search("the Plate").group(0) == "Plate"


def test_importing_the_parser_compiles_no_pattern_of_its_own() -> None:
    code = (
        "import re, sys\n"
        "seen = []\n"
        "original = re._compile\n"
        "def spy(pattern, flags=0):\n"
        "    frame = sys._getframe(2)\n"
        "    if '/plateflow/parse/' in frame.f_code.co_filename.replace('\\\\', '/'):\n"
        "        seen.append(frame.f_code.co_filename)\n"
        "    return original(pattern, flags)\n"
        "re._compile = spy\n"
        "import plateflow.parse\n"
        "print(len(seen), sorted(set(seen))[:3])\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[0] == "0", out.stdout
