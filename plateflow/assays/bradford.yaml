id: bradford
name: Bradford protein assay
recognise:
  bradford: 5
  coomassie: 4
  dye reagent: 2
  protein assay: 1
layers: false
samples_added: true   # true: the protocol itself pipettes standards and samples into the plate
needs_read: true
checks: [read_needs_liquid, read_light, read_present, read_last, chemistry_wavelength, ranges, overnight_covered]
ranges:
  temperature_c: [15, 30]
  duration_s: [1, 7200]
  shake_rpm: [50, 1500]
