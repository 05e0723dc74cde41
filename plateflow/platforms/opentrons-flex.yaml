# Opentrons Flex, as the plateflow compiler sees it (top part) and as the Opentrons Python
# Protocol API drives it (backend:). The Flex gripper moves the plate between the deck slot,
# the Temperature Module, the Heater-Shaker and the Absorbance Plate Reader. Reads the
# on-deck reader cannot do (a wavelength it has no filter for, fluorescence, luminescence)
# become a pause: the user takes the plate to a bench reader. Labware load names are
# Opentrons' own definitions (opentrons_shared_data); volumes in microlitres.
id: opentrons-flex
name: Opentrons Flex (8-channel + 1-channel 1000 uL, gripper, Temperature Module, Heater-Shaker, Absorbance Reader)
kind: opentrons

decks:
  main:
    label: Flex deck
    slots:
      - {name: tip_rack,          number: 10, fixture: Tip rack (A1)}
      - {name: tubes_a,           number: 11, fixture: "24-tube rack 1.5 mL (A2, positions 14-37)"}
      - {name: tip_waste,         number: 12, fixture: Trash bin (A3)}
      - {name: tubes_b,           number: 7,  fixture: "24-tube rack 1.5 mL (B1, positions 38-60)"}
      - {name: wash_reservoir,    number: 8,  fixture: "NEST 1-well reservoir 290 mL (B2, wash: position 1)"}
      - {name: plate_reader,      number: 9,  fixture: "Absorbance Plate Reader (B3, lid dock B4)", holds_plate: true}
      - {name: solution_waste,    number: 4,  fixture: "NEST 1-well reservoir 290 mL (C1, liquid waste)"}
      - {name: reagent_reservoir, number: 5,  fixture: "NEST 12-well reservoir 15 mL (C2, positions 2-13)"}
      - {name: tip_rack_2,        number: 6,  fixture: Tip rack (C3)}
      - {name: heating_plate,     number: 1,  fixture: "Temperature Module GEN2 (D1)", holds_plate: true}
      - {name: sample_plate,      number: 2,  fixture: Sample plate (D2), pipettable: true}
      - {name: shaker,            number: 3,  fixture: "Heater-Shaker (D3)", holds_plate: true}
      - {name: lid_holder,        number: 0,  fixture: "Bench beside the robot (lids)"}
  bench:
    label: Bench beside the robot (done by hand)
    slots:
      - {name: sample_plate, number: 1, fixture: Plate on the bench, holds_plate: true}
      - {name: lid_holder,   number: 2, fixture: Lid on the bench}

home: {deck: main, slot: sample_plate}

handlers:
  plate_transporter:
    label: The user (to and from the bench)
    exchange: [{deck: main, slot: sample_plate}, {deck: bench, slot: sample_plate}]
  liquid_handler:
    label: Flex gantry with gripper
    deck: main
    lid_holder: lid_holder
    # touch_tip: a drop of a few uL dispensed from a well's top goes to its wall
    # (liquid_handling.yaml hanging_drop_ul), the tip staying out of the liquid.
    touch_off: true
    heads:
      - {name: 8-channel, channels: 8, select: SELECT_HEAD, spacing_mm: 9.0, axis: column, partial_min: 2}
      - {name: 1-channel, channels: 1, select: SELECT_1_CHANNEL}
  plate_loader:
    label: The user at the bench
    deck: bench
    lid_holder: lid_holder

tips:
  capacity_ul: 1000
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
  # A heated incubation (37 °C for 1-3 h) is covered too: the gripper puts the lid on and
  # takes it off (about 40 s, no pause for the user).
  heated_from_c: 30
  heated_cover: lid

modules:
  heating_plate: {min_c: 4, max_c: 95, slot: {deck: main, slot: heating_plate}}
  shaker: {min_rpm: 200, max_rpm: 3000, heated: true, min_c: 37, max_c: 95, slot: {deck: main, slot: shaker}}
  reader:
    slot: {deck: main, slot: plate_reader}
    # The on-deck reader does absorbance at 450/562/600/650 nm; everything else is read by
    # hand on a bench reader (the export pauses for it), so the compiler accepts it all.
    modes: [absorbance, fluorescence, luminescence]
    absorbance_nm: {min: 230, max: 1000}
    # The on-deck Absorbance Reader holds no temperature: a heated read goes to the
    # bench reader at a pause (the export says what to set), as fluorescence does.
    temperature_c: {min: 25, max: 45}

# Seconds, for run-time estimates.
durations_s:
  SELECT_4_CHANNEL: 0
  SELECT_1_CHANNEL: 0
  SELECT_HEAD: 0
  INSTALL: 6
  ASPIRATE: 3
  DISPENSE: 3
  # A touch of the tip on the well's wall after a small dispense (DISPENSE touch_off):
  # touch_tip's four sides at its 60 mm/s, 1 mm below the rim, about 2 s.
  TOUCH_OFF: 2
  MIX: 6
  EJECT: 5
  TRANS: 20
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
  ANALYZER_OPEN: 5
  ANALYZER_START: 20
  ANALYZER_CLOSE: 5

backend:
  kind: opentrons
  robot: Flex
  api_level: "2.23"
  gripper: true
  trash: A3
  plates:
    96:  {load_name: corning_96_wellplate_360ul_flat, location: D2, label: sample plate, well_capacity_ul: 360}
    384: {load_name: corning_384_wellplate_112ul_flat, location: D2, label: sample plate, well_capacity_ul: 112}
  # Black and white plates (fluorescence, luminescence): Opentrons' Corning definition is
  # the same for Corning's clear, solid black and solid white flat plates (its brand ids
  # and link), so only the label changes: the deck map and the App say which plate.
  plate_colours:
    black: {96: {load_name: corning_96_wellplate_360ul_flat, location: D2, label: sample plate (black), well_capacity_ul: 360}}
    white: {96: {load_name: corning_96_wellplate_360ul_flat, location: D2, label: sample plate (white), well_capacity_ul: 360}}
  # The plate's lid waits on staging slot C4; the gripper puts it on and takes it off
  # (API 2.23 move_lid), so covered incubations need no user.
  lids:
    96: {load_name: corning_96_wellplate_360ul_lid, location: C4, label: plate lid}
  labware:
    wash:     {load_name: nest_1_reservoir_290ml, location: B2, label: wash reservoir, well_capacity_ul: 290000, dead_volume_ul: 10000, multichannel: true}
    reagents: {load_name: nest_12_reservoir_15ml, location: C2, label: reagent reservoir, well_capacity_ul: 15000, dead_volume_ul: 1000, multichannel: true}
    tubes_a:  {load_name: opentrons_24_tuberack_nest_1.5ml_snapcap, location: A2, label: tube rack A, well_capacity_ul: 1500, dead_volume_ul: 50}
    tubes_b:  {load_name: opentrons_24_tuberack_nest_1.5ml_snapcap, location: B1, label: tube rack B, well_capacity_ul: 1500, dead_volume_ul: 50}
    # fill_limit_ul: the waste is emptied at a pause once it holds 250 mL of its 290 mL: full, it spills
    # when carried off, and the emptying tips dispense at its top (a reviewer's finding).
    waste:    {load_name: nest_1_reservoir_290ml, location: C1, label: liquid waste, well_capacity_ul: 290000,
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
  tip_locations: [A1, C3]
  # A partial tip pickup (fewer nozzles, H1 first) takes tips from C3, back rows first: from
  # A1, a pickup of a column's back rows puts the idle nozzles behind the deck (opentrons 8.8
  # refuses it).
  partial_tip_locations: [C3]
  modules:
    heating_plate: {load_name: temperature module gen2, location: D1, adapter: opentrons_aluminum_flat_bottom_plate, heats: true, min_c: 4, max_c: 95}
    shaker: {load_name: heaterShakerModuleV1, location: D3, adapter: opentrons_universal_flat_adapter, heats: true, min_c: 37, max_c: 95}
    # The Absorbance Plate Reader takes 96-well plates only (opentrons 8.8 refuses to move a
    # 384-well plate into it): another format is read on a bench reader at a pause.
    reader: {load_name: absorbanceReaderV1, location: B3, wavelengths_nm: [450, 562, 600, 650],
             plate_sizes: [96]}
  slots:
    sample_plate: D2
    heating_plate: module:heating_plate
    shaker: module:shaker
    plate_reader: module:reader
  # accurate_from_ul: the 1000 uL pipettes work at their floor below 20 uL (Opentrons gives
  # +/-8 % at 5 uL against +/-1 % at 50 uL): a 50 uL pipette takes such volumes where the
  # set mounts one, and a set with one is mounted where the run has them (export/plan.py).
  # More standards and samples than tube racks A and B hold (47 positions after the
  # troughs): spare sources in the slots the run leaves free, in this order: D1 without the Temperature Module, D3 without the
  # Heater-Shaker, B3 without the reader and without partial pickups from the rack in C3.
  # Tube racks while the overflow fits them, else 96 deep-well source plates (filled column by
  # column), never a 15 mL channel for a small volume (export/deck_spare.py).
  spare_slots: [D1, D3, B3]
  spare_slots_partial: [B3]
  spare_sources:
    tubes:        {load_name: opentrons_24_tuberack_nest_1.5ml_snapcap, label: tube rack, rows: 4, columns: 6, well_capacity_ul: 1500, dead_volume_ul: 50}
    source_plate: {load_name: nest_96_wellplate_2ml_deep, label: source plate, rows: 8, columns: 12, by: column, well_capacity_ul: 2000, dead_volume_ul: 30}
  pipette_sets:
    - label: Flex 1000 uL pair (5-1000 uL)
      tip_capacity_ul: 1000
      pipettes:
        - {name: flex_8channel_1000, mount: left,  channels: 8, min_ul: 5, max_ul: 1000, accurate_from_ul: 20, tip_rack: opentrons_flex_96_tiprack_1000ul}
        - {name: flex_1channel_1000, mount: right, channels: 1, min_ul: 5, max_ul: 1000, accurate_from_ul: 20, tip_rack: opentrons_flex_96_tiprack_1000ul}
    # Volumes under 5 uL: the 50 uL single takes them well by well, the 1000 uL 8-channel
    # keeps the columns.
    - label: Flex 1000 uL 8-channel + 50 uL 1-channel (columns 5-1000 uL, single wells 1-50 uL)
      tip_capacity_ul: 1000
      pipettes:
        - {name: flex_8channel_1000, mount: left,  channels: 8, min_ul: 5, max_ul: 1000, accurate_from_ul: 20, tip_rack: opentrons_flex_96_tiprack_1000ul}
        - {name: flex_1channel_50,   mount: right, channels: 1, min_ul: 1, max_ul: 50, tip_rack: opentrons_flex_96_tiprack_50ul}
    - label: Flex 50 uL pair (1-50 uL)
      tip_capacity_ul: 50
      pipettes:
        - {name: flex_8channel_50, mount: left,  channels: 8, min_ul: 1, max_ul: 50, tip_rack: opentrons_flex_96_tiprack_50ul}
        - {name: flex_1channel_50, mount: right, channels: 1, min_ul: 1, max_ul: 50, tip_rack: opentrons_flex_96_tiprack_50ul}
