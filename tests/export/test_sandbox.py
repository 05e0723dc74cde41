"""A script under verification runs in a fenced child process, never in plateflow's.

Hand-written hostile scripts (what a tampered export could hold) are given to the
sandbox: reaching the network, starting a process or writing outside the scratch
folder is refused, the attempt leaves no trace, and plateflow's own process (its
environment, its keys) is out of reach.
"""

from __future__ import annotations

import importlib.util
import json
import os

import pytest

from plateflow.errors import SimulationError
from plateflow.export import sandbox
from plateflow.model.names import check_one_line
from plateflow.model.protocol import StructuredProtocol

needs_plr = pytest.mark.skipif(importlib.util.find_spec("pylabrobot") is None,
                               reason="pylabrobot not installed")


@needs_plr
def test_a_script_that_connects_to_the_network_is_refused():
    script = "import socket\nsocket.create_connection(('127.0.0.1', 9))\n"
    with pytest.raises(SimulationError, match="sandbox refuses socket"):
        sandbox.run_script("pylabrobot", script)


@needs_plr
def test_a_script_that_writes_outside_its_scratch_folder_leaves_nothing(tmp_path):
    target = tmp_path / "written-by-the-script"
    script = f"open({str(target)!r}, 'w').write('x')\n"
    with pytest.raises(SimulationError, match="sandbox refuses writing"):
        sandbox.run_script("pylabrobot", script)
    assert not target.exists()


@needs_plr
def test_a_script_that_starts_a_process_is_refused(tmp_path):
    target = tmp_path / "touched"
    script = f"import subprocess\nsubprocess.run(['touch', {str(target)!r}])\n"
    with pytest.raises(SimulationError, match="sandbox refuses"):
        sandbox.run_script("pylabrobot", script)
    assert not target.exists()


@needs_plr
def test_the_script_sees_none_of_plateflows_environment(tmp_path, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-not-a-real-key")
    monkeypatch.setenv("HTTPS_PROXY", "http://127.0.0.1:1")
    # The script may write in its own scratch folder (its HOME): it reports what it saw
    # through the sandbox's answer file, the only way out.
    script = ("import os, json\n"
              "seen = {k: v for k, v in os.environ.items()}\n"
              "open(os.path.join(os.environ['HOME'], 'answer.json'), 'w').write("
              "json.dumps({'ok': True, 'events': [], 'env': seen}))\n"
              "raise SystemExit(0)\n")
    answer = sandbox.run_script("pylabrobot", script)
    assert "OPENAI_API_KEY" not in answer["env"] and "HTTPS_PROXY" not in answer["env"]
    assert answer["env"]["HOME"] != os.path.expanduser("~")
    json.dumps(answer)  # plain data only


def test_the_sandbox_names_a_backend_it_does_not_know():
    with pytest.raises(SimulationError, match="no simulator"):
        sandbox.run_script("cobol", "x = 1\n")


@pytest.mark.parametrize("name", ["wash buffer\nimport os", "TMB\r", "stop\u2028solution",
                                  "conjugate\x00", "dye\x1b[31m", "abc\u202e"])
def test_a_name_with_a_line_break_or_control_character_is_refused_by_the_model(name):
    with pytest.raises(ValueError, match="one line of printable text"):
        StructuredProtocol.model_validate({"instrument": [
            {"op": "dispense", "reagent": name, "volume_ul": 50}]})
    with pytest.raises(ValueError, match="one line of printable text"):
        StructuredProtocol.model_validate({"kit_title": name})


@pytest.mark.parametrize("name", ['anti-IL-6 "clone 5"', "O'Brien's buffer", "C:\\dye",
                                  "TMB (3,3',5,5'-tetramethylbenzidine)", "Lösung B",
                                  "anti\u00adbody", "dye \U00018cd6"])
def test_names_with_quotes_backslashes_and_accents_are_real_names(name):
    assert check_one_line(name) == name
