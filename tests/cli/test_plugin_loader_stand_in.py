"""The CLI's stand-in for pydantic's plugin loader (:mod:`plateflow.cli.main`).

With plugins off, pydantic's loader would import :mod:`importlib.metadata` only to find
none; the stand-in finds none without it, and gives way to the real loader as soon as
PYDANTIC_DISABLE_PLUGINS says otherwise or anything else of the loader is asked for.
Each case runs in a fresh interpreter (the stand-in acts at the first import of pydantic).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
MODEL = ("from pydantic import BaseModel\n"
         "class M(BaseModel):\n    a: int\n"
         "assert M.model_validate({'a': '3'}).a == 3\n")
METADATA = "print('METADATA', 'importlib.metadata' in sys.modules)\n"


def _run(script: str, plugins: str | None) -> list[str]:
    env = {k: v for k, v in os.environ.items() if k != "PYDANTIC_DISABLE_PLUGINS"}
    if plugins is not None:
        env["PYDANTIC_DISABLE_PLUGINS"] = plugins
    done = subprocess.run([sys.executable, "-c", "import sys, os\n"
                           "from plateflow.cli.main import app\n" + script],
                          cwd=REPO, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


@pytest.mark.parametrize("plugins", [None, "__all__", "1", "true"])
def test_with_plugins_off_a_model_is_built_without_importlib_metadata(plugins):
    lines = _run(MODEL + METADATA + "from pydantic.plugin._loader import get_plugins\n"
                 "print('PLUGINS', list(get_plugins()))\n" + METADATA, plugins)
    assert lines == ["METADATA False", "PLUGINS []", "METADATA False"]


def test_once_plugins_are_on_again_the_real_loader_answers():
    lines = _run(MODEL + METADATA + "os.environ['PYDANTIC_DISABLE_PLUGINS'] = 'none'\n"
                 "class N(__import__('pydantic').BaseModel):\n    b: int\n"
                 "loader = sys.modules['pydantic.plugin._loader']\n"
                 "print('REAL', loader.__file__.endswith('_loader.py'), loader._plugins)\n"
                 + METADATA, None)
    assert lines == ["METADATA False", "REAL True {}", "METADATA True"]  # scanned: none


def test_anything_else_of_the_loader_is_the_real_modules():
    lines = _run("import pydantic.plugin._loader as loader\n"
                 "print('GROUP', loader.PYDANTIC_ENTRY_POINT_GROUP, loader._plugins)\n", None)
    assert lines == ["GROUP pydantic None"]


def test_plugins_named_by_the_user_leave_pydantic_as_it_is():
    lines = _run("print('STAND-IN', any(type(f).__name__ == '_PluginLoaderStandIn' "
                 "for f in sys.meta_path))\n" + MODEL + METADATA, "some_plugin")
    assert lines == ["STAND-IN False", "METADATA True"]
