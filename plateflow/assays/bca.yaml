id: bca
name: BCA protein assay
recognise:
  bca: 5
  bicinchoninic: 5
  working reagent: 1
  protein assay: 1
layers: false
samples_added: true   # true: the protocol itself pipettes standards and samples into the plate
needs_read: true
checks: [read_needs_liquid, read_light, incubation_present, read_present, read_last, chemistry_wavelength, ranges, overnight_covered]
ranges:
  temperature_c: [15, 65]
  duration_s: [1, 14400]
  shake_rpm: [50, 1500]
