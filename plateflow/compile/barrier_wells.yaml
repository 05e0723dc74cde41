# Wells a run fills as an evaporation barrier (a "moat"): the plate's outer ring, filled with a
# plain liquid and nothing else, so that the assay wells inside lose less to evaporation.
# They are not assay wells: no later reagent, wash or removal reaches them (compile/barrier.py).
# Lower case; a liquid matches as a whole word of the dispensed reagent's name.
liquids:
  - water
  - pbs
  - dpbs
  - saline
  - hbss
  - medium
  - media
  - culture medium
  - buffer
# A fill of part of the ring is a barrier when its sentence says what for; the whole ring (or
# at least this fraction of it) is one by where it goes.
purpose_words:
  - evaporation
  - edge effect
  - edge effects
  - edge-effect
  - humidity
  - moat
  - barrier
ring_fraction: 0.5
