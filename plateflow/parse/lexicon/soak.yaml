# Soaking during a wash: the wash liquid stands in the wells for a time in each cycle
# before they are emptied ("soak 30 s", "let the wash buffer stand 1 min", "leave for
# 2 minutes between washes"). Lower case; a phrase matches across spaces or hyphens.
# verbs: a word that says the liquid stays; a duration must follow within a few words
# (or stand just before "soak").
verbs:
  - soak
  - soaks
  - soaking
  - soaked
  - soak time
  - soaking time
  - stand
  - standing
  - sit
  - sitting
  - remain
  - remaining
  - leave
  - leaving
  - rest
  - wait
  - waiting
  - dwell
  - dwell time
  - einweichen
  - einwirken
  - trempage
  - remojo
# wash: a sentence without a wash verb is a soak of the last wash only when it speaks
# of the washes or their liquid ("between washes", "the wash buffer", "each cycle") -
# "leave the plate 1 h after the final wash" is an incubation.
wash:
  - between washes
  - between each wash
  - between wash steps
  - between rinses
  - each wash
  - every wash
  - per wash
  - each rinse
  - every rinse
  - per rinse
  - rinse
  - rinses
  - washes
  - each cycle
  - per cycle
  - each wash cycle
  - each time
  - wash buffer
  - wash solution
  - washing buffer
  - washing solution
  - wash liquid
  - wash
  - before aspirating
  - before aspiration
  - before emptying
  - before removing
  - before decanting
