# Opentrons OT-2, as the plateflow compiler sees it (top part) and as the Opentrons Python
# Protocol API drives it (backend:). The OT-2 has no gripper: every plate move is done by the
# user at a pause, and the plate reader is on the bench next to the robot. Labware load names
# are Opentrons' own definitions (opentrons_shared_data); volumes in microlitres.
id: opentrons-ot2
name: Opentrons OT-2 (p300 8-channel + p300 single GEN2, Temperature Module, Heater-Shaker)
kind: opentrons

decks:
  main:
    label: OT-2 deck
    slots:
      # Partial tip pickup (fewer nozzles, H1 first) leaves the idle nozzles over the slot
      # behind the target (target + 3): behind every labware the 8-channel pipettes (the
      # plate, the reservoirs, the multi's tip rack) stands something low or nothing, and
      # the tall labware (tube racks, Temperature Module) stands where no 8-channel goes
      # in front of it.  The Heater-Shaker in 1: only a tip rack for the single (2, right
      # of it) and tubes (4, behind it) beside it, no module next to it.
      - {name: shaker,            number: 1,  fixture: "Heater-Shaker (universal flat adapter)", holds_plate: true, pipettable: true}
      - {name: tip_rack,          number: 2,  fixture: "Tip rack for the 1-channel pipette (right of the Heater-Shaker: no 8-channel there)"}
      - {name: wash_reservoir,    number: 3,  fixture: "NEST 1-well reservoir 290 mL (wash: position 1)"}
      - {name: tubes_a,           number: 4,  fixture: "24-tube rack 1.5 mL (positions 14-37)"}
      - {name: sample_plate,      number: 5,  fixture: Sample plate, pipettable: true}
      - {name: solution_waste,    number: 6,  fixture: "NEST 1-well reservoir 290 mL (liquid waste)"}
      - {name: heating_plate,     number: 7,  fixture: "Temperature Module GEN2 (aluminium flat plate)", holds_plate: true}
      - {name: reagent_reservoir, number: 8,  fixture: "NEST 12-well reservoir 15 mL (positions 2-13)"}
      - {name: tip_rack_2,        number: 9,  fixture: Tip rack for the 8-channel pipette}
      - {name: tubes_b,           number: 10, fixture: "24-tube rack 1.5 mL (positions 38-60)"}
      - {name: keep_clear,        number: 11, fixture: "Empty (behind the reagent reservoir: partial pickups' idle nozzles)"}
      - {name: tip_waste,         number: 12, fixture: Fixed trash}
      - {name: lid_holder,        number: 0,  fixture: "Bench beside the robot (lids)"}
  bench:
    label: Bench beside the robot (done by hand)
    slots:
      - {name: sample_plate, number: 1, fixture: Plate on the bench, holds_plate: true}
      - {name: lid_holder,   number: 2, fixture: Lid on the bench}
      - {name: plate_reader, number: 3, fixture: Your plate reader, holds_plate: true}

home: {deck: main, slot: sample_plate}

handlers:
  plate_transporter:
    label: The user (the OT-2 has no gripper)
    exchange: [{deck: main, slot: sample_plate}, {deck: bench, slot: sample_plate}]
  liquid_handler:
    label: OT-2 gantry with two pipette mounts
    deck: main
    lid_holder: lid_holder
    # touch_tip: a drop of a few uL dispensed from a well's top goes to its wall
    # (liquid_handling.yaml hanging_drop_ul), the tip staying out of the liquid.
    touch_off: true
    heads:
      # Partial tip pickup (PARTIAL_COLUMN from H1, API 2.20+; opentrons 8.8 accepts it
      # on this deck for 2-7 nozzles of the p300 multi, see the slots' comment).
      - {name: 8-channel, channels: 8, select: SELECT_HEAD, spacing_mm: 9.0, axis: column, partial_min: 2}
      - {name: 1-channel, channels: 1, select: SELECT_1_CHANNEL}
  plate_loader:
    label: The user at the plate reader
    deck: bench
    lid_holder: lid_holder

tips:
  capacity_ul: 300
  racks: 2
  rows: 8
  columns: 12

plates:
  96:  {well_capacity_ul: 360, pitch_mm: 9.0, a1_x: 14.38, a1_y: 11.24}
  384: {well_capacity_ul: 112, pitch_mm: 4.5, a1_x: 12.12, a1_y: 8.99}

# Position 1 is the wash reservoir, 2-13 the columns of the 12-well reservoir, 14-60 tubes.
reservoir:
  rows: 1
  columns: 60
  # What a run may draw from one position: a 15 mL reservoir column (or a tube) that a
  # run empties is refilled at a pause the export inserts.
  capacity_ul: 60000
  wash_position: 1
  # What a run may draw from the wash position: the 290 mL reservoir is refilled at
  # pauses the export inserts when it runs low (likewise the waste is emptied).
  wash_capacity_ul: 2000000
  dead_volume_ul: 1000

solution_waste_capacity_ul: 2000000   # emptied at pauses, see above

# Walk-away: a room-temperature incubation stays on the deck (a temperature module holds
# 20 °C no better than the room, and a plate move costs a user step); incubations of 8 h or
# more (overnight) are covered when the text says nothing about a lid.
walk_away:
  room_temperature_on_deck: true
  cover_after_s: 28800
  # A heated incubation (37 °C for 1-2 h) evaporates too, but a lid on the OT-2 is two
  # pauses (on and off by hand): the plate stays open, and an assumption line says so and
  # how to cover it at a pause if the run is attended (the full-plate ELISA keeps to 2).
  heated_from_c: 30
  heated_cover: note
  # A run with a shaken incubation keeps the plate on the Heater-Shaker from start to end
  # and pipettes into it there (latched, not shaking): no move by hand onto it and back.
  plate_on_shaker: true

modules:
  heating_plate: {min_c: 4, max_c: 95, slot: {deck: main, slot: heating_plate}}
  shaker: {min_rpm: 200, max_rpm: 3000, heated: true, min_c: 37, max_c: 95, slot: {deck: main, slot: shaker}}
  reader:
    slot: {deck: bench, slot: plate_reader}
    modes: [absorbance, fluorescence, luminescence]
    absorbance_nm: {min: 230, max: 1000}
    # The user's bench reader (the export pauses for it and says what to set).
    temperature_c: {min: 25, max: 45}

# Seconds, for run-time estimates. Moves are done by a person here.
# ASPIRATE and DISPENSE are the moves around the liquid (gantry ~0.5 s, the z travel down
# and up ~1.6 s at 125 mm/s, the plunger's start): about 2.5 s, an estimate.  The liquid's own
# time is added per volume at the script's flow rate (simulate/clock.py).
durations_s:
  SELECT_4_CHANNEL: 0
  SELECT_1_CHANNEL: 0
  SELECT_HEAD: 0
  INSTALL: 8
  ASPIRATE: 2.5
  DISPENSE: 2.5
  # A touch of the tip on the well's wall after a small dispense (DISPENSE touch_off):
  # touch_tip's four sides at its 60 mm/s, 1 mm below the rim, about 2 s.
  TOUCH_OFF: 2
  MIX: 8
  EJECT: 6
  TRANS: 30
  CAP_OPEN: 20
  CAP_CLOSE: 20
  GET: 30
  PUT: 30
  TEMPPLATE_ON: 60
  TEMPPLATE_OFF: 1
  SHAKE_ON: 5
  SHAKE_OFF: 5
  WAIT: 0
  PAUSE: 0
  ANALYZER_OPEN: 0
  ANALYZER_START: 120
  ANALYZER_CLOSE: 0

backend:
  kind: opentrons
  robot: OT-2
  api_level: "2.23"
  gripper: false
  plates:
    96:  {load_name: corning_96_wellplate_360ul_flat, location: "5", label: sample plate, well_capacity_ul: 360}
    384: {load_name: corning_384_wellplate_112ul_flat, location: "5", label: sample plate, well_capacity_ul: 112}
  # Black and white plates (fluorescence, luminescence): Opentrons' Corning definition is
  # the same for Corning's clear, solid black and solid white flat plates (its brand ids
  # and link), so only the label changes: the deck map and the App say which plate.
  plate_colours:
    black: {96: {load_name: corning_96_wellplate_360ul_flat, location: "5", label: sample plate (black), well_capacity_ul: 360}}
    white: {96: {load_name: corning_96_wellplate_360ul_flat, location: "5", label: sample plate (white), well_capacity_ul: 360}}
  labware:
    wash:     {load_name: nest_1_reservoir_290ml, location: "3", label: wash reservoir, well_capacity_ul: 290000, dead_volume_ul: 10000, multichannel: true}
    reagents: {load_name: nest_12_reservoir_15ml, location: "8", label: reagent reservoir, well_capacity_ul: 15000, dead_volume_ul: 1000, multichannel: true}
    tubes_a:  {load_name: opentrons_24_tuberack_nest_1.5ml_snapcap, location: "4", label: tube rack A, well_capacity_ul: 1500, dead_volume_ul: 50}
    tubes_b:  {load_name: opentrons_24_tuberack_nest_1.5ml_snapcap, location: "10", label: tube rack B, well_capacity_ul: 1500, dead_volume_ul: 50}
    # fill_limit_ul: the waste is emptied at a pause once it holds 250 mL of its 290 mL: full, it spills
    # when carried off, and the emptying tips dispense at its top (a reviewer's finding).
    waste:    {load_name: nest_1_reservoir_290ml, location: "6", label: liquid waste, well_capacity_ul: 290000,
               fill_limit_ul: 250000, multichannel: true}
  positions: [
    wash/A1,
    reagents/A1, reagents/A2, reagents/A3, reagents/A4, reagents/A5, reagents/A6,
    reagents/A7, reagents/A8, reagents/A9, reagents/A10, reagents/A11, reagents/A12,
    tubes_a/A1, tubes_a/A2, tubes_a/A3, tubes_a/A4, tubes_a/A5, tubes_a/A6,
    tubes_a/B1, tubes_a/B2, tubes_a/B3, tubes_a/B4, tubes_a/B5, tubes_a/B6,
    tubes_a/C1, tubes_a/C2, tubes_a/C3, tubes_a/C4, tubes_a/C5, tubes_a/C6,
    tubes_a/D1, tubes_a/D2, tubes_a/D3, tubes_a/D4, tubes_a/D5, tubes_a/D6,
    tubes_b/A1, tubes_b/A2, tubes_b/A3, tubes_b/A4, tubes_b/A5, tubes_b/A6,
    tubes_b/B1, tubes_b/B2, tubes_b/B3, tubes_b/B4, tubes_b/B5, tubes_b/B6,
    tubes_b/C1, tubes_b/C2, tubes_b/C3, tubes_b/C4, tubes_b/C5, tubes_b/C6,
    tubes_b/D1, tubes_b/D2, tubes_b/D3, tubes_b/D4, tubes_b/D5,
  ]
  waste: waste/A1
  # The 8-channel takes its tips from 9 only (full columns and partial ones: the trash
  # behind it is low enough for the idle nozzles); the rack in 2, right of the
  # Heater-Shaker, is for the 1-channel pipette (opentrons refuses an 8-channel there).
  tip_locations: ["9", "2"]
  partial_tip_locations: ["9"]
  multichannel_tip_locations: ["9"]
  modules:
    heating_plate: {load_name: temperature module gen2, location: "7", adapter: opentrons_aluminum_flat_bottom_plate, heats: true, min_c: 4, max_c: 95}
    shaker: {load_name: heaterShakerModuleV1, location: "1", adapter: opentrons_universal_flat_adapter, heats: true, min_c: 37, max_c: 95}
  slots:
    sample_plate: "5"
    heating_plate: module:heating_plate
    shaker: module:shaker
    plate_reader: offdeck
  # More standards and samples than tube racks A and B hold (47 positions after the
  # troughs): spare sources in the slots the run leaves free, in this order: 7 without the Temperature Module, 11 (behind the reagent
  # reservoir) in a run without partial pickups, 5 when the plate lives on the Heater-Shaker.
  # Tube racks while the overflow fits them, else 96 deep-well source plates (filled column by
  # column), never a 15 mL channel for a small volume (export/deck_spare.py).
  spare_slots: ["7", "11", "5"]
  spare_slots_partial: ["11"]
  spare_sources:
    tubes:        {load_name: opentrons_24_tuberack_nest_1.5ml_snapcap, label: tube rack, rows: 4, columns: 6, well_capacity_ul: 1500, dead_volume_ul: 50}
    source_plate: {load_name: nest_96_wellplate_2ml_deep, label: source plate, rows: 8, columns: 12, by: column, well_capacity_ul: 2000, dead_volume_ul: 30}
  pipette_sets:
    - label: p300 GEN2 pair (20-300 uL)
      tip_capacity_ul: 300
      pipettes:
        - {name: p300_multi_gen2,  mount: left,  channels: 8, min_ul: 20, max_ul: 300, tip_rack: opentrons_96_tiprack_300ul}
        - {name: p300_single_gen2, mount: right, channels: 1, min_ul: 20, max_ul: 300, tip_rack: opentrons_96_tiprack_300ul}
    # Volumes under 20 uL: the p20 single takes them well by well while the p300 multi
    # keeps the columns (washes, reagents); the p20 pair only when columns need < 20 uL.
    - label: p300 multi + p20 single GEN2 (columns 20-300 uL, single wells 1-20 uL)
      tip_capacity_ul: 300
      pipettes:
        - {name: p300_multi_gen2,  mount: left,  channels: 8, min_ul: 20, max_ul: 300, tip_rack: opentrons_96_tiprack_300ul}
        - {name: p20_single_gen2,  mount: right, channels: 1, min_ul: 1, max_ul: 20, tip_rack: opentrons_96_tiprack_20ul}
    # Volumes under 20 uL on a plate whose columns are short: two singles, the p300 for
    # the large volumes (a 100 uL removal in one trip), the p20 for the small ones; the
    # export mounts it where its run is quicker than the p300 multi's partial columns.
    - label: p300 single + p20 single GEN2 (single wells 20-300 uL and 1-20 uL)
      tip_capacity_ul: 300
      pipettes:
        - {name: p300_single_gen2, mount: left,  channels: 1, min_ul: 20, max_ul: 300, tip_rack: opentrons_96_tiprack_300ul}
        - {name: p20_single_gen2,  mount: right, channels: 1, min_ul: 1, max_ul: 20, tip_rack: opentrons_96_tiprack_20ul, head: p20 1-channel}
    - label: p20 GEN2 pair (1-20 uL)
      tip_capacity_ul: 20
      pipettes:
        # Its short tips hold the idle nozzles of a partial pickup low: opentrons 8.8
        # refuses the wash reservoir (3) with the waste behind it (6), so whole columns.
        - {name: p20_multi_gen2,  mount: left,  channels: 8, min_ul: 1, max_ul: 20, tip_rack: opentrons_96_tiprack_20ul,
           partial_refused: "the p20 multi's short tips would put its idle nozzles into the waste reservoir behind the wash (slot 3 before 6), which Opentrons 8.8 refuses"}
        - {name: p20_single_gen2, mount: right, channels: 1, min_ul: 1, max_ul: 20, tip_rack: opentrons_96_tiprack_20ul}
