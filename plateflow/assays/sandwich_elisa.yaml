id: sandwich_elisa
name: sandwich ELISA
# Words that point to this family, with a weight each; the family with the highest sum wins.
recognise:
  sandwich: 3
  capture antibody: 3
  detection antibody: 2
  biotinylated: 1
  streptavidin: 1
  elisa: 1
  pre-coated: 1
  precoated: 1
  # kit names that say immunoassay without 'ELISA' ("human VEGF immunoassay", "enzyme-linked
  # immunosorbent assay"): the binding layers and their washes are the same
  immunoassay: 2
  immunosorbent: 2
layers: true          # binding layers separated by washes (ELISA-like)
samples_added: true   # true: the protocol itself pipettes standards and samples into the plate
needs_read: true
checks: [read_needs_liquid, read_light, incubation_present, read_present, read_last, binding_incubation, wash_between_layers, substrate_then_stop_or_read,
         substrate_develops,
         stop_read_no_empty, role_order, layer_order, substrate_enzyme, chemistry_wavelength, ranges, overnight_covered]
ranges:
  temperature_c: [2, 40]
  duration_s: [1, 259200]
  shake_rpm: [50, 1500]
