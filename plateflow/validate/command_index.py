"""Where each step's commands of each op stand in a plan, from one pass over its commands.

Several plan checks ask the same questions of the command list: the first DISPENSE of a
step, the last ANALYZER_START of a read, the PAUSEs between two commands, the steps that
produced any command, the steps a rule emitted for.  Each used to walk the whole list
for its answer (twice per timed read, twice per development, once per rule), which at
1536 wells is ~24,000 commands a walk.  :func:`command_index` walks it once; the
validator builds one per plan and hands it to each check (a check called alone builds
its own).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from plateflow.model.commands import CommandSequence

Key = tuple[int | None, str]
"""(step, op) of a command."""


@dataclass
class CommandIndex:
    """The answers of one pass over ``sequence.commands`` (indices are 0-based)."""

    first: dict[Key, int] = field(default_factory=dict)
    """(step, op) -> index of the first such command."""
    last: dict[Key, int] = field(default_factory=dict)
    """(step, op) -> index of the last such command."""
    rare: dict[str, list[int]] = field(default_factory=dict)
    """Op -> indices of its commands, in order, for every op but ASPIRATE and DISPENSE
    (PAUSE, ANALYZER_START ...: a handful each)."""
    rule_steps: dict[str, set[int | None]] = field(default_factory=dict)
    """Rule -> the steps of the commands it emitted."""

    def first_of(self, step: int | None, *ops: str) -> int | None:
        """Index of the first command of ``step`` whose op is one of ``ops``, or None."""
        found = [self.first[(step, op)] for op in ops if (step, op) in self.first]
        return min(found) if found else None

    def last_of(self, step: int | None, op: str) -> int | None:
        """Index of the last command of ``step`` with ``op``, or None."""
        return self.last.get((step, op))

    def between(self, op: str, start: int, stop: int) -> list[int]:
        """Indices of the ``op`` commands strictly between ``start`` and ``stop`` (a rare op;
        ASPIRATE and DISPENSE are not listed)."""
        return [i for i in self.rare.get(op, ()) if start < i < stop]

    def steps(self) -> set[int]:
        """The steps that produced at least one command."""
        return {step for step, _ in self.first if step is not None}


_TRANSFERS = frozenset({"ASPIRATE", "DISPENSE"})


def command_index(sequence: CommandSequence) -> CommandIndex:
    """The :class:`CommandIndex` of ``sequence`` (one pass)."""
    index = CommandIndex()
    first, last, rare, rule_steps = index.first, index.last, index.rare, index.rule_steps
    previous: tuple[int | None, str] | None = None  # (step, rule) of the command before
    for i, command in enumerate(sequence.commands):
        # The fields from the instance dict: a model's attribute access costs several
        # times as much, and this reads three of each of ~24,000 commands at 1536 wells.
        fields = command.__dict__
        step, op, rule = fields["step"], fields["op"], fields["rule"]
        key = (step, op)
        if key not in first:
            first[key] = i
        last[key] = i
        if op not in _TRANSFERS:
            rare.setdefault(op, []).append(i)
        if (step, rule) != previous:  # runs of one step and rule: recorded once a run
            previous = (step, rule)
            rule_steps.setdefault(rule, set()).add(step)
    return index
