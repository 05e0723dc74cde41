# Incubations that need a cell-culture incubator, not the deck's heating plate or
# temperature module: a CO2 atmosphere or humidity the deck cannot give.  The compiler
# turns such an incubation into a pause that sends the plate to the incubator and back.
# Lower case phrases, matched as whole words; "…" stands for up to 30 characters.
#
# atmosphere: a gas the incubation is under ("5% CO2", "CO₂ atmosphere").
atmosphere:
  - co2
  - co₂
  - co 2
  - carbon dioxide
# incubator: names of the instrument itself.
incubator:
  - co2 incubator
  - humidified incubator
  - humidified atmosphere
  - humid atmosphere
  - humidified chamber
  - tissue-culture incubator
  - tissue culture incubator
  - cell-culture incubator
  - cell culture incubator
  - tc incubator
  - cell incubator
# bare: the word alone ("return the plate to the incubator"). It is the cell-culture
# incubator only in a cell assay (cells on the plate, or a CO2 step before it); elsewhere
# the compiler keeps it an ordinary incubation on the deck (compile/incubator.py).
bare:
  - incubator
