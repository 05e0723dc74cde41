id: homogeneous_immunoassay
name: no-wash (homogeneous) immunoassay
# Bead- or FRET-proximity immunoassays (AlphaLISA, AlphaScreen, HTRF, TR-FRET, LANCE): the
# binding partners are added and read in the same well with no wash, so the ELISA checks
# that want a wash between layers do not apply.
recognise:
  alphalisa: 5
  alphascreen: 5
  htrf: 5
  tr-fret: 5
  lance ultra: 4
  homogeneous: 3
  no-wash: 3
  no washes: 3
  no wash: 3
  acceptor beads: 2
  donor beads: 2
layers: false
samples_added: false  # (compound or enzyme plates as often as standards and samples)
needs_read: true
checks: [read_needs_liquid, read_light, incubation_present, read_present, read_last, role_order, ranges,
         overnight_covered]
ranges:
  temperature_c: [2, 42]
  duration_s: [1, 259200]
  shake_rpm: [50, 1500]
