"""An offline run loads no model-backed agent; a model spec still reaches the factory.

The providers, the direct mapper and the LLM validator cost start-up time that the
offline parser and the symbolic validator never use (issue 15): the loop imports them
only for a model spec.  Checked in a fresh interpreter, whose ``sys.modules`` says what
the run imported.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from plateflow.errors import InputError
from plateflow.loop import translate

REPO = Path(__file__).resolve().parents[2]
MODEL_MODULES = ("plateflow.agents.factory", "plateflow.agents.providers",
                 "plateflow.agents.direct_mapping", "plateflow.validate.llm_validator")
TEXT = ("Add 100 µL of sample to each well. Incubate for 1 hour at room temperature. "
        "Wash 3 times with 300 µL of wash buffer. Read the absorbance at 450 nm.")
EXAMPLE = REPO / "examples" / "elisa_kit_manual"


def _loaded_after(call: str) -> list[str]:
    script = ("import sys\nfrom plateflow.loop import translate\n"
              "from plateflow.model.layout_io import read_layout\n"
              f"text = open({str(EXAMPLE) + '.txt'!r}, encoding='utf-8').read()\n"
              f"layout = read_layout({str(EXAMPLE) + '_layout.csv'!r})\n"
              f"record = {call}\n"
              "print('PASSED' if record.passed else 'FAILED', record.error)\n"
              f"print('LOADED', sorted(m for m in sys.modules if m in {MODEL_MODULES!r}))\n")
    done = subprocess.run([sys.executable, "-c", script], cwd=REPO, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


@pytest.mark.parametrize("call", [
    "translate(text, layout)",
    "translate(text, layout, parser='rules', validator='rules', attempts=1)",
    "translate(text, layout, validator=None, samples='manual')",
])
def test_an_offline_run_loads_no_model_backed_agent(call):
    lines = _loaded_after(call)
    assert lines[0].startswith("PASSED"), lines
    assert lines[-1] == "LOADED []"


def test_direct_mapping_with_the_offline_parser_is_still_refused():
    with pytest.raises(InputError, match="direct mapping needs a model"):
        translate(TEXT, mapping="direct")


def test_a_ready_parser_without_map_is_refused_for_direct_mapping():
    class Parser:
        name = "mine"

        def parse(self, *args, **kwargs):  # pragma: no cover - never reached
            raise AssertionError

    with pytest.raises(InputError, match="needs a direct mapper"):
        translate(TEXT, parser=Parser(), mapping="direct")


# --- the command line: what `plateflow --help`, `runs list` and an offline `translate` load

_REPORT = ("import atexit, sys\n"
           "atexit.register(lambda: print('MODULES', ' '.join(sorted(sys.modules))))\n"
           "from plateflow.cli.main import app\n"
           "sys.argv = ['plateflow'] + sys.argv[1:]\n"
           "app()\n")


def _cli_modules(tmp_path: Path, *args: str) -> tuple[str, set[str]]:
    """(output, modules loaded) of one CLI call in a fresh interpreter, its own store."""
    env = {**os.environ, "PLATEFLOW_HOME": str(tmp_path / "home"), "PYTHONPATH": str(REPO)}
    done = subprocess.run([sys.executable, "-c", _REPORT, *args], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    *output, last = done.stdout.rstrip("\n").split("\n")
    assert last.startswith("MODULES "), done.stdout
    return "\n".join(output), set(last.split()[1:])


def _under(modules: set[str], *packages: str) -> list[str]:
    return sorted(m for m in modules if any(m == p or m.startswith(p + ".") for p in packages))


def test_help_loads_no_command_code_and_no_model_library(tmp_path):
    output, modules = _cli_modules(tmp_path, "--help")
    assert "translate" in output and "runs" in output  # the same help, every command listed
    # (and the cache of dataclass methods, which the CLI installs before typer defines any,
    # with the file form it shares with the pattern cache)
    assert _under(modules, "plateflow") == ["plateflow", "plateflow.cache_home", "plateflow.cli",
                                            "plateflow.cli.main", "plateflow.code_cache",
                                            "plateflow.disk_cache"]
    assert _under(modules, "pydantic", "pint", "yaml", "sqlite3", "numpy", "httpx") == []


def test_reading_stored_runs_loads_neither_the_parser_nor_the_pipeline(tmp_path):
    from plateflow.store import RunStore

    store = RunStore(tmp_path / "r.sqlite")
    record = translate(TEXT, store=store, attempts=1)
    output, modules = _cli_modules(tmp_path, "runs", "list", "--store", str(store.location))
    assert record.id in output  # it did read the store
    output, shown = _cli_modules(tmp_path, "runs", "show", record.id,
                                 "--store", str(store.location))
    assert record.id in output
    modules |= shown
    assert _under(modules, "plateflow.parse", "plateflow.compile", "plateflow.loop.engine",
                  "plateflow.simulate.simulator", "plateflow.export", "plateflow.web",
                  "pint", "yaml") == []


def test_an_offline_cli_translate_loads_only_what_it_uses(tmp_path):
    output, modules = _cli_modules(
        tmp_path, "translate", str(EXAMPLE) + ".txt", "-l", str(EXAMPLE) + "_layout.csv",
        "-o", str(tmp_path / "out"), "-q", "--store", str(tmp_path / "r.sqlite"))
    assert output.startswith("VERIFIED"), output
    assert (tmp_path / "out" / "commands.json").is_file()
    assert "plateflow.parse.parser" in modules  # the rule-based parser did the work
    assert _under(modules, *MODEL_MODULES, "plateflow.agents.registration", "plateflow.export",
                  "plateflow.web", "plateflow.analysis", "plateflow.evaluation", "pint",
                  "numpy", "httpx", "openai", "anthropic") == []


DEFERRED = ("plateflow.agents.base.CallRecord", "plateflow.agents.base.Message",
            "plateflow.agents.base.Reply", "plateflow.agents.config.Price",
            "plateflow.model.backend.BackendSpec", "plateflow.model.backend.PipetteSet",
            "plateflow.model.handling.HandlingTable", "plateflow.model.technique.TechniqueDefaults",
            "plateflow.store.models.RunSummary", "plateflow.validate.findings.ReviewReply")
"""Models an offline translate never validates: built on first use (``defer_build``), not
at import, where each cost a few milliseconds of every CLI start (issue 15)."""

_UNBUILT = ("import atexit, importlib, sys\n"
            "names = sys.argv[1].split(',')\n"
            "def report():\n"
            "    from pydantic._internal._mock_val_ser import MockValSer\n"
            "    for name in names:\n"
            "        module, cls = name.rsplit('.', 1)\n"
            "        model = getattr(importlib.import_module(module), cls)\n"
            "        built = not isinstance(model.__pydantic_validator__, MockValSer)\n"
            "        print('BUILT' if built else 'DEFERRED', name)\n"
            "atexit.register(report)\n"
            "from plateflow.cli.main import app\n"
            "sys.argv = ['plateflow'] + sys.argv[2:]\n"
            "app()\n")


def test_an_offline_cli_translate_builds_no_model_it_does_not_use(tmp_path):
    env = {**os.environ, "PLATEFLOW_HOME": str(tmp_path / "home"), "PYTHONPATH": str(REPO)}
    args = ["translate", str(EXAMPLE) + ".txt", "-l", str(EXAMPLE) + "_layout.csv",
            "-o", str(tmp_path / "out"), "-q", "--store", str(tmp_path / "r.sqlite")]
    done = subprocess.run([sys.executable, "-c", _UNBUILT, ",".join(DEFERRED), *args],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    lines = [line for line in done.stdout.splitlines() if line.endswith(DEFERRED)]
    assert lines == [f"DEFERRED {name}" for name in DEFERRED]


def test_a_deferred_model_still_validates_and_refuses_on_first_use(tmp_path):
    from pydantic import ValidationError

    from plateflow.agents.config import Price
    from plateflow.validate.findings import ReviewReply

    assert Price.model_validate({"input": 2.5, "output": 10}).model_dump() == \
        {"input": 2.5, "output": 10.0}
    with pytest.raises(ValidationError):
        Price.model_validate({"input": -1, "output": 1})
    with pytest.raises(ValidationError):
        ReviewReply.model_validate({"unknown_field": 1})


def test_the_recorded_version_is_the_packages_own_and_pyprojects():
    import tomllib

    from plateflow import __version__
    from plateflow.loop.support import plateflow_version

    project = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
    assert plateflow_version() == __version__ == project["project"]["version"]


def test_a_cli_translate_with_settled_caches_loads_no_yaml_toml_or_plugin_scan(tmp_path):
    # the word tables come from their JSON copy and no config file exists: PyYAML and
    # tomllib stay unloaded, and pydantic looks for no plugins: not even importlib.metadata,
    # which its loader would import only to find none (issue 15, start-up time)
    env = {**os.environ, "PLATEFLOW_HOME": str(tmp_path / "home"), "HOME": str(tmp_path)}
    env.pop("PLATEFLOW_CONFIG", None)
    env.pop("PYDANTIC_DISABLE_PLUGINS", None)
    script = ("import sys, atexit\n"
              "atexit.register(lambda: print('LOADED', sorted(m for m in sys.modules if m in "
              "('yaml', 'tomllib', 'importlib.metadata'))))\n"
              "from plateflow.cli.main import app\n"
              "app()\n")
    args = [sys.executable, "-c", script, "translate", str(EXAMPLE) + ".txt", "--layout",
            str(EXAMPLE) + "_layout.csv", "--no-store", "-q"]
    runs = [subprocess.run([*args, "-o", str(tmp_path / f"out{i}")], cwd=REPO, env=env,
                           capture_output=True, text=True, timeout=300) for i in range(2)]
    assert [r.returncode for r in runs] == [0, 0], [r.stderr[-500:] for r in runs]
    lines = runs[1].stdout.splitlines()
    assert "LOADED []" in lines, lines[-3:]  # never scanned the entry points
