# Hamilton Microlab STARlet driven through PyLabRobot, as the plateflow compiler sees it (top
# part) and as PyLabRobot builds its deck (backend:). Eight independent channels, used as an
# 8-channel column head or as a single channel. This deck has no heater, shaker or reader:
# incubations, shaking and reads are done by hand at a pause. Labware names are PyLabRobot
# resource factories; "carrier:N" is spot N of a carrier; volumes in microlitres.
id: pylabrobot-starlet
name: Hamilton STARlet via PyLabRobot (8 channels, 300 uL tips; incubation and reads by hand)
kind: pylabrobot

decks:
  main:
    label: STARlet deck
    slots:
      - {name: tip_rack,          number: 1, fixture: "Tip carrier (rails 1-6)"}
      - {name: wash_reservoir,    number: 2, fixture: "200 mL trough carrier (rails 7-8): wash and liquid waste"}
      - {name: reagent_reservoir, number: 3, fixture: "60 mL trough carriers (rails 9 and 16): reagents 2-9"}
      - {name: sample_plate,      number: 4, fixture: "Plate carrier spot 1 (rails 10-15)", pipettable: true}
      - {name: sources,           number: 5, fixture: "96 deep-well plate of layout liquids (plate carrier spot 2)"}
      - {name: solution_waste,    number: 6, fixture: "200 mL trough (liquid waste)"}
      - {name: tip_waste,         number: 7, fixture: Tip waste}
      - {name: heating_plate,     number: 8, fixture: "Incubator beside the robot (by hand)", holds_plate: true}
      - {name: shaker,            number: 9, fixture: "Incubating plate shaker beside the robot (by hand)", holds_plate: true}
      - {name: lid_holder,        number: 0, fixture: "Bench beside the robot (lids)"}
  bench:
    label: Bench beside the robot (done by hand)
    slots:
      - {name: sample_plate, number: 1, fixture: Plate on the bench, holds_plate: true}
      - {name: lid_holder,   number: 2, fixture: Lid on the bench}
      - {name: plate_reader, number: 3, fixture: Your plate reader, holds_plate: true}

home: {deck: main, slot: sample_plate}

handlers:
  plate_transporter:
    label: The user (to and from the bench)
    exchange: [{deck: main, slot: sample_plate}, {deck: bench, slot: sample_plate}]
  liquid_handler:
    label: STARlet pipetting arm (8 independent channels)
    deck: main
    lid_holder: lid_holder
    # touch_off: false, PyLabRobot's front end has no touch_tip: a dispense of a drop too small to
    # fall off the tip (liquid_handling.yaml hanging_drop_ul) goes in contact with the
    # well's bottom or contents, and the tip is fresh before it draws again.
    touch_off: false
    heads:
      - {name: 8-channel, channels: 8, select: SELECT_HEAD, spacing_mm: 9.0, axis: column, partial_min: 2}
      - {name: 1-channel, channels: 1, select: SELECT_1_CHANNEL}
  plate_loader:
    label: The user at the plate reader
    deck: bench
    lid_holder: lid_holder

tips:
  capacity_ul: 300
  racks: 5
  rows: 8
  columns: 12

plates:
  96: {well_capacity_ul: 360, pitch_mm: 9.0, a1_x: 14.38, a1_y: 11.24}

# Position 1 is the wash trough, 2-9 the 60 mL reagent troughs, 10-105 the source plate wells.
reservoir:
  rows: 1
  columns: 105
  capacity_ul: 60000         # the largest ordinary position; the export checks each one
  wash_position: 1
  # What a run may draw from the wash position: the 195 mL reservoir is refilled at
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

modules:
  heating_plate: {min_c: 4, max_c: 95, slot: {deck: main, slot: heating_plate}}
  shaker: {min_rpm: 100, max_rpm: 3000, heated: true, slot: {deck: main, slot: shaker}}
  reader:
    slot: {deck: bench, slot: plate_reader}
    modes: [absorbance, fluorescence, luminescence]
    absorbance_nm: {min: 230, max: 1000}
    # A multimode bench reader: excitation and emission 230-900 nm.
    fluorescence_nm: {min: 230, max: 900}
    # The user's bench reader (the export pauses for it and says what to set).
    temperature_c: {min: 25, max: 45}

# Seconds, for run-time estimates. Moves are done by a person here.
durations_s:
  SELECT_4_CHANNEL: 0
  SELECT_1_CHANNEL: 0
  SELECT_HEAD: 0
  INSTALL: 6
  ASPIRATE: 3
  DISPENSE: 3
  MIX: 6
  EJECT: 5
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
  kind: pylabrobot
  robot: STARLet
  gripper: false
  plates:
    96: {load_name: cor_96_wellplate_360uL_Fb, location: "plate_carrier:0", label: sample plate, well_capacity_ul: 360}
  # PyLabRobot's Corning 360 uL flat plate (cat. 3603, black walls) has the geometry of
  # Corning's clear and solid white ones too: the label says which plate to put there.
  plate_colours:
    black: {96: {load_name: cor_96_wellplate_360uL_Fb, location: "plate_carrier:0", label: sample plate (black), well_capacity_ul: 360}}
    white: {96: {load_name: cor_96_wellplate_360uL_Fb, location: "plate_carrier:0", label: sample plate (white), well_capacity_ul: 360}}
  labware:
    tip_carrier:     {load_name: TIP_CAR_480_A00, location: "rails:1", label: tip carrier}
    trough_carrier:  {load_name: Trough_CAR_4R200_A00, location: "rails:7", label: 200 mL trough carrier}
    reagent_carrier: {load_name: Trough_CAR_5R60_A00, location: "rails:9", label: 60 mL trough carrier 1}
    plate_carrier:   {load_name: PLT_CAR_L5AC_A00, location: "rails:10", label: plate carrier}
    reagent_carrier_2: {load_name: Trough_CAR_5R60_A00, location: "rails:16", label: 60 mL trough carrier 2}
    wash:  {load_name: hamilton_1_trough_200mL_Vb, location: "trough_carrier:0", label: wash trough, well_capacity_ul: 200000, dead_volume_ul: 10000, multichannel: true}
    waste: {load_name: hamilton_1_trough_200mL_Vb, location: "trough_carrier:1", label: liquid waste, well_capacity_ul: 200000, multichannel: true}
    reagent_1: {load_name: hamilton_1_trough_60mL_Vb, location: "reagent_carrier:0", label: reagent trough 1, well_capacity_ul: 60000, dead_volume_ul: 3000, multichannel: true}
    reagent_2: {load_name: hamilton_1_trough_60mL_Vb, location: "reagent_carrier:1", label: reagent trough 2, well_capacity_ul: 60000, dead_volume_ul: 3000, multichannel: true}
    reagent_3: {load_name: hamilton_1_trough_60mL_Vb, location: "reagent_carrier:2", label: reagent trough 3, well_capacity_ul: 60000, dead_volume_ul: 3000, multichannel: true}
    reagent_4: {load_name: hamilton_1_trough_60mL_Vb, location: "reagent_carrier:3", label: reagent trough 4, well_capacity_ul: 60000, dead_volume_ul: 3000, multichannel: true}
    reagent_5: {load_name: hamilton_1_trough_60mL_Vb, location: "reagent_carrier_2:0", label: reagent trough 5, well_capacity_ul: 60000, dead_volume_ul: 3000, multichannel: true}
    reagent_6: {load_name: hamilton_1_trough_60mL_Vb, location: "reagent_carrier_2:1", label: reagent trough 6, well_capacity_ul: 60000, dead_volume_ul: 3000, multichannel: true}
    reagent_7: {load_name: hamilton_1_trough_60mL_Vb, location: "reagent_carrier_2:2", label: reagent trough 7, well_capacity_ul: 60000, dead_volume_ul: 3000, multichannel: true}
    reagent_8: {load_name: hamilton_1_trough_60mL_Vb, location: "reagent_carrier_2:3", label: reagent trough 8, well_capacity_ul: 60000, dead_volume_ul: 3000, multichannel: true}
    sources: {load_name: cor_96_wellplate_2mL_Vb, location: "plate_carrier:1", label: source plate, well_capacity_ul: 2000, dead_volume_ul: 20}
  # A Hamilton trough is one container: its one "well" is called A1 here.
  positions: [
    wash/A1,
    reagent_1/A1, reagent_2/A1, reagent_3/A1, reagent_4/A1,
    reagent_5/A1, reagent_6/A1, reagent_7/A1, reagent_8/A1,
    sources/A1, sources/B1, sources/C1, sources/D1, sources/E1, sources/F1, sources/G1, sources/H1,
    sources/A2, sources/B2, sources/C2, sources/D2, sources/E2, sources/F2, sources/G2, sources/H2,
    sources/A3, sources/B3, sources/C3, sources/D3, sources/E3, sources/F3, sources/G3, sources/H3,
    sources/A4, sources/B4, sources/C4, sources/D4, sources/E4, sources/F4, sources/G4, sources/H4,
    sources/A5, sources/B5, sources/C5, sources/D5, sources/E5, sources/F5, sources/G5, sources/H5,
    sources/A6, sources/B6, sources/C6, sources/D6, sources/E6, sources/F6, sources/G6, sources/H6,
    sources/A7, sources/B7, sources/C7, sources/D7, sources/E7, sources/F7, sources/G7, sources/H7,
    sources/A8, sources/B8, sources/C8, sources/D8, sources/E8, sources/F8, sources/G8, sources/H8,
    sources/A9, sources/B9, sources/C9, sources/D9, sources/E9, sources/F9, sources/G9, sources/H9,
    sources/A10, sources/B10, sources/C10, sources/D10, sources/E10, sources/F10, sources/G10, sources/H10,
    sources/A11, sources/B11, sources/C11, sources/D11, sources/E11, sources/F11, sources/G11, sources/H11,
    sources/A12, sources/B12, sources/C12, sources/D12, sources/E12, sources/F12, sources/G12, sources/H12,
  ]
  waste: waste/A1
  tip_locations: ["tip_carrier:0", "tip_carrier:1", "tip_carrier:2", "tip_carrier:3", "tip_carrier:4"]
  slots:
    sample_plate: "plate_carrier:0"
    heating_plate: offdeck
    shaker: offdeck
    plate_reader: offdeck
  pipette_sets:
    - label: 8 channels with 300 uL tips (1-300 uL)
      tip_capacity_ul: 300
      pipettes:
        - {name: channels 1-8, channels: 8, min_ul: 1, max_ul: 300, tip_rack: hamilton_96_tiprack_300uL}
        - {name: channel 1, channels: 1, min_ul: 1, max_ul: 300, tip_rack: hamilton_96_tiprack_300uL}
