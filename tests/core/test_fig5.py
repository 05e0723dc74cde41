"""The paper's Fig. 5 worked example compiles to its block structure and simulates cleanly."""

from __future__ import annotations

from itertools import groupby

from plateflow.compile import compile_protocol, rule_table
from plateflow.simulate import simulate


def _steps(sequence):
    """Commands per step, in order."""
    return {step: list(cmds) for step, cmds in groupby(sequence.commands, key=lambda c: c.step)}


def _blocks(commands):
    """Split a liquid step into head blocks: each starts at a SELECT_*, ends at EJECT."""
    blocks, current = [], []
    for command in commands:
        current.append(command)
        if command.op == "EJECT":
            blocks.append(current)
            current = []
    assert not current, "a block does not end with EJECT"
    return blocks


def test_fig5_example_has_the_five_steps_of_the_figure(fig5_protocol, fig5_layout):
    assert [s.op for s in fig5_protocol.instrument] == [
        "remove", "wash", "dispense", "incubate", "read"]
    assert len(fig5_layout.used_wells()) == 11


def test_liquid_steps_are_a_4_channel_block_then_a_1_channel_block(
        fig5_protocol, fig5_layout, bioforge):
    sequence = compile_protocol(fig5_protocol, fig5_layout, bioforge, wash_policy="seed")
    steps = _steps(sequence)
    group_row = [["A1", "A2", "A3", "A4"], ["A5", "A6", "A7", "A8"]]
    singles = [["B1"], ["C1"], ["D1"]]
    for index, source in ((0, None), (1, 1), (2, 2)):
        four, one = _blocks(steps[index])
        assert [c.op for c in four[:2]] == ["SELECT_4_CHANNEL", "INSTALL"]
        assert [c.op for c in one[:2]] == ["SELECT_1_CHANNEL", "INSTALL"]
        for block, groups in ((four, group_row), (one, singles)):
            plate_dispenses = [c.dest.wells for c in block
                               if c.op == "DISPENSE" and c.dest.kind == "plate"]
            plate_aspirates = [c.source.wells for c in block
                               if c.op == "ASPIRATE" and c.source.kind == "plate"]
            touched = plate_dispenses or plate_aspirates
            assert [list(g) for g, _ in groupby(touched)] == groups
            if source is not None:
                reservoirs = {c.source.position for c in block
                              if c.op == "ASPIRATE" and c.source.kind == "reservoir"}
                assert reservoirs == {source}


def test_wash_is_four_fill_and_empty_cycles_per_group(fig5_protocol, fig5_layout, bioforge):
    sequence = compile_protocol(fig5_protocol, fig5_layout, bioforge, wash_policy="seed")
    four, one = _blocks(_steps(sequence)[1])
    body = four[2:-1]  # between INSTALL and EJECT
    cycle = [("ASPIRATE", "reservoir"), ("DISPENSE", "plate"), ("ASPIRATE", "plate"),
             ("DISPENSE", "waste")]
    kinds = [(c.op, (c.source if c.op == "ASPIRATE" else c.dest).kind) for c in body]
    assert kinds == cycle * 8  # 4 cycles x 2 groups
    assert all(c.volume_ul == 300 for c in body)
    assert len([c for c in one if c.op == "ASPIRATE" and c.source.kind == "reservoir"]) == 12


def test_remove_takes_what_the_wells_hold_to_waste(fig5_protocol, fig5_layout, bioforge):
    sequence = compile_protocol(fig5_protocol, fig5_layout, bioforge, wash_policy="seed")
    remove = _steps(sequence)[0]
    assert all(c.rule in {"1.1 well grouping", "3.1 tip install", "2.2 remove",
                          "3.2 tip eject"} for c in remove)
    pairs = [(c.op, c.volume_ul) for c in remove if c.op in {"ASPIRATE", "DISPENSE"}]
    assert pairs == [("ASPIRATE", 100.0), ("DISPENSE", 100.0)] * 5
    assert {c.dest.kind for c in remove if c.op == "DISPENSE"} == {"waste"}
    # The previous solution was put there by hand; the sequence says so.
    assert sequence.preloaded == {w: 100.0 for w in fig5_layout.used_wells()}


def test_incubate_goes_to_the_heating_plate_at_20_for_7200_s(
        fig5_protocol, fig5_layout, bioforge):
    incubate = _steps(compile_protocol(fig5_protocol, fig5_layout, bioforge, wash_policy="seed"))[3]
    ops = [c.op for c in incubate]
    assert ops[:4] == ["TRANS", "TEMPPLATE_ON", "WAIT", "TRANS"]
    there, on, wait, back = incubate[:4]
    assert (there.source.slot, there.dest.slot) == ("sample_plate", "heating_plate")
    assert (back.source.slot, back.dest.slot) == ("heating_plate", "sample_plate")
    assert on.temperature_c == 20 and wait.seconds == 7200
    assert there.module == "liquid_handler"


def test_read_path_goes_through_the_three_handlers(fig5_protocol, fig5_layout, bioforge):
    read = _steps(compile_protocol(fig5_protocol, fig5_layout, bioforge, wash_policy="seed"))[4]
    trace = [(c.op, c.module) for c in read]
    assert trace == [
        ("CAP_CLOSE", "liquid_handler"),
        ("GET", "plate_transporter"), ("PUT", "plate_transporter"),
        ("CAP_OPEN", "plate_loader"),
        ("ANALYZER_OPEN", "reader"),
        ("TRANS", "plate_loader"),
        ("ANALYZER_START", "reader"),
        ("TRANS", "plate_loader"),
        ("ANALYZER_CLOSE", "reader"),
        ("CAP_CLOSE", "plate_loader"),
        ("GET", "plate_transporter"), ("PUT", "plate_transporter"),
    ]
    start = next(c for c in read if c.op == "ANALYZER_START")
    assert start.wavelength_nm == 450 and start.mode == "absorbance"
    assert read[1].source.deck == "main" and read[2].dest.deck == "analyzer"
    assert read[5].dest.slot == "plate_reader"


def test_fig5_simulates_cleanly_with_the_expected_bill_of_materials(
        fig5_protocol, fig5_layout, bioforge):
    sequence = compile_protocol(fig5_protocol, fig5_layout, bioforge, wash_policy="seed")
    result = simulate(sequence, bioforge)
    assert result.ok, result.rejection
    loads = {r.position: r for r in result.bill_of_materials.reservoirs}
    assert loads[1].drawn_ul == 11 * 4 * 300  # wash: 11 wells x 4 cycles x 300 µL
    assert loads[2].drawn_ul == 11 * 100
    assert loads[2].load_ul == 11 * 100 + bioforge.reservoir.dead_volume_ul
    assert result.bill_of_materials.tips == {"300 µL tip": 3 * (4 + 1)}
    assert {w.final_volume_ul for w in result.wells.values()} == {100.0}
    assert result.plate_location == "main/sample_plate"
    assert result.estimated_time_s > 7200


def test_rule_table_matches_the_figure(fig5_protocol, fig5_layout, bioforge):
    sequence = compile_protocol(fig5_protocol, fig5_layout, bioforge, wash_policy="seed")
    rows = rule_table(fig5_protocol, sequence)
    assert [r.op for r in rows] == ["remove", "wash", "dispense", "incubate", "read"]
    assert "2.2 remove" in rows[0].rules and "3.1 tip install" in rows[0].rules
    assert "repeat=4" in rows[1].parameters and "reservoir=1" in rows[1].parameters
    assert "reservoir=2" in rows[2].parameters
    assert {"5.1 incubate", "5.3 temperature"} <= set(rows[3].rules)
    assert "temp=20 °C" in rows[3].parameters and "time=7200s" in rows[3].parameters
    assert {"4.2 deck transfer", "4.3 analyzer move", "5.4 read"} <= set(rows[4].rules)
    assert sum(r.commands for r in rows) == len(sequence.commands)
