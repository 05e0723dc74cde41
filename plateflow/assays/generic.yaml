id: generic
name: plate assay (family not recognised)
recognise: {}
layers: false
samples_added: false   # true: the protocol itself pipettes standards and samples into the plate
needs_read: false
checks: [read_needs_liquid, read_light, read_last, stop_read_no_empty, role_order, chemistry_wavelength, ranges, overnight_covered]
ranges:
  temperature_c: [-20, 100]
  duration_s: [1, 604800]
  shake_rpm: [10, 3000]
