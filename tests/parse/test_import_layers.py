"""The parser never imports the agents (issue 13: parse.registry -> agents -> parse, a circle)."""

from __future__ import annotations

import ast
import pkgutil
import subprocess
import sys
from pathlib import Path

import plateflow.parse

PARSE_DIR = Path(plateflow.parse.__file__).parent
MODULES = sorted(f"plateflow.parse.{m.name}" for m in pkgutil.iter_modules([str(PARSE_DIR)]))


def test_every_parse_module_imports_without_the_agents():
    # one fresh interpreter for all modules: each import is checked right after it ran
    code = ("import importlib, sys\n"
            f"for name in {MODULES!r} + ['plateflow.parse']:\n"
            "    importlib.import_module(name)\n"
            "    if 'plateflow.agents' in sys.modules:\n"
            "        print('AGENTS', name); break\n"
            "else:\n    print('CLEAN', len(sys.modules))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("CLEAN"), out.stdout
    assert len(MODULES) > 20  # the listing really found the package's modules


def test_no_parse_module_names_the_agents_package():
    # a lazy import inside a function is still a circle between the packages
    offenders = []
    for path in PARSE_DIR.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            offenders += [f"{path.name}: {n}" for n in names if n.startswith("plateflow.agents")]
    assert offenders == []


def test_rules_spec_loads_without_the_agents():
    code = ("import sys\nfrom plateflow.parsers import get_parser\n"
            "p = get_parser('rules')\nprint(p.__name__, 'plateflow.agents' in sys.modules)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.stdout.split() == ["parse_protocol", "False"], out.stdout + out.stderr


def test_parse_registry_alone_does_not_know_model_specs():
    code = ("from plateflow.parse import get_parser\nfrom plateflow.errors import InputError\n"
            "try:\n    get_parser('openai:some-model')\n"
            "except InputError as e:\n    print('UNKNOWN')\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.stdout.strip() == "UNKNOWN", out.stdout + out.stderr
