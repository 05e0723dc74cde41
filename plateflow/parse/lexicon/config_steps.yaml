# A run configuration's list of steps (YAML or JSON: "steps:" then "- dispense: {what: X,
# vol: 100, wells: A1:H11}", or "- {op: wash, cycles: 3}"): the keys a config uses for a step's
# kind and its parameters. parse/config_steps.py writes each such step as the English sentence
# the readers know. Lower case; a key matches with "-", "_" and spaces read alike.
#
# ops: the English verb that a step kind's key (or its "op:" value) is written as
ops:
  Add: [dispense, add, pipette, pipet, transfer_in, fill, addition]
  Wash: [wash, washes, rinse]
  Aspirate: [aspirate, remove, empty, decant]
  Incubate: [incubate, incubation, wait, delay, hold, pause_timed]
  Shake: [shake, mix_plate, orbital_shake, shaking]
  Read: [read, measure, readout, measurement]
# op_keys: the key that names the kind when an item is one flat mapping ("- op: dispense")
op_keys: [op, action, step, type, command, do]
# the keys of each parameter; a unit key's value is a bare number in that unit
reagent: [what, reagent, liquid, name, solution, fluid, material, substance, source, buffer]
wells: [wells, well, target, targets, dest, destination, to, columns, rows, region]
volume:
  µL: [vol, volume, volume_ul, vol_ul, ul, uL, microliters, microlitres]
  mL: [volume_ml, vol_ml, ml]
temperature: [temp, temperature, temp_c, temperature_c, celsius, at]
duration:
  "": [time, duration, for, length]
  s: [secs, sec, seconds, s, time_s, duration_s, seconds_]
  min: [mins, min, minutes, time_min, duration_min]
  h: [hours, hour, hrs, h, time_h, duration_h]
speed: [rpm, speed, speed_rpm, shake_rpm]
repeats: [cycles, repeats, times, n, count, rounds, washes, reps]
mode: [mode, kind, detection, read_mode]
wavelength: [wavelength, wl, nm, abs, absorbance, wavelength_nm, lambda]
reference: [ref, reference, reference_nm, ref_nm]
excitation: [ex, excitation, ex_nm, excitation_nm]
emission: [em, emission, em_nm, emission_nm]
# note: a remark that qualifies the step ("note: keep dark"); it is written after the step
note: [note, notes, comment, remark, remarks, condition, conditions]
