"""Repeated commands are one object, and the JSON written from the pieces is pydantic's.

The compiler emits the same ASPIRATE or DISPENSE again (a wash cycle's draws, each cycle's
emptying of a group) as one command object (compile/context.py), the simulator lets the
wells of one command that moved the same share a ledger entry, and
:mod:`plateflow.model.shared_json` writes each distinct command once.  None of it may
change what a plan does or how it reads: the same simulation as the plan validated from
its JSON (distinct objects), and byte for byte the JSON ``to_json`` writes.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import pytest
from pydantic import BaseModel, Field, computed_field

from plateflow.compile import compile_protocol
from plateflow.loop.record import AttemptRecord
from plateflow.model.commands import (
    COMMAND_ADAPTER,
    Aspirate,
    CommandSequence,
    ReservoirPosition,
)
from plateflow.model.layout_io import read_layout
from plateflow.model.platform import load_platform
from plateflow.model.shared_json import commands_json, sequence_json, with_field_json
from plateflow.parse import parse_protocol
from plateflow.simulate import simulate

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
CASES = ("elisa_kit_manual", "bradford", "bca")


def _plan(name: str) -> CommandSequence:
    text = (EXAMPLES / f"{name}.txt").read_text(encoding="utf-8")
    layout = read_layout(EXAMPLES / f"{name}_layout.csv")
    return compile_protocol(parse_protocol(text), layout, load_platform("bioforge"))


@pytest.mark.parametrize("name", CASES)
def test_repeated_transfers_are_one_object_and_simulate_as_distinct_ones(name: str) -> None:
    sequence = _plan(name)
    commands = sequence.commands
    assert len({id(c) for c in commands}) < len(commands)  # the washes repeat themselves
    # the same plan with every command its own object, as read from a file
    distinct = CommandSequence.model_validate_json(sequence.model_dump_json())
    assert len({id(c) for c in distinct.commands}) == len(distinct.commands)
    platform = load_platform("bioforge")
    ours, theirs = simulate(sequence, platform), simulate(distinct, platform)
    assert ours.ok
    assert ours.model_dump_json() == theirs.model_dump_json()


@pytest.mark.parametrize("name", CASES)
@pytest.mark.parametrize("indent", [None, 2])
@pytest.mark.parametrize("exclude", [frozenset(), frozenset({"assumptions"})])
def test_sequence_json_is_pydantics(name: str, indent: int | None,
                                    exclude: frozenset[str]) -> None:
    sequence = _plan(name)
    expected = CommandSequence.__pydantic_serializer__.to_json(
        sequence, indent=indent, exclude=set(exclude) or None)
    assert sequence_json(sequence, indent=indent, exclude=exclude) == expected
    distinct = CommandSequence.model_validate_json(expected)
    assert sequence_json(distinct, indent=indent, exclude=exclude) == expected


def test_the_digest_and_an_attempt_record_read_the_same() -> None:
    sequence = _plan("elisa_kit_manual")
    data = CommandSequence.__pydantic_serializer__.to_json(sequence, exclude={"assumptions"})
    assert sequence.digest() == hashlib.sha256(data).hexdigest()[:12]
    attempt = AttemptRecord(number=1, sequence=sequence,
                            simulation=simulate(sequence, load_platform("bioforge")))
    assert with_field_json(attempt, "sequence", sequence_json(sequence)) == \
        AttemptRecord.__pydantic_serializer__.to_json(attempt)
    assert with_field_json(attempt, "sequence", sequence_json(sequence, indent=2), indent=2) \
        == AttemptRecord.__pydantic_serializer__.to_json(attempt, indent=2)


@pytest.mark.parametrize("indent", [None, 2, 4])
def test_commands_json_of_short_and_empty_lists(indent: int | None) -> None:
    shared = Aspirate(source=ReservoirPosition(position=2), volume_ul=50.0, liquid="x")
    for commands in ([], [shared], [shared, shared, Aspirate(
            source=ReservoirPosition(position=3), volume_ul=5, liquid='a "quoted"\nname')]):
        assert commands_json(commands, indent) == COMMAND_ADAPTER.dump_json(
            commands, indent=indent)


class _Toy(BaseModel):
    hidden: int = Field(default=1, exclude=True)
    before: str = 'a "b"'
    middle: list[int] = Field(default_factory=lambda: [1, 2])
    after: dict[str, float] = Field(default_factory=lambda: {"x": 1.5})


class _Computed(_Toy):
    @computed_field  # type: ignore[prop-decorator]
    @property
    def total(self) -> int:
        return sum(self.middle)


@pytest.mark.parametrize("model", [_Toy(), _Computed()])
@pytest.mark.parametrize("indent", [None, 2])
@pytest.mark.parametrize("exclude", [frozenset(), frozenset({"before"}),
                                     frozenset({"before", "after"}), frozenset({"middle"})])
def test_with_field_json_is_pydantics_around_any_field(model: BaseModel, indent: int | None,
                                                       exclude: frozenset[str]) -> None:
    serializer = type(model).__pydantic_serializer__
    value = b"[1,2]" if indent is None else b"[\n  1,\n  2\n]"  # the list as its own document
    assert with_field_json(model, "middle", value, indent, exclude) == serializer.to_json(
        model, indent=indent, exclude=set(exclude) or None)
