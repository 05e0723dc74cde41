"""Nothing a name holds can become code in an exported robot script.

The emitter's functions are checked one by one with hostile text (hypothesis), then
whole exports for every platform are built with hostile reagent names and kit titles
(the model's own check bypassed, as a buggy parser or a hand-edited file might): each
script must parse, pass the audit, name no injected identifier anywhere as code, and
make exactly the calls the same export with a plain name makes.
"""

from __future__ import annotations

import ast
import math

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from plateflow.errors import PlatformError
from plateflow.export import EXPORT_PLATFORMS, build_export, emit
from plateflow.export.handling import handling_table
from plateflow.model.layout import default_layout
from plateflow.model.protocol import StructuredProtocol

MARKER = "INJECTED_MARKER"

BREAKERS = ["\n", "\r", "\r\n", "\u2028", "\u2029", "\x0b", "\x0c", "\x85", "\x1c", '"""',
            "'''", "'", '"', "\\", "\\n", "#", ")", "\x00", "\u202e", "\t"]
"""Characters and sequences that end a comment, a string or a line for some reader."""

hostile_text = st.lists(st.one_of(st.sampled_from(BREAKERS), st.text(max_size=8)),
                        max_size=8).map("".join)


@given(hostile_text)
def test_a_literal_reads_back_as_the_same_text_on_one_line(text):
    source = emit.literal(text)
    assert len(source.splitlines()) == 1
    assert ast.literal_eval(source) == text


@given(hostile_text)
def test_a_comment_stays_one_line_and_adds_no_statement(text):
    source = f"x = 1  {emit.comment(text + MARKER + '()')}\ny = 2\n"
    tree = ast.parse(source)
    assert [type(node) for node in tree.body] == [ast.Assign, ast.Assign]
    assert len(emit.comment(text).splitlines()) == 1


@given(st.lists(hostile_text, max_size=5))
def test_a_docstring_is_one_string_whatever_its_lines_hold(lines):
    tree = ast.parse(emit.docstring([*lines, f'"""\n{MARKER}()\n"""']) + "\nz = 3\n")
    assert isinstance(tree.body[0], ast.Expr) and isinstance(tree.body[0].value, ast.Constant)
    assert len(tree.body) == 2


@given(hostile_text)
def test_an_identifier_is_plain_ascii_and_never_a_keyword(text):
    name = emit.ident(text)
    assert name.isascii() and name.isidentifier()
    ast.parse(f"{name} = 1")


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_a_number_reads_back_exactly(value):
    assert float(ast.literal_eval(emit.number(value))) == value


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_a_number_that_is_not_finite_is_refused(value):
    with pytest.raises(PlatformError, match="finite"):
        emit.number(value)


@pytest.mark.parametrize("name", ["labware(); import os", "a b", "class", "Ünïcode"])
def test_a_platform_name_used_as_code_must_be_a_plain_identifier(name):
    with pytest.raises(PlatformError, match="plain Python name"):
        emit.symbol(name, "PyLabRobot resource")


@pytest.mark.parametrize("script", [
    "import os\n", "from subprocess import run\n", "x = __import__('os')\n",
    "exec('1')\n", "open('/etc/passwd')\n", "x = ().__class__\n", "f = lambda: 1\n",
])
def test_the_audit_refuses_what_no_exporter_writes(script):
    with pytest.raises(PlatformError, match="line 1"):
        emit.audit(script, imports=("opentrons",))


def _hostile_protocol(name: str, title: str) -> StructuredProtocol:
    """A small assay whose liquid names and title are ``name`` / ``title``, unchecked."""
    checked = StructuredProtocol.model_validate({"kit_title": "plain", "instrument": [
        {"op": "dispense", "reagent": "sample", "volume_ul": 50, "from_layout": True,
         "target": "sample_like"},
        {"op": "dispense", "reagent": "conjugate", "volume_ul": 50, "reservoir": 2},
        {"op": "incubate", "duration_s": 600},
        {"op": "wash", "repeats": 2, "volume_ul": 200, "reagent": "wash buffer"},
        {"op": "read", "wavelength_nm": 450},
    ], "reservoirs": [{"reservoir": 2, "reagent": "conjugate"}]})
    steps = [step.model_copy(update={"reagent": name}) if step.op == "dispense"
             and not step.from_layout else step for step in checked.instrument]
    reservoirs = [r.model_copy(update={"reagent": name}) for r in checked.reservoirs]
    return checked.model_copy(update={"kit_title": title, "instrument": steps,
                                      "reservoirs": reservoirs})


def _code_names(tree: ast.AST) -> set[str]:
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Name):
            names.add(node.id)
        elif isinstance(node, ast.Attribute):
            names.add(node.attr)
        elif isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.alias):
            names.add(getattr(node, "name", "") or "")
    return names


def _calls(tree: ast.AST) -> list[str]:
    return sorted(ast.unparse(node.func) for node in ast.walk(tree) if isinstance(node, ast.Call))


@pytest.mark.parametrize("platform_id", EXPORT_PLATFORMS)
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(prefix=st.sampled_from(BREAKERS), suffix=hostile_text)
def test_hostile_names_never_become_code_in_any_export(platform_id, prefix, suffix):
    name = f"conjugate{prefix}{MARKER}(){prefix}{suffix}"
    title = f"kit{prefix}{MARKER}(){suffix}"
    # a word of a liquid kind ("wash", "serum") rightly changes how it is pipetted (rates,
    # blow-outs): the calls are compared between names of one kind
    assume(handling_table().kind_of(name) == handling_table().kind_of("conjugate"))
    plain = build_export(_hostile_protocol("conjugate", "kit"), default_layout(), platform_id)
    hostile = build_export(_hostile_protocol(name, title), default_layout(), platform_id)
    tree = ast.parse(hostile.script)  # build_export has already audited it
    assert MARKER not in _code_names(tree)
    assert _calls(tree) == _calls(ast.parse(plain.script))
