"""The speed-ups of issue 15 change no result: the same labels, the same validation, the
same stored record, the same YAML data.

Each fast path is checked against the slow way it replaced (kept here as the reference).
"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from plateflow.loop import translate
from plateflow.model.command_labels import command_label, command_labels
from plateflow.model.commands import (
    Aspirate,
    Dispense,
    Eject,
    Install,
    ManualAddition,
    Pause,
    PlateWells,
    ReservoirPosition,
    SlotRef,
    SolutionWaste,
    Trans,
)
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.store import RunStore
from plateflow.store.compress import CorruptRecordError, pack, unpack
from plateflow.validate.symbolic import SymbolicValidator
from plateflow.yamlio import PYTHON_LOADER, safe_load

REPO = Path(__file__).resolve().parents[2]

TEXT = """Coat-free sandwich test written for these tests

Pipette 50 µL of each standard, blank and sample into the wells.
Incubate for 45 minutes at room temperature.
Wash 3 times with 200 µL of Wash Buffer.
Add 50 µL of Detection Reagent to each well and incubate for 20 minutes.
Wash 3 times with 200 µL of Wash Buffer.
Add 50 µL of Substrate Solution. Incubate for 10 minutes in the dark.
Add 25 µL of Stop Solution.
Read the absorbance at 450 nm.
"""


def _layout() -> PlateLayout:
    wells = [WellAssignment(well="A1", role=WellRole.BLANK)]
    wells += [WellAssignment(well=f"{r}1", role=WellRole.CALIBRANT, level=i + 1,
                             concentration=100 / 2 ** i) for i, r in enumerate("BCDEFG")]
    wells += [WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample=f"S{c}")
              for r in "ABCDEFGH" for c in (2, 3)]
    return PlateLayout(plate=PlateFormat(size=96), wells=wells, name="speed test")


def _label_by_dump(command) -> str:  # noqa: ANN001 - the implementation before issue 15
    op = command.op
    data = command.model_dump(exclude={"module", "op", "step", "rule"})
    parts = []
    for key, value in data.items():
        if isinstance(value, dict) and value.get("kind") == "plate":
            parts.append("plate " + ",".join(value["wells"]))
        elif isinstance(value, dict) and value.get("kind") == "reservoir":
            parts.append(f"reservoir {value['position']}")
        elif isinstance(value, dict) and value.get("kind") == "waste":
            parts.append("waste")
        elif isinstance(value, dict) and "deck" in value:
            parts.append(f"{key}={value['deck']}/{value['slot']}")
        elif key == "volume_ul":
            parts.append(f"{value:g} µL")
        elif value is True and key in ("above", "park"):
            parts.append("from above" if key == "above" else "park")
        elif value is False:
            continue
        elif key == "adds" and value:
            parts.append(f"by hand into {len(value)} well{'s' if len(value) > 1 else ''}")
        elif value in (None, [], ""):
            continue
        else:
            parts.append(f"{key}={value}")
    return f"{op}({', '.join(parts)})" if parts else op


@pytest.fixture(scope="module")
def record():
    run = translate(TEXT, _layout(), "bioforge", store=None, attempts=1, samples="robot")
    assert run.final is not None and run.final.sequence is not None, run.error
    return run


def test_labels_match_a_full_dump_for_every_compiled_command(record) -> None:
    commands = record.final.sequence.commands
    assert len(commands) > 100
    for command in commands:
        assert command_label(command) == _label_by_dump(command)
    # The listing's labels, each distinct ASPIRATE/DISPENSE formatted once: the same text.
    assert command_labels(commands) == [command_label(c) for c in commands]


def test_labels_of_a_list_tell_apart_commands_that_share_a_location() -> None:
    """One shared location, different volumes, liquids or heights: no label is reused."""
    plate = PlateWells(wells=["A1", "B1"])
    commands = [Aspirate(source=plate, volume_ul=10, liquid="Wash"),
                Aspirate(source=plate, volume_ul=10, liquid="Stop"),
                Aspirate(source=plate, volume_ul=12.5, liquid="Wash"),
                Dispense(dest=plate, volume_ul=10), Dispense(dest=plate, volume_ul=10, above=True),
                Dispense(dest=PlateWells(wells=["C1", "D1"]), volume_ul=10),
                Aspirate(source=plate, volume_ul=10, liquid="Wash")]
    labels = command_labels(commands)
    assert labels == [command_label(c) for c in commands]
    assert len(set(labels)) == 6 and labels[0] == labels[-1]


@pytest.mark.parametrize("command", [
    Dispense(dest=PlateWells(wells=["A1", "B1"]), volume_ul=12.5, above=True, step=2),
    Dispense(dest=SolutionWaste(), volume_ul=300),
    Dispense(dest=ReservoirPosition(position=4), volume_ul=0.5),
    Aspirate(source=ReservoirPosition(position=3), volume_ul=100, liquid="Wash Buffer"),
    Aspirate(source=PlateWells(wells=["A1", "A5", "A9", "A13"]), volume_ul=4e-3, step=0),
    Aspirate(source=SolutionWaste(), volume_ul=1),
    Install(tips=[0, 1, 2, 3]),
    Eject(park=True),
    Trans(source=SlotRef(deck="main", slot="home"), dest=SlotRef(deck="main", slot="shaker")),
    Pause(message="add the samples", adds=[ManualAddition(well="A1", liquid="S1", volume_ul=5)]),
    Pause(message="", adds=[]),
], ids=lambda c: c.op)
def test_labels_match_a_full_dump_for_hand_made_commands(command) -> None:
    assert command_label(command) == _label_by_dump(command)


_LOCATIONS = st.one_of(
    st.builds(PlateWells, wells=st.lists(st.sampled_from(["A1", "B2", "P24", "AF48"]),
                                         min_size=1, max_size=8)),
    st.builds(ReservoirPosition, position=st.integers(1, 10_000)),
    st.just(SolutionWaste()))
_VOLUMES = st.floats(min_value=1e-9, max_value=1e9, allow_nan=False, allow_infinity=False)


@given(where=_LOCATIONS, volume=_VOLUMES, liquid=st.text(max_size=20), above=st.booleans())
def test_transfer_labels_match_a_full_dump(where, volume, liquid, above) -> None:
    # ASPIRATE and DISPENSE have their own fast path (nearly every command of a plan).
    for command in (Aspirate(source=where, volume_ul=volume, liquid=liquid),
                    Dispense(dest=where, volume_ul=volume, above=above)):
        assert command_label(command) == _label_by_dump(command)


def test_the_reference_is_the_loops_own_parse_and_the_result_is_unchanged(monkeypatch) -> None:
    """With the rules parser the validator does not parse the text a second time, and
    its verdict is the one it gives from a parse of its own."""
    import plateflow.parse as parse_package
    from plateflow.model.platform import load_platform

    calls = []
    real = parse_package.parse_protocol

    def counting(text: str):  # noqa: ANN202
        calls.append(text)
        return real(text)

    monkeypatch.setattr(parse_package, "parse_protocol", counting)
    fast = translate(TEXT, _layout(), "bioforge", store=None, attempts=1, samples="robot")
    assert len(calls) == 1
    own_parse = SymbolicValidator(load_platform("bioforge"), reference=lambda t: real(t))
    slow = translate(TEXT, _layout(), "bioforge", store=None, attempts=1, samples="robot",
                     symbolic=own_parse)
    assert len(calls) == 2  # the loop's parse; the validator parsed on its own
    keep = {"criterion", "severity", "message", "location", "fix"}
    assert [f.model_dump(include=keep) for f in fast.final.findings] == \
        [f.model_dump(include=keep) for f in slow.final.findings]
    assert fast.final.verdict.notes == slow.final.verdict.notes
    assert fast.passed == slow.passed


def test_a_custom_reference_is_still_asked() -> None:
    asked = []

    def reference(text: str):  # noqa: ANN202
        asked.append(text)
        from plateflow.parse import parse_protocol

        return parse_protocol(text)

    from plateflow.model.platform import load_platform

    validator = SymbolicValidator(load_platform("bioforge"), reference=reference)
    translate(TEXT, _layout(), "bioforge", store=None, attempts=1, samples="robot",
              symbolic=validator)
    assert asked == [TEXT]


def test_user_values_do_not_leak_into_the_reference(record) -> None:
    """The primed reference is a copy: setting a value on the loop's protocol leaves it."""
    from plateflow.model.platform import load_platform

    validator = SymbolicValidator(load_platform("bioforge"))
    protocol = record.final.protocol
    validator.prime(TEXT, protocol.model_copy(deep=True))
    protocol_copy = validator.reference(TEXT)
    assert protocol_copy is not protocol
    assert protocol_copy.model_dump() == protocol.model_dump()


def test_the_stored_attempt_is_compressed_and_reads_back_the_same(record, tmp_path) -> None:
    store = RunStore(tmp_path / "runs.sqlite")
    store.save_run(record)
    for attempt in record.attempts:
        store.save_attempt(record.id, attempt)
    import sqlite3

    with sqlite3.connect(store.path) as db:
        (raw,) = db.execute("SELECT record_json FROM attempts").fetchone()
    text = record.attempts[0].model_dump_json()
    # SQLite keeps the zlib stream as bytes (PostgreSQL gets base64 text: tests/store)
    assert isinstance(raw, bytes) and raw.startswith(b"PFZB") and len(raw) * 10 < len(text)
    again = store.get_run(record.id)
    assert again.attempts[0].model_dump_json() == text


def test_a_row_written_before_compression_still_reads(record, tmp_path) -> None:
    store = RunStore(tmp_path / "runs.sqlite")
    store.save_run(record)
    import sqlite3

    with sqlite3.connect(store.path) as db:  # as the store wrote it before issue 15
        db.execute("INSERT INTO attempts (run_id, number, started_at, passed, findings_json, "
                   "parse_s, compile_s, simulate_s, validate_s, record_json) "
                   "VALUES (?, 1, ?, 1, '[]', 0, 0, 0, 0, ?)",
                   (record.id, record.attempts[0].started_at,
                    record.attempts[0].model_dump_json()))
    assert store.get_run(record.id).attempts[0].passed == record.attempts[0].passed


@pytest.mark.parametrize("text", ["", "{}", '{"a": "µL ✓"}', "x" * 100_000])
def test_pack_round_trips(text: str) -> None:
    assert unpack(pack(text)) == text
    assert unpack(pack(text, binary=True)) == text
    # pydantic's JSON bytes pack to the same stored value as their text (save_attempt)
    assert pack(text.encode("utf-8"), binary=True) == pack(text, binary=True)
    assert pack(text.encode("utf-8")) == pack(text)
    assert unpack(memoryview(pack(text, binary=True))) == text  # type: ignore[arg-type]
    assert unpack(text) == text
    assert unpack(text.encode("utf-8")) == text


def test_a_damaged_packed_value_is_one_clear_error() -> None:
    with pytest.raises(CorruptRecordError, match="damaged"):
        unpack(pack("{}")[:-3] + "xyz")
    with pytest.raises(CorruptRecordError, match="damaged"):
        unpack(pack('{"a": 1}', binary=True)[:-3])  # type: ignore[arg-type]
    with pytest.raises(CorruptRecordError, match="damaged"):
        unpack(b"\xff\xfe not text")


@pytest.mark.parametrize("path", sorted(
    p.relative_to(REPO) for p in (REPO / "plateflow").rglob("*.yaml")), ids=str)
def test_every_bundled_yaml_table_loads_the_same_as_with_pyyamls_python_loader(path) -> None:
    text = (REPO / path).read_text("utf-8")
    assert safe_load(text) == yaml.load(text, Loader=PYTHON_LOADER)  # noqa: S506 (safe)


def test_the_command_listing_is_the_line_by_line_format(record) -> None:
    from plateflow.loop.outputs import rule_trace

    sequence = record.final.sequence
    listing = rule_trace(record.final.protocol, sequence).splitlines()
    start = listing.index(f"Commands ({len(sequence.commands)}; #, step, rule, command)") + 1
    expected = [f"{i + 1:>5}  {'[-]' if c.step is None else f'[{c.step + 1}]':>5}  "
                f"{c.rule or '-':<14} {_label_by_dump(c)}"
                for i, c in enumerate(sequence.commands)]
    assert listing[start:] == expected
