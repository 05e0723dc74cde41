id: luminescent
name: luminescent assay
recognise:
  luminescence: 3
  luminescent: 3
  chemiluminescent: 3
  luciferase: 3
  luminometer: 3
  glo: 1
  rlu: 2
layers: false
samples_added: false   # true: the protocol itself pipettes standards and samples into the plate
needs_read: true
checks: [read_needs_liquid, read_light, read_present, read_last, substrate_then_stop_or_read, substrate_develops, stop_read_no_empty, role_order, ranges,
         overnight_covered]
ranges:
  temperature_c: [2, 42]
  duration_s: [1, 259200]
  shake_rpm: [50, 1500]
