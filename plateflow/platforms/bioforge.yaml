# Reference robot, modelled on the platform of the plateflow design paper (a gantry liquid
# handler and a SCARA plate transporter serving a main deck and an analyzer deck).
# Every number the compiler and simulator use lives here, not in code. Distances in mm,
# volumes in microlitres, durations in seconds. Coordinates are in each deck's own frame.
id: bioforge
name: Reference robot (main deck + analyzer deck, 4-channel and 1-channel heads)
kind: reference
# Washes are hygienic by default, as on every robot: each cycle fills all target wells from
# above with tips that touch only wash liquid, then empties them with separate tips. The
# paper's Fig. 5 wash (one tip set per head block, back to the wash trough after the waste)
# stays reproducible as wash_policy "seed" (plateflow compile --wash-policy seed); the
# simulator lists its tip returns as hygiene warnings.
wash_policy: hygienic

decks:
  main:
    label: Main Deck
    slots:
      - {name: sample_plate,     number: 1, fixture: Sample Plate,      x: 20,  y: 20,  pipettable: true}
      - {name: magnet,           number: 2, fixture: Magnet,            x: 160, y: 20, holds_plate: true}
      - {name: heating_plate,    number: 3, fixture: Heating Plate,     x: 300, y: 20,  holds_plate: true}
      - {name: tip_rack,         number: 4, fixture: Tip Rack,          x: 20,  y: 120}
      - {name: reagent_reservoir, number: 5, fixture: Reagent Reservoir, x: 160, y: 120}
      - {name: shaker,           number: 6, fixture: Shaker,            x: 300, y: 120, holds_plate: true}
      - {name: tip_waste,        number: 7, fixture: Tip Waste,         x: 20,  y: 220}
      - {name: solution_waste,   number: 8, fixture: Solution Waste,    x: 160, y: 220}
      - {name: lid_holder,       number: 9, fixture: Lid Holder,        x: 300, y: 220}
      - {name: source_plate,     number: 10, fixture: "Source Plate (96 x 2 mL deep wells)", x: 440, y: 120}
  analyzer:
    label: Analyzer Deck
    slots:
      - {name: sample_plate, number: 1, fixture: Sample Plate,     x: 20,  y: 20,  holds_plate: true}
      - {name: lid_holder,   number: 2, fixture: Lid Holder,       x: 160, y: 20}
      - {name: plate_reader, number: 3, fixture: Microplate Reader, x: 300, y: 20, holds_plate: true}

stackers:
  input:  {label: Input Stacker,  capacity: 10}
  output: {label: Output Stacker, capacity: 10}

# Where the plate starts and which slot is the plate's home on each deck.
home: {deck: main, slot: sample_plate}

handlers:
  plate_transporter:
    label: Plate Transporter (SCARA)
    # moves plates between decks, only between these two exchange slots
    exchange: [{deck: main, slot: sample_plate}, {deck: analyzer, slot: sample_plate}]
  liquid_handler:
    label: Liquid Handler (gantry)
    deck: main            # its plate gripper works within this deck
    lid_holder: lid_holder
    # touch_off: false, its command language has no touch-off: a DISPENSE of a drop too small
    # to fall off the tip (liquid_handling.yaml hanging_drop_ul) goes in contact with the
    # well's bottom or contents, and the tip is fresh before it draws again.
    touch_off: false
    heads:
      - {name: 4-channel, channels: 4, select: SELECT_4_CHANNEL, spacing_mm: 9.0}
      - {name: 1-channel, channels: 1, select: SELECT_1_CHANNEL}
  plate_loader:
    label: Plate Loader (analyzer gripper)
    deck: analyzer
    lid_holder: lid_holder

tips:
  capacity_ul: 300
  min_volume_ul: 1         # smallest volume the pipette delivers (validate/limits.py)
  racks: 4                 # racks stacked on the tip-rack fixture, swapped automatically
  rows: 8
  columns: 12

plates:
  96:   {well_capacity_ul: 360, pitch_mm: 9.0,  a1_x: 14.38, a1_y: 11.24}
  384:  {well_capacity_ul: 110, pitch_mm: 4.5,  a1_x: 12.13, a1_y: 8.99}
  1536: {well_capacity_ul: 12,  pitch_mm: 2.25, a1_x: 11.0,  a1_y: 7.86}

reservoir:
  rows: 3
  columns: 5
  pitch_mm: 18.0
  capacity_ul: 60000       # per ordinary position
  wash_position: 1         # the wash liquid always goes here
  wash_capacity_ul: 1000000  # the wash position is fed from a bottle
  dead_volume_ul: 2000     # left behind in every used position
  # Standards, samples and controls of the layout stand in a 96 deep-well source plate
  # (positions 16-111), in the order a person fills it: highest standard in A1, then the
  # lower ones, blanks, samples, controls.  A trough would lose 2 mL of each.  The
  # 1-channel head draws from it, one well at a time.
  samples:
    slot: {deck: main, slot: source_plate}
    label: source plate
    rows: 8
    columns: 12
    pitch_mm: 9.0
    capacity_ul: 2000
    dead_volume_ul: 20

solution_waste_capacity_ul: 2000000

modules:
  heating_plate: {min_c: 4, max_c: 95, slot: {deck: main, slot: heating_plate}}
  shaker: {min_rpm: 100, max_rpm: 2000, heated: false, slot: {deck: main, slot: shaker}}
  reader:
    slot: {deck: analyzer, slot: plate_reader}
    modes: [absorbance, fluorescence, luminescence]
    absorbance_nm: {min: 230, max: 1000}
    # Monochromator optics of a multimode reader: excitation and emission 230-900 nm.
    fluorescence_nm: {min: 230, max: 900}
    # The reader's incubator: typical of a microplate reader (ambient + 4 to 45 °C).
    temperature_c: {min: 25, max: 45}

# Handling technique where a protocol is silent (never chemistry: a dispense volume, an
# incubation time or a read wavelength must be stated). The compiler lists every default
# it uses as an assumption beside the commands.
defaults:
  wash_volume_ul: {96: 300, 384: 80, 1536: 10}   # per well and cycle
  shake_rpm: 500                 # a "mix", "tap" or "shake" with no speed
  shake_duration_s: 30           # ... and no duration
  incubation_temperature: room temperature   # on the bench; a number (°C) uses the heating plate
  incubation_lid: cover-heated   # as-stated | cover-heated (above room temperature) | cover-all

# Nominal duration of each command (seconds), for run-time estimates. WAIT adds its own seconds.
durations_s:
  SELECT_4_CHANNEL: 2
  SELECT_1_CHANNEL: 2
  SELECT_HEAD: 2
  INSTALL: 4
  ASPIRATE: 3
  DISPENSE: 3
  MIX: 6
  EJECT: 3
  TRANS: 8
  CAP_OPEN: 6
  CAP_CLOSE: 6
  GET: 10
  PUT: 10
  TEMPPLATE_ON: 2
  TEMPPLATE_OFF: 1
  SHAKE_ON: 2
  SHAKE_OFF: 2
  WAIT: 0
  PAUSE: 0
  ANALYZER_OPEN: 5
  ANALYZER_START: 45
  ANALYZER_CLOSE: 5

# Overnight incubations are covered against evaporation when the text says nothing of a lid
# (the lid holder is on the deck); everything else of walk-away stays as the paper's robot.
walk_away:
  cover_after_s: 28800
