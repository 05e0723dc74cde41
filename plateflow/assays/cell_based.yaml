id: cell_based
name: cell-based plate assay
recognise:
  cells: 2
  cell culture: 2
  seed: 1
  seeded: 2
  medium: 1
  media: 1
  confluent: 2
  viability: 2
  cytotoxicity: 2
  trypsin: 2
  adhesion: 2
layers: false
samples_added: false   # true: the protocol itself pipettes standards and samples into the plate
needs_read: true
checks: [read_needs_liquid, read_light, read_present, read_last, substrate_then_stop_or_read, substrate_develops, stop_read_no_empty, role_order, chemistry_wavelength,
         ranges, overnight_covered]
ranges:
  temperature_c: [2, 42]
  duration_s: [1, 604800]
  shake_rpm: [50, 1500]
