# A step written as its action noun: "Removal of the medium from the wells", "Addition of
# 50 µL substrate to each well", "Dilution of the stock in buffer". The step is the noun's verb
# ("Remove the medium from the wells"); whether it is plate work is decided as for the verb.
nouns:
  addition: add
  additions: add
  removal: remove
  aspiration: aspirate
  dispensing: dispense
  dispensation: dispense
  distribution: distribute
  application: apply
  transfer: transfer
  transferring: transfer
  dilution: dilute
  dilutions: dilute
  preparation: prepare
  reconstitution: reconstitute
  loading: load
# "... back on the heater block for the addition of the inhibitor": the purpose names a step
# of its own after the placement. Only these nouns make such a purpose a step.
purpose_nouns:
  addition: add
  dispensing: dispense
  removal: remove
  aspiration: aspirate
# A wash said by its noun and its count, with no verb: "plate wash, 4 cycles with PBS-T",
# "Plate wash: 3 rounds, 300 uL", "4 cycles of plate washing" (a notebook's shorthand, a
# glossary's entry written out) is "Wash 4 times ...".
wash_nouns: [wash, washes, washing, plate wash, plate washing, rinse, rinses, rinsing,
  plate rinse]
count_nouns: [cycles, cycle, rounds, round, times, washes, passes, x]
