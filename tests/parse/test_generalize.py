"""General rules for unseen real-world text: extraction damage, layout, verbs and notes.

Every protocol text here was written for these tests (never third-party text); each
test pins one general rule that real protocols needed (see the parser modules).
"""

from __future__ import annotations

import subprocess
import sys

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.clean import clean_inline, vocabulary
from plateflow.parse.segment import segment


def steps(text: str):
    return parse_protocol(text).instrument


def ops(text: str) -> list[str]:
    return [s.op for s in steps(text)]


# --- extraction damage ---------------------------------------------------------------------

def test_rst_math_units_become_plain_units():
    assert clean_inline("Add 10 :math:`\\mu`\\ L of dye to each well.") == \
        "Add 10 µL of dye to each well."
    assert clean_inline("Incubate 2 h at 37 :math:`^{\\circ}`\\ C.") == "Incubate 2 h at 37 °C."


def test_mangled_or_lost_micro_sign_is_read_as_microlitres():
    assert clean_inline("Add 50 ^L of buffer") == "Add 50 µL of buffer"
    assert clean_inline("Add 50 |L of buffer") == "Add 50 µL of buffer"
    assert clean_inline("load 120  l into the wells") == "load 120 µl into the wells"
    # one space before "l" stays as written (could be litres in a recipe)
    assert clean_inline("make 2 l of buffer") == "make 2 l of buffer"


def test_single_underscore_emphasis_is_removed_but_identifiers_stay():
    assert clean_inline("Add _8  l_ of each lysate") == "Add 8 µl of each lysate"
    assert clean_inline("file my_plate_map.csv") == "file my_plate_map.csv"


def test_camel_case_names_used_twice_are_kept_glue_is_split():
    text = "Add GlowMix to the wells. GlowMix is light sensitive. Mix the bufferAnd salt."
    vocab = vocabulary(text)
    assert clean_inline("Pipette GlowMix to each well", vocab) == "Pipette GlowMix to each well"
    assert clean_inline("the bufferAnd salt", vocab) == "the buffer And salt"


def test_protocol_with_extraction_damage_parses():
    text = ("Dye assay\n\n1. Add 40 ^L of dye to each well.\n"
            "2. Incubate 15 min at 37 :math:`^{\\circ}`\\ C.\n3. Read at 490 nm.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "incubate", "read"]
    assert found[0].volume_ul == 40 and found[1].temperature_c == 37


# --- layout ---------------------------------------------------------------------------------

def test_bold_line_alone_is_a_heading_not_a_step():
    text = ("Viability\n\n**Add dye**\n\nThis part adds the dye.\n\n"
            "1. Add 20 µL of dye to each well.\n2. Read at 570 nm.\n")
    result = segment(text)
    assert "Add dye" in [h for _, h in result.headings]
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "read"]
    assert found[0].volume_ul == 20


def test_pdf_wrapped_lines_join_into_one_sentence():
    text = ("Kit test\n\n1. Add 50 µL of conjugate to all wells.\n"
            "2. Seal the wells with foil and leave them at room temperature\n"
            "(20 to 24 °C) for 90 minutes on an orbital shaker.\n"
            "3. Empty the strips and rinse the wells three times with roughly 250 µL Rinse\n"
            "Buffer per well after every incubation in this kit.\n")
    found = steps(text)
    incubations = [s for s in found if isinstance(s, IncubateStep)]
    assert len(incubations) == 1 and incubations[0].duration_s == 5400
    wash = next(s for s in found if isinstance(s, WashStep))
    assert "rinse buffer" in wash.reagent.lower() and wash.repeats == 3


def test_a_parenthetical_aside_over_several_items_is_no_step():
    text = ("Growth assay\n\n1. Seed cells in a 96-well plate, 100 µL per well. "
            "Incubate 24 h at 37 °C.\n\n"
            "   (For the drug arm,\n   - add 50 µL of drug medium to each well\n"
            "   - incubate 48 h instead.)\n\n"
            "2. Add 10 µL of dye to each well and read at 450 nm.\n")
    found = steps(text)
    volumes = [s.volume_ul for s in found if isinstance(s, DispenseStep)]
    assert volumes == [100, 10]
    assert not any(isinstance(s, IncubateStep) and s.duration_s == 172800 for s in found)


# --- verbs ----------------------------------------------------------------------------------

def test_robot_software_instructions_are_not_steps():
    text = ("Robot assay\n\n1. Add 50 µL of buffer to each well.\n2. Read at 450 nm.\n\n"
            "Process\n1. Upload the run file to the robot software.\n"
            "2. Calibrate the deck, pipette, and tip boxes with the software.\n"
            "3. Restock the 200 µL tips between plates.\n")
    assert ops(text) == ["dispense", "read"]


def test_passive_inside_a_when_clause_is_a_condition_not_a_step():
    text = ("Sandwich principle\n\nA sandwich forms when the labelled antibody is pipetted into "
            "the wells.\n\n1. Add 100 µL of sample to each well.\n2. Read at 450 nm.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "read"]
    assert found[0].volume_ul == 100


def test_work_done_the_day_before_is_not_repeated():
    text = ("ATP read\n\nThe cells were seeded in 80 µL medium per well the day before.\n"
            "1. Add 80 µL of glow reagent to each well.\n2. Read luminescence.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "read"]
    assert "glow" in found[0].reagent.lower()


def test_seeding_cells_into_the_plate_is_a_dispense():
    found = steps("Cells\n\n1. Seed cells into a 96-well plate at 100 µL per well.\n"
                  "2. Incubate 24 h at 37 °C.\n3. Read at 570 nm.\n")
    assert isinstance(found[0], DispenseStep) and found[0].volume_ul == 100
    assert isinstance(found[-1], ReadStep)


def test_parsers_get_parser_finds_model_specs_without_importing_agents_first():
    code = ("from plateflow.parsers import get_parser\nfrom plateflow.errors import InputError\n"
            "try:\n    get_parser('openai:some-model')\nexcept InputError as e:\n"
            "    print('UNKNOWN', e)\nexcept Exception as e:\n"
            "    print('KNOWN', type(e).__name__)\nelse:\n    print('KNOWN')\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=60, env={"PATH": "/usr/bin:/bin", "HOME": "/tmp/pf-none"})
    assert out.stdout.startswith("KNOWN"), out.stdout + out.stderr


def test_a_sentence_describing_a_step_is_no_step():
    text = ("Dye step\n\n1. Add 30 µL of dye to each well.\n"
            "This is where the stain goes onto the cells.\n2. Read at 600 nm.\n")
    assert ops(text) == ["dispense", "read"]


# --- reagent names and reservoirs ---------------------------------------------------------

def test_clause_leftovers_are_no_reagent_names():
    from plateflow.parse.reagents import is_reagent_phrase

    for junk in ["well.", "before.", "but 5 cycles", "repeating process", "even", "the"]:
        assert not is_reagent_phrase(junk), junk
    for name in ["TMB", "wash buffer", "QC1", "PBS-T", "biotin conjugate"]:
        assert is_reagent_phrase(name), name


def test_terse_wash_leftovers_do_not_become_wash_liquids():
    text = ("Wash test\n\n1. Add 100 µL of sample to each well.\n2. Wash the plate.\n"
            "3. Wash microwell strips 4 times.\n4. Wash x3 PBST.\n")
    washes = [s for s in steps(text) if isinstance(s, WashStep)]
    assert [w.reagent for w in washes][-1] == "PBST"
    protocol = parse_protocol(text)
    names = {r.reagent for r in protocol.reservoirs}
    assert not any(n.rstrip(".").lower() in {"plate", "microwell", "strips"} for n in names)


def test_to_all_wells_including_the_blanks_is_one_reservoir_liquid():
    found = steps("HRP\n\n1. Add 100 µL of sample to the sample wells.\n"
                  "2. Dispense 90 µL of avidin-peroxidase into all wells, including the blank "
                  "wells.\n")
    hrp = found[-1]
    assert not hrp.from_layout and hrp.reagent == "avidin-peroxidase"


def test_labware_sizes_are_not_dispense_volumes():
    text = ("Robot readme\n\nLabware\n* Tip racks 200 µL\n* Flat 96 well plates 350 µL\n\n"
            "Steps\n1. Add 40 µL of lysis reagent to each well.\n"
            "2. Swap in fresh 200 µL tips when the rack is empty.\n3. Read luminescence.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "read"]
    assert found[0].volume_ul == 40


# --- sections ------------------------------------------------------------------------------

def test_a_numbered_procedure_under_a_materials_heading_is_read():
    text = ("Lab ELISA\n\nBuffers you need\n\n  • Rinse buffer: TBS with 0.1% Tween\n"
            "  • Acid stop: 0.5 M H2SO4\n\n  1. Add 50 µl of coating antigen to each well\n"
            "  2. Leave the plate overnight at 4°C\n  3. Wash 4 times with 300 µl rinse buffer\n")
    assert ops(text) == ["dispense", "incubate", "wash"]


def test_consumables_and_advice_sections_hold_no_steps():
    text = ("Assay\n\nKit contents and consumables\nMultichannel pipette 30-300ul\n"
            "Substrate Bottle Reader\n\nBefore you start\n"
            "  • Rinse every plate carefully for good data\n\n"
            "Procedure\n1. Add 100 µl of sample to each well.\n2. Read at 450 nm.\n")
    assert ops(text) == ["dispense", "read"]


def test_cell_counting_plate_is_not_the_assay_plate():
    text = ("Viability\n\nCell counting\n1. Put 10 µL of stained cells into a well of a "
            "counting plate.\n2. Count the cells.\n\nAssay\n"
            "1. Seed 100 µL of cells into each well.\n2. Read at 570 nm.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "read"]
    assert found[0].volume_ul == 100


# --- colloquial and instrument wording ----------------------------------------------------

def test_use_a_tool_to_do_a_step_is_that_step():
    found = steps("Plate\n\n1. Use a multichannel pipette to add 150 µL of medium to each well.\n")
    assert isinstance(found[0], DispenseStep) and found[0].volume_ul == 150


def test_colloquial_i_use_reagent_volume_a_well():
    found = steps("My notes\n\nCoated plate was washed.\nI use pNPP, 100 µl a well, "
                  "then read at 405 nm.\n")
    dispense = next(s for s in found if isinstance(s, DispenseStep))
    assert "pnpp" in dispense.reagent.lower() and dispense.volume_ul == 100
    assert isinstance(found[-1], ReadStep) and found[-1].wavelength_nm == 405


def test_a_remark_about_what_i_used_is_no_step():
    text = ("Notes\n\n1. Add 3 µl of each lysate to the wells.\n"
            "* Here I take 3 µl of lysate because the reader is very sensitive.\n")
    assert ops(text) == ["dispense"]


def test_reader_set_up_wording_is_a_read():
    assert ops("A\n\n1. Add 50 µl of substrate into each well.\n"
               "2. Use the 520 nm filter of the reader.\n") == ["dispense", "read"]
    assert ops("A\n\n1. Add 50 µl of dye into each well.\n"
               "2. Run the plate in the fluorometer.\n") == ["dispense", "read"]


def test_filling_a_pipette_or_loading_the_plate_moves_no_liquid():
    text = ("Plate fill\n\n1. Pour the diluted dye into a clean reservoir.\n"
            "2. Fill the repeating pipette, then add 120 µL to each well.\n"
            "3. Then load the plate.\n")
    found = steps(text)
    assert len(found) == 1
    assert found[0].volume_ul == 120 and "diluted dye" in found[0].reagent.lower()


# --- numbered web protocols -----------------------------------------------------------------

def test_item_title_then_detail_is_one_step():
    text = ("Indirect\n\n1. Add 100 µl of antigen to each well.\n"
            "2. Rinse the wells. 200 µl TBS-T/well, rinse 5 times (30 seconds each).\n"
            "3. Apply the first antibody. Apply 80 µl of diluted serum per well.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "wash", "dispense"]
    wash = found[1]
    assert wash.repeats == 5 and wash.volume_ul == 200 and wash.reagent == "TBS-T"
    assert "serum" in found[2].reagent and found[2].volume_ul == 80


def test_generic_bold_subheading_keeps_its_part():
    text = ("Cells\n\n**Cell counting**\n\nWe count first.\n\n**Procedure**\n\n"
            "#. Dispense 10 µL of dye into a well of a spare plate.\n\n"
            "**Seeding**\n\n**Procedure**\n\n#. Dispense 100 µL of cells into each well.\n")
    result = segment(text)
    assert any(h.endswith("Cell counting: Procedure") for _, h in result.headings)
    found = steps(text)
    assert len(found) == 1 and found[0].volume_ul == 100


def test_quantities_beside_a_preparation_are_no_dispense():
    text = ("Drug\n\n1. Add 50 µL of medium to each well.\n"
            "2. For six wells, we make 700 µL, a 100 µL surplus.\n")
    assert ops(text) == ["dispense"]


def test_a_pickup_serves_the_next_sentence_of_the_item():
    text = ("Seeding\n\n1. Add 20 µL of buffer to each well.\n"
            "2. Aspirate 90 µL of bacterial suspension from the culture trough. "
            "Seed it into the plate.\n")
    found = steps(text)
    seed = found[-1]
    assert seed.volume_ul == 90 and "bacterial suspension" in seed.reagent


# --- in-plate serial dilution -------------------------------------------------------------

def test_serial_dilution_in_the_plate_lists_its_chain_of_wells():
    from plateflow.model.protocol import TransferStep

    text = ("Curve on the plate\n\n1. Add 100 µL of buffer to the standard wells.\n"
            "2. Put 200 µL of the highest calibrator into wells C1 and D1.\n"
            "3. Mix wells C1 and D1 by pipetting up and down, then transfer 100 µL into "
            "wells C2 and D2.\n4. Repeat this 3 times.\n"
            "5. Discard 100 µL from the final wells (C5 and D5).\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "dispense", "transfer", "remove"]
    transfer, discard = found[-2], found[-1]
    # the surplus of the last wells goes to waste from those wells only
    assert discard.target == ["C5", "D5"] and discard.volume_ul == 100
    assert isinstance(transfer, TransferStep) and transfer.volume_ul == 100
    assert transfer.sources == ["C1", "D1", "C2", "D2", "C3", "D3", "C4", "D4"]
    assert transfer.targets == ["C2", "D2", "C3", "D3", "C4", "D4", "C5", "D5"]
    assert "calibrator" in transfer.reagent


def test_serial_dilution_along_columns_continues_to_the_named_column():
    from plateflow.parse.steps import line_wells

    assert line_wells("column 1")[:2] == ["A1", "B1"] and len(line_wells("column 1")) == 8
    assert line_wells("row B") == [f"B{c}" for c in range(1, 13)]
    text = ("Dilution\n\n1. Add 100 µL of buffer to columns 2-6.\n"
            "2. Add 200 µL of antibody to column 1.\n"
            "3. Transfer 100 µL from column 1 to column 2 and mix.\n"
            "4. Continue to column 6.\n")
    transfer = steps(text)[-1]
    assert transfer.op == "transfer"
    assert transfer.sources[:8] == line_wells("column 1")
    assert transfer.targets[-8:] == line_wells("column 6")
    assert len(transfer.sources) == len(transfer.targets) == 40


def test_a_wash_soak_is_part_of_the_wash():
    text = ("W\n\n1. Add 100 µL of sample to each well.\n"
            "2. Wash the strips twice with 400 µL wash buffer per well.\n"
            "Let the wash solution soak the wells for 20 s before each aspiration.\n")
    assert ops(text) == ["dispense", "wash"]


# --- preparation in disguise, robot READMEs, repeats ---------------------------------------

def test_adding_into_a_liquid_or_at_a_ratio_is_preparation():
    text = ("Glow\n\n1. Add 15 µl of each lysate into wells.\n"
            "2. Add the luciferin stock to the assay buffer at 1:50 v/v. "
            "Add 40 µl of the mixture into each well.\n")
    found = steps(text)
    assert [s.volume_ul for s in found] == [15, 40]


def test_a_labware_name_with_wells_is_no_plate():
    text = ("Robot\n\nBoth buffers are filled into a 12 well reservoir on deck slot 4.\n\n"
            "Steps\n1. Add 30 µL of lysis reagent to each well.\n")
    assert ops(text) == ["dispense"]


def test_plate_into_an_automated_washer_is_a_wash():
    text = ("Robot\n\n1. Dispense 100 uL conjugate to all wells.\n"
            "2. Place the plate in the plate washer and bring it back afterwards.\n"
            "3. Dispense 50 uL substrate to all wells.\n")
    assert ops(text) == ["dispense", "wash", "dispense"]


def test_liquids_incubated_or_mixed_together_are_a_premix():
    text = ("Competitive\n\n1. Add 100 µL of coating antibody to each well.\n"
            "2. Incubate the standards and samples with the labelled hapten first. "
            "Mix them at a 1:1 ratio with the tracer. "
            "Transfer 50 µL per well of each mixture to the coated plate.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "dispense"]


def test_examples_and_advice_are_no_steps():
    text = ("DNA\n\n1. Add 40 uL of buffer to each well.\n"
            "For instance, put 10 uL of marker into the first standard well.\n"
            "It is best to pipette the lysate soon after the buffer goes in.\n")
    assert ops(text) == ["dispense"]


def test_second_object_without_its_verb_is_a_second_dispense():
    text = ("DNA\n\n1. Pipette 2 uL of lysate to every sample well and the required "
            "volume of each calibrator to the standard wells.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "dispense"]
    assert found[0].volume_ul == 2 and "calibrator" in found[1].reagent


def test_read_mode_follows_the_assay_the_text_is_about():
    text = ("DNA quantitation\n\nThe dye is a fluorescent stain that binds DNA; fluorescence "
            "rises with the amount of DNA.\n\n" + "Notes on the kit.\n" * 20 +
            "\nSteps\n1. Add 50 uL of dye to each well.\n2. Put the plate in the reader.\n")
    assert steps(text)[-1].mode == "fluorescence"
    found = steps("Reporter\n\nAim: compare the luciferase output of two constructs.\n\n"
                  "1. Add 50 µl of substrate into each well.\n2. Read the plate.\n")
    assert found[-1].mode == "luminescence"


def test_rinse_and_flick_n_times_is_one_wash():
    found = steps("Kit\n\n1. Add 100 µL of conjugate to each well.\n"
                  "2. Rinse and decant the strips 4 times with tap water.\n")
    wash = found[-1]
    assert isinstance(wash, WashStep) and wash.repeats == 4 and "water" in wash.reagent


def test_buffer_added_and_removed_in_one_sentence_is_a_wash():
    found = steps("Cells\n\n1. Add 20 µL of medium to each well.\n"
                  "2. Add saline from the trough to the wells (40 µL per well), then aspirate "
                  "the supernatant.\n")
    wash = found[-1]
    assert isinstance(wash, WashStep) and wash.volume_ul == 40 and wash.reagent == "saline"


def test_a_per_sample_volume_stated_in_the_description_fills_a_missing_volume():
    text = ("Reporter\n\nFor one plate, prepare 12 mL detection mix (100 µL per well).\n\n"
            "Steps\n1. Add 30 µL of lysis buffer to each well.\n"
            "2. Add the detection mix to each well.\n")
    found = steps(text)
    assert found[-1].volume_ul == 100
    assert any("taken from line" in w for w in found[-1].warnings)


def test_a_step_title_repeated_as_its_body_is_one_step():
    text = ("Plate\n\nTip the medium into the trough, charge the multichannel and put 120 µL "
            "medium in each well.\nCharge the multichannel and put 120 µL medium in each well.\n"
            "Drain the trough.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense"]


def test_repeat_for_another_liquid_repeats_the_dispense():
    text = ("Phage\n\nPour vial #5 (negative control medium) into the boat.\n"
            "Add 60 µL to each well of row A.\nRepeat these steps with dilution vial #4 and "
            "fill the matching well lines.\n")
    found = steps(text)
    assert [(s.op, s.volume_ul) for s in found] == [("dispense", 60), ("dispense", 60)]
    assert not found[0].from_layout  # "control medium" is a medium, not a control sample
    assert "tube" not in found[0].reagent and "#" not in found[0].reagent


# --- notes, conditionals, lists, names ----------------------------------------------------

def test_a_note_that_orders_a_wait_before_an_addition():
    text = ("Color\n\n1. Add 50 µL of chromogen to each well.\n"
            "2. Add 50 µL of stop solution and read at 450 nm.\n"
            "Note: incubate 10 minutes at 37 °C before adding the stop solution.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "incubate", "dispense", "read"]
    assert found[1].duration_s == 600 and found[1].temperature_c == 37
    written_after = ("Color\n\n1. Add 50 µL of chromogen to each well.\n"
                     "2. Add 50 µL of stop solution and read at 450 nm.\n"
                     "3. Remark for step 1: incubate the plate 10 minutes BEFORE adding the "
                     "stop solution of step 2.\n")
    assert ops(written_after) == ["dispense", "incubate", "dispense", "read"]


def test_a_reference_wavelength_in_an_if_sentence_joins_the_read():
    text = ("Read\n\n1. Add 100 µL of substrate to each well.\n2. Read at 450 nm.\n"
            "If your reader has a second filter, use 630 nm as the reference wavelength.\n")
    read = steps(text)[-1]
    assert read.wavelength_nm == 450 and read.reference_nm == [630]
    assert any("conditional" in w for w in read.warnings)


def test_a_reagent_list_after_a_colon_is_one_dispense_per_liquid():
    text = ("Load\n\n1. Load 10 µL per well: water in the blank wells, standards in the "
            "standard wells and samples in the sample wells.\n")
    found = steps(text)
    assert [(s.op, s.volume_ul) for s in found] == [("dispense", 10)] * 3
    assert [s.target for s in found] == ["blanks", "standards", "samples"]


def test_one_liquid_named_two_ways_is_one_reservoir():
    from plateflow.parse.reagents import reagent_key

    assert reagent_key("1X Wash Buffer") == reagent_key("diluted wash buffers")
    assert reagent_key("Detection Antibodies") == reagent_key("detection antibody")
    assert reagent_key("PBS") == "pbs" and reagent_key("TBS") == "tbs"
    text = ("Two names\n\n1. Add 50 µL of Detection Antibody to each well.\n"
            "2. Wash 3 times with 1X Wash Buffer.\n3. Add 50 µL of detection antibodies "
            "to each well.\n4. Wash 3 times with diluted wash buffer.\n")
    protocol = parse_protocol(text)
    assert len(protocol.reservoirs) == 2


def test_liquid_handling_verbs_take_buffer_objects():
    found = steps("Buf\n\n1. Add buffer to each well, 100 µL.\n2. Remove media.\n"
                  "3. Aspirate solution from the wells.\n")
    assert [s.op for s in found] == ["dispense", "remove"]  # consecutive emptyings are one


def test_colloquial_purpose_phrase_and_it_takes():
    text = ("Mail\n\nI put 100 µl of standards and the diluted sera into the wells.\n"
            "For the colour I use pNPP, 100 µl a well. It takes 15 to 45 minutes at room "
            "temperature, so I keep an eye on it.\nThen read at 405 nm.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "dispense", "incubate", "read"]
    assert "diluted sera" in found[0].reagent
    assert found[2].duration_s.min == 900 and found[2].duration_s.max == 2700


# --- web protocol pages and methods prose -------------------------------------------------

def test_gerund_step_names_of_the_plate_are_steps():
    text = ("Direct\n\nProcedure:\n\n"
            "  1. Coating the plate with viral lysate. Incubate at 4°C overnight.\n"
            "  1. Washing of the wells 4 times with TBS-Tween.\n"
            "  1. Incubation with HRP-labelled, protein-A purified rabbit IgG for 2 hours, "
            "followed by washing 5 times with TBS.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "incubate", "wash", "dispense", "incubate",
                                     "wash"]
    assert found[2].repeats == 4 and found[-1].repeats == 5
    assert found[3].reagent == "HRP-labelled, protein-A purified rabbit IgG"


def test_principle_paragraph_and_step_overview_are_no_steps():
    text = ("Direct ELISA\n\nIn this format the antigen is bound to the plastic. A labelled "
            "antibody is added to the wells and unbound material is washed away.\n\n"
            "The method consists of these steps:\n\n"
            "  • Binding of the antigen to the plastic.\n  • Washing away unbound antibody.\n\n"
            "Procedure\n\n1. Add 100 µl of antigen to each well.\n2. Wash 3 times with PBS.\n")
    assert ops(text) == ["dispense", "wash"]


def test_a_nominal_line_above_bullets_is_a_title():
    text = ("Antigen plates\n\nCoating the antigen onto strips\n\n"
            "  • Coat the strips with 80 µl of antigen.\n"
            "  • Incubate 1 h at 37 °C.\n")
    assert ops(text) == ["dispense", "incubate"]


def test_a_note_runs_to_the_end_of_its_item():
    text = ("Dye\n\n1. Start with plates that hold cells in medium. Note: half-area plates take "
            "40 µl medium. Add 8 µl per well of dye there.\n2. Add 15 µl/well of dye.\n")
    found = steps(text)
    assert [s.volume_ul for s in found] == [15]


def test_a_final_volume_is_no_dispensed_volume():
    found = steps("Cmpd\n\n1. Add 20 µL of medium to each well.\n"
                  "2. Add the drug dilutions to the wells, bringing the final volume to 150 µl "
                  "per well.\n")
    assert found[-1].volume_ul is None


def test_fluorescence_pair_is_excitation_and_emission():
    read = steps("Blue\n\n1. Add 20 µl of dye to each well.\n"
                 "2. Measure fluorescence at 485/528 nm.\n")[-1]
    assert (read.mode, read.excitation_nm, read.emission_nm) == ("fluorescence", 485, 528)


def test_variant_for_other_samples_and_control_planning_are_no_steps():
    text = ("Assay\n\nRecommended controls\nPut the vehicle into the vehicle control wells.\n\n"
            "Procedure\n1. Add 50 µL of sample to each well.\n"
            "For measurement of urine, 10 µL of enzyme mix was added to each well.\n"
            "2. Read at 540 nm.\n")
    assert ops(text) == ["dispense", "read"]


def test_rows_filled_with_a_liquid_and_diluted_down_the_plate():
    from plateflow.model.protocol import TransferStep

    text = ("Robot\n\n1. Transfer 8 calibrators from the rack into the first row of the "
            "plate.\n2. Fill rows 2-7 with assay buffer.\n3. Dilute the calibrators down the "
            "plate.\n4. Add dye reagent to all rows.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "dispense", "transfer", "dispense"]
    assert found[0].reagent == "calibrators" and found[1].reagent == "assay buffer"
    assert isinstance(found[2], TransferStep) and found[2].warnings


def test_methods_prose_in_the_wells_and_measured_absorbance():
    text = ("Methods\n\nLysate (30 µL) was pipetted into each well. Chromogen A (30 μL) was "
            "added to a developer solution (30 μL) and incubated in the dark for 10 min. Reagent "
            "B (30 μL) was added, with absorbance recorded in each well at 550 nm.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "dispense", "incubate", "dispense", "read"]
    assert found[-1].wavelength_nm == 550


def test_ligature_gaps_and_culture_periods():
    assert clean_inline("so the fi nal volume is 100 µl; fl uorometer") == \
        "so the final volume is 100 µl; fluorometer"
    text = ("Cells\n\n1. Add 20 µl of compound to the wells.\n"
            "2. Culture the cells for the planned treatment time.\n")
    assert ops(text) == ["dispense", "incubate"]


def test_numbered_bold_section_titles_and_capability_lines():
    text = ("Kit\n\n1. <a name=\"Materials\"></a> **Materials**\n"
            "\t- 20 μL to 200 μL adjustable 8-channel micropipettes\n"
            "\t- Absorbance reader able to measure 405 nm\n\n"
            "2. <a name=\"Protocol\"></a> **Protocol**\n"
            "1. Add 20 μL of sample to the plate.\n2. Measure the absorbance at 405 nm.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "read"]
    assert found[0].volume_ul == 20


def test_plate_type_after_a_verb_and_one_shaker_step():
    text = ("Dye\n\n1. Add 60 uL of reagent to each well.\n"
            "2. Put the 384 well plate on a shaker and shake it for 45 min.\n"
            "3. Put 384 well plate into the reader at 30C and read the absorbance at 650nm.\n")
    found = steps(text)
    assert [s.op for s in found] == ["dispense", "incubate", "read"]
    assert found[1].duration_s == 2700 and found[2].wavelength_nm == 650


def test_a_kinetic_reader_program_incubates_then_reads():
    found = steps("Growth\n\n1. Add 20 ul yeast to wells.\n2. Read the plate in the reader "
                  "using a kinetic program that incubates at 30C with shaking, and measures A600 "
                  "each hour.\n")
    assert [s.op for s in found] == ["dispense", "incubate", "read"]
    assert found[1].temperature_c == 30 and found[2].wavelength_nm == 600


def test_a_purpose_to_make_is_no_preparation():
    found = steps("Web\n\n1. Apply the conjugate to the plate and wash it once more.\n"
                  "2. Apply the chromogen to make the bound enzyme visible.\n")
    assert [s.op for s in found] == ["dispense", "wash", "dispense"]
    prep = steps("Prep\n\n1. Add 100 µL of sample to each well.\n"
                 "2. Add 5 mL of water to make 10 mL of buffer.\n")
    assert [s.op for s in prep] == ["dispense"]


def test_wash_liquid_names_stop_at_actions_and_stations():
    text = ("Unrolled\n\n1. Add 100 µL of sample to each well.\n"
            "2. Wash (1/2): fill with 300 uL Wash Buffer, aspirate, tap dry.\n"
            "3. Wash (2/2): fill with 300 uL Wash Buffer, aspirate, tap the inverted plate dry.\n"
            "4. Wash as in (2) but 5 cycles.\n5. Put the plate in the automated washing station.\n")
    protocol = parse_protocol(text)
    names = [r.reagent for r in protocol.reservoirs]
    assert names == ["Wash Buffer"], names


def test_a_decimal_at_a_line_start_continues_the_sentence():
    text = ("Demo\n\n1. Add 100 µL of sample to each well.\n"
            "2. Wash three times with 200 µL of PBS with\n0.1 % Tween 20 (PBST).\n"
            "3. Wash three times with PBST (200 µL).\n")
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == ["dispense", "wash"]
    assert protocol.instrument[1].repeats == 6
    assert len(protocol.reservoirs) == 1
    assert "Tween" in protocol.reservoirs[0].reagent


def test_a_qualifier_in_parentheses_names_another_liquid():
    from plateflow.parse.reagents import reagent_key

    assert reagent_key("PBS-T (0.05% Tween in PBS)") == reagent_key("PBS-T")
    assert reagent_key("dilution (control medium, no virus)") != reagent_key("dilution")


def test_cells_in_the_wells_are_washed_on_the_plate_cells_in_tubes_are_not():
    on_plate = steps("Spots\n\nThe cells sit in the wells of the plate.\n\n"
                     "1. Rinse the adherent cells twice with 150ul HBSS.\n"
                     "NB! Rinse hard so no serum is left behind.\n"
                     "2. Add 80 ul HBSS with 2 mM EDTA. Leave at 37&deg;C for 15 minutes.\n")
    assert [s.op for s in on_plate][-3:] == ["wash", "dispense", "incubate"]
    assert on_plate[-3].repeats == 2 and on_plate[-1].temperature_c == 37
    in_tubes = steps("Growth\n\n1. Spin down the bacteria (5000 x g, 2 min). Wash the cells "
                     "twice in saline.\n2. Add 180 ul of medium to the wells.\n")
    assert [s.op for s in in_tubes] == ["dispense"]


def test_cool_the_plate_to_room_temperature_is_a_wait():
    found = steps("BCA\n\n1. Add 200 µL of reagent to each well.\n"
                  "2. Incubate at 37 °C for 30 min.\n"
                  "3. Equilibrate the plate to room temperature. Read at 570 nm.\n")
    assert [s.op for s in found] == ["dispense", "incubate", "incubate", "read"]
    assert found[2].duration_s is None and found[2].temperature_c.min == 18
