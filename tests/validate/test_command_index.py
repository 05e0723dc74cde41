"""The plan checks' shared command index (plateflow/validate/command_index.py) gives the
answers each check used to get from its own walk over the commands."""

from __future__ import annotations

from plateflow.compile import compile_protocol
from plateflow.model.commands import CommandSequence, Pause
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.parse import parse_protocol
from plateflow.validate.command_index import command_index

TEXT = """Small ELISA
1. Add 100 uL of sample to each well.
2. Incubate 30 min at room temperature.
3. Wash 3 times with 300 uL of wash buffer.
4. Add 100 uL of TMB substrate to each well. Incubate 15 minutes.
5. Add 50 uL of stop solution to each well.
6. Read the absorbance at 450 nm within 10 minutes.
"""


def _plan() -> CommandSequence:
    layout = PlateLayout(wells=[WellAssignment(well=f"{row}{c}", role=WellRole.SAMPLE)
                                for row in "AB" for c in range(1, 5)])
    sequence = compile_protocol(parse_protocol(TEXT), layout, load_platform("bioforge"))
    # a pause in the middle of the wash, as a refill by hand would stand there
    wash = next(i for i, c in enumerate(sequence.commands) if c.rule == "2.3 wash")
    commands = list(sequence.commands)
    commands.insert(wash + 3, Pause(step=commands[wash].step, message="refill"))
    return sequence.model_copy(update={"commands": commands})


def test_first_and_last_of_each_step_and_op_are_those_a_walk_finds():
    sequence = _plan()
    commands = sequence.commands
    index = command_index(sequence)
    keys = {(c.step, c.op) for c in commands}
    assert set(index.first) == set(index.last) == keys
    for step, op in keys:
        found = [i for i, c in enumerate(commands) if c.step == step and c.op == op]
        assert index.first_of(step, op) == found[0]
        assert index.last_of(step, op) == found[-1]
    assert index.first_of(99, "DISPENSE") is None
    assert index.last_of(99, "ANALYZER_START") is None
    # several ops: the earliest of them (the wash step holds the pause put in)
    wash = next(c.step for c in commands if c.op == "PAUSE")
    both = [i for i, c in enumerate(commands) if c.step == wash
            and c.op in ("DISPENSE", "PAUSE")]
    assert index.first_of(wash, "PAUSE", "DISPENSE") == both[0]


def test_between_lists_the_rare_ops_strictly_inside_a_span():
    sequence = _plan()
    commands = sequence.commands
    index = command_index(sequence)
    pauses = [i for i, c in enumerate(commands) if c.op == "PAUSE"]
    assert pauses, "the plan has the pause this test put in"
    assert index.between("PAUSE", -1, len(commands)) == pauses
    assert index.between("PAUSE", pauses[0], len(commands)) == pauses[1:]
    assert index.between("PAUSE", 0, pauses[0]) == []
    assert "ASPIRATE" not in index.rare and "DISPENSE" not in index.rare


def test_steps_and_rule_steps_are_those_of_the_commands():
    sequence = _plan()
    commands = sequence.commands
    index = command_index(sequence)
    assert index.steps() == {c.step for c in commands if c.step is not None}
    rules = {c.rule for c in commands}
    assert set(index.rule_steps) == rules
    for rule in rules:
        assert index.rule_steps[rule] == {c.step for c in commands if c.rule == rule}
