"""Fuzzing the three inputs a user hands plateflow: protocol texts, layouts, command files.

Properties, for any input: the command ends with exit 0, 1 (not verified) or 2 (refused);
never a traceback; a refusal is exactly one ``error:`` line; a refused command writes
nothing; whatever is written is strict JSON (no NaN/Infinity); a layout either keeps every
row it was given or names the line it cannot use.

The default run tries a few hundred examples; the tests marked ``long`` try 10,000 of each
input kind (``python -m pytest -q -m long tests/fuzz``).
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from plateflow.cli.main import app
from plateflow.errors import LayoutError
from plateflow.fileio import JSONInputError, loads_strict
from plateflow.model.layout import PlateFormat
from plateflow.model.layout_io import parse_layout_csv

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
runner = CliRunner()

QUICK = settings(max_examples=150, deadline=None, database=None,
                 suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
LONG = settings(max_examples=10_000, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


def check_cli(args: list[str], allowed: tuple[int, ...] = (0, 1, 2)):
    result = runner.invoke(app, args)
    assert result.exit_code in allowed, result.output
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise result.exception  # a traceback: the property fails with it
    if result.exit_code == 2:
        errors = [ln for ln in result.output.splitlines() if ln.startswith("error:")]
        assert len(errors) == 1 and len(errors[0]) > len("error: "), result.output
    return result


# --- protocol texts ---------------------------------------------------------------------

WORDS = ["Add", "add", "Pipette", "µL", "ul", "uL", "mL", "µl of", "sample", "standards",
         "to each well", "to all wells", "Incubate", "for", "minutes", "min", "hours", "h",
         "overnight", "at", "°C", "ºC", "37", "4", "room temperature", "RT", "Wash", "3 times",
         "3x", "with", "300", "wash buffer", "Read", "absorbance", "at 450 nm", "nm", "rpm",
         "shake", "then", "and", "inf", "NaN", "nan", "Infinity", "-inf", "1e400", "1e-400",
         "-5", "0", "0.0001", "9" * 40, "9" * 400, "1,000", "1.000,5", "½", "~", "–", "-",
         "1-2", "x",
         "\u202e", "\u200b", "\x07", "\x1b[31m", "\r\n", "\n", "\n\n", "\t", ";", ":", "•",
         "1.", "2)", "Step 3:", "(", ")", "[", "]", '"', "'", "#", "**", "<INSTRUMENT>",
         "</MANUAL>", "{", "}", "Ａｄｄ", "１００", "μL", "l", "L", "s", "sec", "days", "weeks",
         "500 °C", "-90 °C", "5000 µL", "0.01 µL", "1000000 hours", "reservoir 99"]

protocol_texts = st.lists(
    st.one_of(st.sampled_from(WORDS), st.text(max_size=8),
              st.integers(min_value=-10**30, max_value=10**30).map(str),
              st.floats(allow_nan=True, allow_infinity=True).map(repr)),
    min_size=1, max_size=50,
).map(" ".join)


def check_protocol_text(text: str, command: str) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "protocol.txt"
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        out = Path(tmp) / "out"
        if command == "parse":
            result = check_cli(["parse", str(path), "--format", "bench"], allowed=(0, 2))
            if result.exit_code == 0:
                body = result.stdout if hasattr(result, "stdout") else result.output
                loads_strict(body[body.index("{"):])
            return
        result = check_cli(["translate", str(path), "-o", str(out), "-n", "1", "--no-store",
                            "-q"])
        if result.exit_code == 2:
            assert not out.exists(), "a refused run wrote outputs"
        else:
            for written in out.rglob("*.json"):
                loads_strict(written.read_text(encoding="utf-8"))


@QUICK
@given(protocol_texts)
def test_any_protocol_text_parses_or_is_refused_in_one_line(text):
    check_protocol_text(text, "parse")


@settings(QUICK, max_examples=60)
@given(protocol_texts)
def test_any_protocol_text_translates_or_fails_cleanly(text):
    check_protocol_text(text, "translate")


@pytest.mark.long
@LONG
@given(protocol_texts)
def test_long_protocol_texts_parse(text):
    check_protocol_text(text, "parse")


@pytest.mark.long
@settings(LONG, max_examples=2_000)
@given(protocol_texts)
def test_long_protocol_texts_translate(text):
    check_protocol_text(text, "translate")


# --- layouts ----------------------------------------------------------------------------

def _wells(size: int) -> list[str]:
    return PlateFormat(size=size).wells()  # type: ignore[arg-type]


well_names = st.one_of(
    st.sampled_from(_wells(96)), st.sampled_from(_wells(384)), st.sampled_from(_wells(1536)),
    st.sampled_from(["A0", "I1", "A13", "Q1", "AG1", "BA1", "a01", " B2 ", "1A", "", "A1A1"]),
    st.text(max_size=6))
roles = st.one_of(st.sampled_from(["blank", "calibrant", "standard", "STD", "sample", "control",
                                   "empty", "qc", ""]), st.text(max_size=6))
numbers = st.one_of(st.just(""), st.sampled_from(["nan", "inf", "-inf", "1e400", "-1", "1.5",
                                                  "0", "99999999999", "1,5"]),
                    st.integers(-5, 2000).map(str),
                    st.floats(allow_nan=True, allow_infinity=True).map(repr))
cells = st.one_of(st.text(max_size=6), st.sampled_from(['"', '"S1', 'S "1"', '""', "x" * 200]))


@st.composite
def layouts(draw):
    delimiter = draw(st.sampled_from([",", ";", "\t"]))
    newline = draw(st.sampled_from(["\n", "\r\n", "\r"]))
    rows = []
    for _ in range(draw(st.integers(0, 40))):
        row = [draw(well_names), draw(roles), draw(numbers), draw(numbers), draw(cells),
               draw(numbers)]
        if draw(st.booleans()):
            row[4] = f'"{row[4]}"'  # sometimes quoted, sometimes broken by a quote inside
        rows.append(delimiter.join(row))
    if draw(st.booleans()):  # a whole 1536-well plate now and then
        rows += [f"{w}{delimiter}sample" + delimiter * 4 for w in _wells(1536)[
            : draw(st.integers(0, 1536))]]
    header = delimiter.join(["well", "role", "level", "concentration", "sample", "replicate"])
    head = [draw(st.sampled_from(["", "# plate: 384", "# plate: 1536", "# plate 96",
                                  "# plate: 7", "# a comment"]))]
    text = newline.join([*head, header, *rows]) + draw(st.sampled_from(["", newline]))
    bom = draw(st.sampled_from(["", "\ufeff"]))
    return bom + text


def read_or_refused(text: str, size):  # noqa: ANN201 - a PlateLayout or None
    """The layout ``text`` reads as, or None when it is refused in one clear line."""
    try:
        return parse_layout_csv(text, size=size)
    except LayoutError as exc:
        message = str(exc)
        assert message and "\n" not in message and "Traceback" not in message
        return None


def check_layout(text: str, size) -> None:
    layout = read_or_refused(text, size)
    if layout is None:
        return
    # Accepted: every data row became a well on the plate, none dropped or merged.
    data_rows = [ln for ln in text.lstrip("\ufeff").splitlines()
                 if ln.strip() and not ln.lstrip().startswith("#")][1:]
    data_rows = [ln for ln in data_rows if ln.replace(",", "").replace(";", "")
                 .replace("\t", "").strip()]
    assert len(layout.wells) == len(data_rows)
    names = [w.well for w in layout.wells]
    assert len(set(names)) == len(names)
    order = layout.plate.order()
    assert all(name in order for name in names)
    if size is not None:
        assert layout.plate.size == size


@QUICK
@given(layouts(), st.sampled_from([None, 96, 384, 1536]))
def test_any_layout_is_read_whole_or_refused_naming_the_line(text, size):
    check_layout(text, size)


@settings(QUICK, max_examples=40)
@given(layouts())
def test_a_refused_layout_writes_nothing(text):
    with tempfile.TemporaryDirectory() as tmp:
        layout = Path(tmp) / "layout.csv"
        layout.write_text(text, encoding="utf-8", newline="")
        out = Path(tmp) / "out"
        result = check_cli(["compile", str(EXAMPLES / "fig5_structured.json"), "-l",
                            str(layout), "-o", str(out)], allowed=(0, 2))
        if result.exit_code == 2:
            assert not out.exists()


map_cells = st.one_of(st.just(""), st.sampled_from(
    ["STD 300 pg/mL", "Std_1", "S1", "S01", "Blank", "NSB", "B0", "Ctrl_LOW", "no enzyme blank",
     "SAMPLE_07", "1:1000", "STD_0", "std 1e400", "S nan", "-", "empty", "S1_x" * 30]),
    st.text(st.characters(blacklist_characters=',;\t\r\n"',
                          blacklist_categories=("Cs", "Cc", "Zl", "Zp")),
            max_size=8))
"""A grid cell: no delimiter, quote or line break inside (those are the list reader's
fuzzing), so that each filled cell is one well."""


@st.composite
def plate_maps(draw):
    """A plate map drawn as a grid: a header of column numbers, a row per plate row, a cell
    per well (words of the label table, numbers, odd text, a stray cell past the columns)."""
    delimiter = draw(st.sampled_from([",", ";", "\t"]))
    columns = draw(st.sampled_from([4, 12, 24]))
    letters = "ABCDEFGHIJKLMNOP"[:draw(st.integers(0, 16))]
    rows = [delimiter.join(["", *map(str, range(1, columns + 1))])]
    for letter in letters:
        cells = [draw(map_cells) for _ in range(columns + draw(st.sampled_from([0, 0, 1])))]
        rows.append(delimiter.join([letter, *cells]))
    head = draw(st.sampled_from(["", "# plate: 384\n"]))
    return head + "\n".join(rows) + "\n"


def check_plate_map(text: str, size) -> None:
    layout = read_or_refused(text, size)
    if layout is None:
        return
    # Accepted: each filled cell of a lettered row is a well, and no other well is.
    lines = [line for line in text.splitlines() if line and not line.startswith("#")]
    mark = lines[0][0]  # the header opens with its empty corner cell and the delimiter
    filled = sum(1 for line in lines[1:]
                 for cell in line.split(mark)[1:] if cell.strip())
    assert len(layout.wells) == filled
    assert len({w.well for w in layout.wells}) == len(layout.wells)


@QUICK
@given(plate_maps(), st.sampled_from([None, 384]))
def test_any_plate_map_is_read_whole_or_refused_naming_the_line(text, size):
    check_plate_map(text, size)


@pytest.mark.long
@LONG
@given(plate_maps(), st.sampled_from([None, 96, 384]))
def test_long_plate_maps(text, size):
    check_plate_map(text, size)


@pytest.mark.long
@LONG
@given(layouts(), st.sampled_from([None, 96, 384, 1536]))
def test_long_layouts(text, size):
    check_layout(text, size)


# --- command files ----------------------------------------------------------------------

def _compiled() -> str:
    with tempfile.TemporaryDirectory() as tmp:
        result = runner.invoke(app, ["compile", str(EXAMPLES / "fig5_structured.json"), "-l",
                                     str(EXAMPLES / "fig5_layout.csv"), "-o", tmp])
        assert result.exit_code == 0, result.output
        return (Path(tmp) / "commands.json").read_text(encoding="utf-8")


COMMANDS_TEXT = _compiled()
COMMANDS = json.loads(COMMANDS_TEXT)

json_values = st.recursive(
    st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6),
              st.floats(allow_nan=False, allow_infinity=False), st.text(max_size=10),
              st.sampled_from(["A1", "Z99", "reservoir", "plate_reader", "shaker", "NaN"])),
    lambda inner: st.one_of(st.lists(inner, max_size=4),
                            st.dictionaries(st.text(max_size=6), inner, max_size=4)),
    max_leaves=10)
raw_tokens = st.sampled_from(["NaN", "Infinity", "-Infinity", "1e400", "-1e400", "[" * 200,
                              "{}", "[]", '"', "9" * 30])


@st.composite
def command_files(draw):
    data = json.loads(COMMANDS_TEXT)
    commands = data["commands"]
    for _ in range(draw(st.integers(0, 4))):
        kind = draw(st.sampled_from(["set", "drop-key", "drop", "dup", "swap"]))
        i = draw(st.integers(0, len(commands) - 1)) if commands else 0
        if not commands:
            break
        if kind == "set":
            key = draw(st.one_of(st.sampled_from(sorted(commands[i])), st.text(max_size=5)))
            commands[i][key] = draw(json_values)
        elif kind == "drop-key" and commands[i]:
            commands[i].pop(draw(st.sampled_from(sorted(commands[i]))))
        elif kind == "drop":
            commands.pop(i)
        elif kind == "dup":
            commands.insert(i, dict(commands[i]))
        else:
            j = draw(st.integers(0, len(commands) - 1))
            commands[i], commands[j] = commands[j], commands[i]
    text = json.dumps(data)
    if draw(st.booleans()):  # a raw token JSON itself cannot carry (or a cut-off file)
        where = draw(st.integers(0, len(text)))
        token = draw(st.one_of(raw_tokens, st.just("")))
        text = text[:where] + token + text[where + (len(token) if draw(st.booleans()) else 0):]
    return text


def check_command_file(text: str) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "commands.json"
        path.write_text(text, encoding="utf-8")
        result = check_cli(["simulate", str(path)])
        if result.exit_code == 0:
            try:
                loads_strict(text)
            except JSONInputError as exc:  # pragma: no cover - the property's failure
                raise AssertionError(f"accepted a file strict JSON refuses: {exc}") from None


@QUICK
@given(command_files())
def test_any_command_file_simulates_or_is_refused_in_one_line(text):
    check_command_file(text)


@pytest.mark.long
@LONG
@given(command_files())
def test_long_command_files(text):
    check_command_file(text)
