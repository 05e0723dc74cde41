id: indirect_elisa
name: indirect ELISA
recognise:
  indirect: 3
  primary antibody: 2
  secondary antibody: 2
  antigen: 1
  titer: 1
  titre: 1
  serum: 1
  elisa: 1
layers: true
samples_added: true   # true: the protocol itself pipettes standards and samples into the plate
needs_read: true
checks: [read_needs_liquid, read_light, incubation_present, read_present, read_last, binding_incubation, wash_between_layers, substrate_then_stop_or_read,
         substrate_develops,
         stop_read_no_empty, role_order, layer_order, substrate_enzyme, chemistry_wavelength, ranges, overnight_covered]
ranges:
  temperature_c: [2, 40]
  duration_s: [1, 259200]
  shake_rpm: [50, 1500]
