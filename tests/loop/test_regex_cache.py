"""The on-disk cache of compiled regular expressions (issue 15) gives ``re.compile``'s
pattern, or is not used.

Each test has its own ``$PLATEFLOW_HOME`` and a fresh in-process state
(:mod:`tests.loop.cache_state`).  The reference is ``re``'s own compiler
(``regex_cache._plain``): once the CLI is imported, ``re.compile`` itself goes through the
cache.
"""

from __future__ import annotations

import ast
import gc
import importlib
import marshal
import os
import pkgutil
import re
import subprocess
import sys
from pathlib import Path

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from plateflow import regex_cache  # noqa: E402
from plateflow.disk_cache import digest  # noqa: E402
from plateflow.parse.lazy import LazyPattern  # noqa: E402
from tests.loop.cache_state import forget as _forget  # noqa: E402
from tests.loop.cache_state import next_process as _next_process  # noqa: E402

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def home(cache_home):
    """A home of the test's own (tests/loop/conftest.py)."""
    return cache_home


def _same(cached: re.Pattern[str], pattern: str, flags: int) -> None:
    fresh = regex_cache._plain(pattern, int(flags))  # re's own compiler
    assert cached == fresh  # CPython compares pattern text, flags and program
    assert (cached.groups, dict(cached.groupindex)) == (fresh.groups, dict(fresh.groupindex))


def _project_patterns() -> list[tuple[str, int]]:
    """Every lazy pattern plateflow's modules define, and every pattern they compile at
    import through the cache (``regex_cache._memo`` holds those)."""
    for package in ("parse", "validate", "model", "assays", "compile", "store", "loop"):
        module = importlib.import_module(f"plateflow.{package}")
        for info in pkgutil.walk_packages(module.__path__, f"plateflow.{package}."):
            importlib.import_module(info.name)
    lazy = {obj._source for obj in gc.get_objects() if isinstance(obj, LazyPattern)}
    return sorted(lazy | set(regex_cache._memo))


def _cache_file(home: Path) -> Path:
    (found,) = home.glob("regex-cache-v1-*.marshal")
    return found


def test_every_project_pattern_comes_back_from_the_file_equal_to_re_compile(home):
    patterns = _project_patterns()
    assert len(patterns) > 250  # the parser's lazy patterns alone are about 400
    _forget()
    for pattern, flags in patterns:
        _same(regex_cache.compile(pattern, flags), pattern, flags)
    _next_process()
    assert _cache_file(home).stat().st_size > 0
    for pattern, flags in patterns:
        _same(regex_cache.compile(pattern, flags), pattern, flags)
    assert not regex_cache._cache.learned  # every one was read from the file, none compiled anew


GERMAN = ("Durchführung:\n1. 50 µl Probe in jede Kavität pipettieren.\n2. Die Platte 1 Stunde "
          "bei Raumtemperatur inkubieren.\n3. 4x waschen mit 300 µl Waschpuffer, danach gut "
          "ausklopfen.\n4. Bei 450 nm messen.\n")


def test_a_translation_leaves_its_patterns_in_the_file_and_reads_them_back(tmp_path):
    # two hash seeds: a pattern built from a set in the set's order ("|".join of a
    # frozenset) has another text under another seed and would be compiled anew
    env = {**os.environ, "PLATEFLOW_HOME": str(tmp_path), "PYTHONPATH": str(REPO)}
    env.pop("PLATEFLOW_YAML_CACHE", None)
    script = ("import sys; from plateflow.parse import parse_protocol; from plateflow import "
              "regex_cache as r; parse_protocol(open(sys.argv[1]).read()); "
              f"parse_protocol({GERMAN!r}); print(len(r._cache.learned), len(r._memo))")
    example = str(REPO / "examples" / "elisa_kit_manual.txt")
    runs = [subprocess.run([sys.executable, "-c", script, example], text=True,
                           env={**env, "PYTHONHASHSEED": seed}, capture_output=True,
                           check=True).stdout.split() for seed in ("1", "2")]
    (learned, used), (learned_again, used_again) = runs
    assert int(learned) > 100 and used_again == used
    assert learned_again == "0"  # the second process compiled nothing itself


@pytest.mark.parametrize("damage", ["garbage", "truncated", "flipped", "foreign", "empty"])
def test_a_damaged_or_foreign_file_is_ignored_and_written_again(home, damage):
    patterns = [(r"(?P<n>\d+)\s*(µl|ml)\b", re.I), (r"^wash\s+(\d)x?$", re.M),
                (r"[^\W\d_]+(?:'[^\W\d_]*)?", 0)]
    for pattern, flags in patterns:
        regex_cache.compile(pattern, flags)
    _next_process()
    path = _cache_file(home)
    data = path.read_bytes()
    if damage == "garbage":
        path.write_bytes(os.urandom(len(data)))
    elif damage == "truncated":
        path.write_bytes(data[: len(data) // 2])
    elif damage == "flipped":  # one bit in the middle of a program
        middle = len(data) // 2
        path.write_bytes(data[:middle] + bytes([data[middle] ^ 0x10]) + data[middle + 1:])
    elif damage == "foreign":  # a whole, well-formed file from another interpreter
        payload = marshal.dumps((regex_cache.FORMAT, sys.hexversion + 1, regex_cache._MAGIC,
                                 *marshal.loads(data[4:])[3:]))
        path.write_bytes(digest(payload) + payload)
    else:
        path.write_bytes(b"")
    for pattern, flags in patterns:
        _same(regex_cache.compile(pattern, flags), pattern, flags)
    assert len(regex_cache._cache.learned) == len(patterns)  # compiled anew, not read
    _next_process()
    again = path.read_bytes()
    assert again[:4] == digest(again[4:])  # the file is whole again ...
    assert marshal.loads(again[4:]) == marshal.loads(data[4:])  # ... with the same entries
    for pattern, flags in patterns:
        _same(regex_cache.compile(pattern, flags), pattern, flags)
    assert not regex_cache._cache.learned


def test_an_entry_sre_refuses_is_compiled_again(home):
    regex_cache.compile(r"a(b|c)+d")
    _next_process()
    entries = regex_cache._cache.entries()
    flags, program, groups, index, names = entries[(r"a(b|c)+d", 0)]
    entries[(r"a(b|c)+d", 0)] = (flags, program[:8], groups, index, names)  # no longer a program
    _same(regex_cache.compile(r"a(b|c)+d"), r"a(b|c)+d", 0)
    assert (r"a(b|c)+d", 0) in regex_cache._cache.learned


def test_a_full_file_keeps_what_this_process_used(home, monkeypatch):
    monkeypatch.setattr(regex_cache, "MAX_ENTRIES", 5)
    for n in range(5):
        regex_cache.compile(rf"old{n}")
    _next_process()
    regex_cache.compile(r"old0")  # read from the file
    regex_cache.compile(r"new")  # learned: six entries now
    _next_process()
    assert sorted(regex_cache._cache.entries()) == [("new", 0), ("old0", 0)]


def test_an_entry_no_writing_process_used_for_long_is_dropped(home, monkeypatch):
    monkeypatch.setattr(regex_cache, "KEEP_WRITES", 3)
    regex_cache.compile(r"kept")
    regex_cache.compile(r"forgotten")
    _next_process()
    for n in range(4):  # four processes that each learn a pattern and use "kept"
        regex_cache.compile(r"kept")
        regex_cache.compile(rf"new{n}")
        _next_process()
    keys = sorted(regex_cache._cache.entries())
    assert ("kept", 0) in keys and ("forgotten", 0) not in keys
    assert ("new0", 0) not in keys and ("new3", 0) in keys  # new0: used 4 writes ago
    regex_cache.compile(r"kept")  # a process that learns nothing writes nothing
    before = _cache_file(home).read_bytes()
    _next_process()
    assert _cache_file(home).read_bytes() == before


def test_the_switch_off_means_no_file(home, monkeypatch):
    monkeypatch.setenv("PLATEFLOW_YAML_CACHE", "0")
    assert regex_cache.cache_path() is None
    _same(regex_cache.compile(r"(\d+)\s*min"), r"(\d+)\s*min", 0)
    _next_process()
    assert list(home.iterdir()) == []


def test_a_home_that_cannot_be_written_is_no_error(home, monkeypatch):
    blocker = home / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("PLATEFLOW_HOME", str(blocker))
    regex_cache.compile(r"x+y")
    _next_process()  # no exception, nothing written
    assert blocker.read_text() == "not a folder"


def test_errors_and_other_kinds_are_re_compiles_own(home):
    with pytest.raises(re.error) as ours:
        regex_cache.compile(r"(unclosed")
    with pytest.raises(re.error) as theirs:
        re.compile(r"(unclosed")
    assert str(ours.value) == str(theirs.value)
    assert regex_cache.compile(rb"\d+") == re.compile(rb"\d+")  # bytes: not cached, still right
    assert regex_cache.compile(r"a", re.I) is regex_cache.compile(r"a", re.IGNORECASE)
    shared = regex_cache.compile(r"\bplate(s?)\b")  # re's own cache holds it, as re.compile's
    assert re.compile(r"\bplate(s?)\b") is shared
    assert not any(key[0] == rb"\d+" for key in regex_cache._cache.learned)


def test_re_itself_compiles_through_the_file_once_installed(home, monkeypatch):
    from plateflow.parse.first_chars import first_char_class, start_program

    monkeypatch.setattr(re._compiler, "compile", regex_cache._plain)  # as before install
    regex_cache.install()
    regex_cache.install()  # idempotent: one layer
    assert re._compiler.compile is regex_cache._through_cache
    patterns = [(r"(?P<n>\d+)\s*(µl|ml)\b", int(re.I)), (r"^wash\s+(\d)x?$", int(re.M))]
    learned = []
    for _ in range(2):
        re.purge()  # re's own cache: empty, as in a new process
        for pattern, flags in patterns:
            _same(re.compile(pattern, flags), pattern, flags)
        assert [m.group("n") for m in re.finditer(patterns[0][0], "5 µl, 50 ML", re.I)] == \
            ["5", "50"]
        with pytest.raises(re.error) as error:  # re's error, not a recursion
            re.compile(r"(unclosed")
        assert "missing )" in str(error.value)
        assert re.compile(rb"\d+") == regex_cache._plain(rb"\d+", 0)  # bytes: re's own
        regex_cache.compile(r"\bshak(?:e|ing)\b", re.I, start=start_program)
        learned.append(sorted(regex_cache._cache.learned))
        _next_process()
    first, second = learned
    assert set(patterns) <= set(first)
    probe = first_char_class(r"\bshak(?:e|ing)\b", re.I)  # what the start hook compiles
    assert probe and not any(key[0] == probe for key in first)  # made once, not kept
    assert second == []  # all of them read back from the file


_CLI_REPORT = ("import atexit, re, sys\n"
               "from plateflow import regex_cache as r\n"
               "through, seen = r._through_cache, set()\n"
               "def counted(pattern, flags=0):\n"
               "    if not r._hooked:  # (a start hook's probes are re's alone)\n"
               "        seen.add((pattern, flags))\n"
               "    return through(pattern, flags)\n"
               "r._through_cache = counted  # what install() puts in front of re\n"
               "atexit.register(lambda: print('CACHE', re._compiler.compile is counted,"
               " len(r._cache.learned), repr(sorted(seen, key=repr))))\n"  # last: after the write
               "from plateflow.cli.main import app\n"
               "sys.argv = ['plateflow'] + sys.argv[1:]\n"
               "app()\n")


def _cli_cache(home: Path, *args: str) -> tuple[bool, int, list[tuple[str, int]]]:
    """(installed, entries left unwritten, patterns re compiled through the cache) of one
    CLI call in a fresh interpreter."""
    env = {**os.environ, "PLATEFLOW_HOME": str(home), "PYTHONPATH": str(REPO)}
    env.pop("PLATEFLOW_YAML_CACHE", None)
    done = subprocess.run([sys.executable, "-c", _CLI_REPORT, *args], cwd=home, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    head, installed, left, seen = done.stdout.rstrip("\n").rsplit("\n", 1)[-1].split(" ", 3)
    assert head == "CACHE", done.stdout
    return installed == "True", int(left), ast.literal_eval(seen)


def test_a_command_compiles_res_own_patterns_through_the_file_and_help_does_not(tmp_path):
    example = str(REPO / "examples" / "elisa_kit_manual.txt")
    assert _cli_cache(tmp_path, "--help") == (False, 0, [])  # top-level help: re as it is
    installed, left, seen = _cli_cache(tmp_path, "parse", example)
    assert installed and left == 0 and len(seen) > 20  # the parser's re.search texts ...
    data = _cache_file(tmp_path).read_bytes()
    entries = marshal.loads(data[4:])[3]
    assert set(_kept(seen)) <= set(entries)  # ... are in the file
    installed, left, seen = _cli_cache(tmp_path, "parse", example)  # (the YAML cache is warm
    assert installed and left == 0 and _kept(seen)  # now: yaml's own patterns are not made)
    assert _cache_file(tmp_path).read_bytes() == data  # all read back: nothing new to write


def _kept(keys: list[tuple[str, int]]) -> list[tuple[str, int]]:
    """The keys the file is to keep: a text's (not bytes) without re's DEBUG and TEMPLATE."""
    return [key for key in keys if type(key[0]) is str and not key[1] & (re.DEBUG | re.TEMPLATE)]


_ATOM = st.sampled_from([r"a", r"B", r"\d", r"\w", r"\s", r"\b", r".", r"[a-f]", r"[^xyz]",
                         r"é", r"µ", r"\.", r"[\d,]", r"ß", r"K", r"İ"])


def _grow(inner):
    group = st.tuples(st.sampled_from(["(", "(?:", "(?P<g{}>", "(?=", "(?<!", "(?i:"]),
                      inner).map(lambda t: f"{t[0]}{t[1]})")
    quantified = st.tuples(inner, st.sampled_from(["*", "+", "?", "{2}", "{1,3}", "*?",
                                                   "+?"])).map(lambda t: f"(?:{t[0]}){t[1]}")
    return st.one_of(st.lists(inner, min_size=2, max_size=3).map("".join),
                     st.lists(inner, min_size=2, max_size=3).map("|".join), group, quantified)


_PATTERNS = st.recursive(_ATOM, _grow, max_leaves=8)
_FLAGS = st.sets(st.sampled_from([re.I, re.M, re.S, re.A, re.X])).map(
    lambda found: sum(found, 0))


def _numbered(pattern: str) -> str:
    """Distinct names for the named groups (a repeated name is not a pattern)."""
    count = iter(range(1000))
    return re.sub(r"\{\}", lambda _: str(next(count)), pattern)


@settings(max_examples=200, deadline=None)
@given(pattern=_PATTERNS.map(_numbered), flags=_FLAGS,
       texts=st.lists(st.text(alphabet="aBxyzé µß1,. Kİ9", max_size=12), max_size=4))
def test_random_patterns_read_back_equal_and_match_alike(tmp_path_factory, pattern, flags,
                                                          texts):
    try:
        fresh = regex_cache._plain(pattern, flags)
    except re.error:
        return  # e.g. a lookbehind of variable width: not a pattern for either
    home = tmp_path_factory.mktemp("home")
    saved = os.environ.get("PLATEFLOW_HOME")
    os.environ["PLATEFLOW_HOME"] = str(home)
    try:
        _forget()
        regex_cache.compile(pattern, flags)
        _next_process()
        cached = regex_cache.compile(pattern, flags)
        assert not regex_cache._cache.learned
    finally:
        _forget()
        if saved is None:
            os.environ.pop("PLATEFLOW_HOME", None)
        else:
            os.environ["PLATEFLOW_HOME"] = saved
    _same(cached, pattern, flags)
    for text in texts:
        assert [m.span() for m in cached.finditer(text)] == \
            [m.span() for m in fresh.finditer(text)]


_WRITER = """
import sys
from plateflow import regex_cache
for n in range(int(sys.argv[1]), int(sys.argv[1]) + 60):
    regex_cache.compile(rf"(?P<w>word{n})\\s+(\\d+)" + "|x" * (n % 7), 2)
"""


def test_processes_writing_at_once_leave_one_whole_file(tmp_path):
    env = {**os.environ, "PLATEFLOW_HOME": str(tmp_path), "PYTHONPATH": str(REPO)}
    env.pop("PLATEFLOW_YAML_CACHE", None)
    for _ in range(3):
        writers = [subprocess.Popen([sys.executable, "-c", _WRITER, str(60 * i)], env=env)
                   for i in range(4)]
        assert [w.wait(timeout=120) for w in writers] == [0, 0, 0, 0]
        assert [p.name for p in tmp_path.iterdir() if p.suffix == ".tmp"] == []
        data = _cache_file(tmp_path).read_bytes()
        assert data[:4] == digest(data[4:])
        entries = marshal.loads(data[4:])[3]
        assert len(entries) >= 60  # at least the last writer's patterns
        for pattern, flags in entries:
            _forget()
            regex_cache._cache.disk = entries
            _same(regex_cache.compile(pattern, flags), pattern, flags)
    _forget()


def test_the_cache_module_imports_nothing_of_plateflow_but_its_folder():
    code = ("import sys, plateflow.regex_cache; "
            "print(sorted(m for m in sys.modules if m.startswith('plateflow')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env={**os.environ, "PYTHONPATH": str(REPO)}).stdout
    assert out.strip() == ("['plateflow', 'plateflow.cache_home', 'plateflow.disk_cache', "
                           "'plateflow.regex_cache']")
