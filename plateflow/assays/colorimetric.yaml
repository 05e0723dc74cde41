id: colorimetric
name: other endpoint colorimetric assay
recognise:
  lowry: 4
  colorimetric: 3
  absorbance: 1
  optical density: 1
  crystal violet: 2
  chromogenic: 3
  endotoxin: 3
layers: false
samples_added: true   # true: the protocol itself pipettes standards and samples into the plate
needs_read: true
checks: [read_needs_liquid, read_light, read_present, read_last, substrate_then_stop_or_read, substrate_develops, stop_read_no_empty, role_order, chemistry_wavelength,
         ranges, overnight_covered]
ranges:
  temperature_c: [2, 65]
  duration_s: [1, 259200]
  shake_rpm: [50, 1500]
