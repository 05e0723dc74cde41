"""Dumps stay as they were: fields added later are left out at their defaults, and the
command unions serialize each member with its own class (plateflow.model.compat).

A stored plan's digest is the SHA-256 of its JSON, so the JSON of a plan must not change
when the way it is produced does (issue 15's speed work): these pin it.
"""

from __future__ import annotations

import json

from plateflow.compile import compile_protocol
from plateflow.loop.record import AttemptRecord
from plateflow.model.commands import (
    COMMAND_ADAPTER,
    AnalyzerStart,
    Aspirate,
    CommandSequence,
    Dispense,
    PlateWells,
    ReservoirPosition,
    SolutionWaste,
)
from plateflow.model.protocol import ReadStep


def _keys(text: str | bytes) -> list[str]:
    return list(json.loads(text))


def test_new_sequence_fields_dumped_only_when_set() -> None:
    plain = CommandSequence(platform="bioforge")
    for dump in (plain.model_dump(), plain.model_dump(mode="json"),
                 json.loads(plain.model_dump_json())):
        assert "over_cells" not in dump and "spare_labware" not in dump
    seeded = CommandSequence(platform="bioforge", over_cells=["A1"], spare_labware=["t@2"])
    keys = _keys(seeded.model_dump_json())
    # In declaration order, where they were before the change.
    assert keys.index("over_cells") == keys.index("late_loads") + 1
    assert keys.index("spare_labware") == keys.index("over_cells") + 1
    assert seeded.model_dump()["over_cells"] == ["A1"]


def test_new_fields_left_out_inside_other_models_too() -> None:
    """A plan inside an attempt record (what the run store keeps) dumps the same way."""
    attempt = AttemptRecord(number=1, sequence=CommandSequence(platform="bioforge"))
    sequence = json.loads(attempt.model_dump_json())["sequence"]
    assert "over_cells" not in sequence and "spare_labware" not in sequence


def test_single_reads_dump_without_kinetic_fields() -> None:
    single = AnalyzerStart(wavelength_nm=450)
    assert not {"reads", "interval_s", "temperature_c"} & set(_keys(single.model_dump_json()))
    kinetic = AnalyzerStart(wavelength_nm=450, reads=3, interval_s=60, temperature_c=37)
    dump = json.loads(kinetic.model_dump_json())
    assert (dump["reads"], dump["interval_s"], dump["temperature_c"]) == (3, 60.0, 37.0)
    step = ReadStep(wavelength_nm=450)
    assert not {"count", "interval_s", "temperature_c"} & set(step.model_dump())
    assert ReadStep(wavelength_nm=450, count=2).model_dump()["count"] == 2


def test_a_command_list_is_its_commands_own_json() -> None:
    commands = [Aspirate(source=ReservoirPosition(position=2), volume_ul=50, liquid="Wash"),
                Dispense(dest=PlateWells(wells=["A1", "B1", "C1", "D1"]), volume_ul=50),
                Dispense(dest=SolutionWaste(), volume_ul=5, above=True),
                AnalyzerStart(wavelength_nm=450, reads=2, interval_s=30)]
    joined = b"[" + b",".join(c.model_dump_json().encode() for c in commands) + b"]"
    assert COMMAND_ADAPTER.dump_json(commands) == joined
    assert COMMAND_ADAPTER.validate_json(joined) == commands


def test_fig5_plan_digest_and_json_pinned(fig5_protocol, fig5_layout, bioforge) -> None:
    """The values before issue 15's serializer changes (fca5e37): the same bytes."""
    import hashlib

    sequence = compile_protocol(fig5_protocol, fig5_layout, bioforge)
    assert sequence.digest() == "c2c6c5c459d0"
    indented = sequence.model_dump_json(indent=2).encode()
    assert hashlib.sha256(indented).hexdigest()[:16] == "866cd7bd969f4c01"
    assert hashlib.sha256(fig5_protocol.model_dump_json().encode()).hexdigest()[:16] == \
        "466004348a2ebbd9"
