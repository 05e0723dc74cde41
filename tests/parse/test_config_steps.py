"""A run configuration's step list (YAML block or flow style, or JSON) is read step by step:
each item's kind and parameters (liquid, volume in µL, wells, time, temperature, speed, read
settings) come from its keys; texts that are no such list are left as written."""

from __future__ import annotations

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.config_steps import config_steps_as_sentences


def _bench(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


BLOCK = """\
# caspase run, read by our own scheduler
plate: white_96
procedure:
  - pipette:
      liquid: Caspase-Glo reagent   # thaw first
      volume: 75
      wells: B2:G11
  - orbital_shake:
      seconds: 30
      speed: 500
  - hold:
      minutes: 45
      temperature: RT
  - measure:
      mode: luminescence
"""


def test_a_block_style_list_gives_each_step_its_keys() -> None:
    steps = _bench(BLOCK)
    assert [s["op"] for s in steps] == ["dispense", "shake", "incubate", "read"]
    assert steps[0]["reagent"].startswith("Caspase-Glo reagent")
    assert steps[0]["volume_ul"] == 75
    assert len(steps[0]["wells"]) == 60 and "B2" in steps[0]["wells"]
    assert (steps[1]["duration_s"], steps[1]["speed_rpm"]) == (30, 500)
    assert steps[2]["duration_s"] == 45 * 60 and 18 <= steps[2]["temperature_c"] <= 25
    assert steps[3]["mode"] == "luminescence"


FLOW = """\
run:
  name: ifn elisa tail
  sequence:
    - {op: wash, cycles: 4, vol_ul: 300, buffer: PBST}
    - {op: add, what: TMB substrate, ul: 100}
    - {op: incubate, time: 20min, temp_c: 25}
    - {op: add, what: 2 N H2SO4, ul: 50}
    - {op: read, wl: 450, ref: 620}
"""


def test_flow_style_items_with_an_op_key() -> None:
    steps = _bench(FLOW)
    assert [s["op"] for s in steps] == ["wash", "dispense", "incubate", "dispense", "read"]
    assert (steps[0]["repeats"], steps[0]["volume_ul"]) == (4, 300)
    assert (steps[1]["reagent"], steps[1]["volume_ul"]) == ("TMB substrate", 100)
    assert (steps[2]["duration_s"], steps[2]["temperature_c"]) == (1200, 25)
    assert steps[3]["volume_ul"] == 50
    assert (steps[4]["wavelength_nm"], steps[4]["reference_nm"]) == (450, 620)


JSON = """\
{"protocol": "resazurin viability",
 "steps": [
  {"action": "dispense", "reagent": "resazurin 0.15 mg/mL", "volume": 20, "wells": "A1:H12"},
  {"action": "incubate", "hours": 3, "temperature": 37},
  {"action": "read", "ex": 560, "em": 590}
 ]}
"""


def test_a_json_step_list_reads_the_same_way() -> None:
    steps = _bench(JSON)
    assert [s["op"] for s in steps] == ["dispense", "incubate", "read"]
    assert steps[0]["volume_ul"] == 20 and len(steps[0]["wells"]) == 96
    assert (steps[1]["duration_s"], steps[1]["temperature_c"]) == (3 * 3600, 37)
    assert steps[2]["mode"] == "fluorescence"
    assert (steps[2]["excitation_nm"], steps[2]["emission_nm"]) == (560, 590)


def test_the_rewrite_keeps_every_line_and_pads_to_the_item() -> None:
    for text in (BLOCK, FLOW, JSON):
        out = config_steps_as_sentences(text)
        assert out != text and out.count("\n") == text.count("\n")
    assert len(config_steps_as_sentences(BLOCK)) == len(BLOCK)  # every sentence fits


def test_a_time_without_a_unit_is_not_guessed() -> None:
    out = config_steps_as_sentences("steps:\n  - incubate: {time: 30, temp: 37}\n"
                                    "  - read: {wl: 405}\n")
    assert "Incubate at 37 °C." in out and "30" not in out.split("Incubate")[1].split(".")[0]


def test_prose_and_single_mappings_are_left_as_written() -> None:
    prose = ("Protocol:\n- Add: 100 µL of sample to each well.\n- Wash: 3 times.\n"
             "Incubate 1 h.\n")
    assert config_steps_as_sentences(prose) == prose
    single = "settings:\n  - read: {wl: 450}\n  - operator: JB\n"
    assert config_steps_as_sentences(single) == single
    notes = "prep:\n  - assay buffer: 50 mM Tris\n  - substrate: 10 mM in DMSO\n"
    assert config_steps_as_sentences(notes) == notes


def test_action_blocks_stay_with_the_key_value_reader() -> None:
    blocks = ("steps:\n  - action: wash\n    cycles: 3\n  - action: read\n"
              "    wavelength: 405 nm\n")
    assert config_steps_as_sentences(blocks) == blocks
    assert [s["op"] for s in _bench(blocks)] == ["wash", "read"]


NOTED = """\
steps:
  - dispense: {what: detection antibody, vol: 50, wells: A1:H12}
  - hold: {minutes: 10, temp: 37, note: lets the antibody bind and warms the plate}
  - wash: {cycles: 3, vol: 300}
  - read: {wl: 450}
"""


def test_a_note_is_a_remark_of_its_step_not_a_step() -> None:
    steps = _bench(NOTED)
    assert [s["op"] for s in steps] == ["dispense", "incubate", "wash", "read"]
    assert (steps[1]["duration_s"], steps[1]["temperature_c"]) == (600, 37)
