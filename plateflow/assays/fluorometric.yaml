id: fluorometric
name: fluorometric assay
recognise:
  fluorometric: 4
  fluorescence: 2
  fluorescent: 2
  excitation: 2
  emission: 2
  fluorogenic: 3
  amplex: 2
  resorufin: 2
layers: false
samples_added: false   # true: the protocol itself pipettes standards and samples into the plate
needs_read: true
checks: [read_needs_liquid, read_light, read_present, read_last, substrate_then_stop_or_read, substrate_develops, stop_read_no_empty, role_order, ranges,
         overnight_covered]
ranges:
  temperature_c: [2, 42]
  duration_s: [1, 259200]
  shake_rpm: [50, 1500]
