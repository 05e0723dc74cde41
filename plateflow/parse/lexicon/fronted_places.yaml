# A place said before a line's liquid (plateflow/parse/fronted_places.py, lead_times.py).
# Lower case.
#
# A destination fronted before the liquid: "Into columns 3-24, 10 uL of X was dispensed",
# "Into E2-G2 (max release), 10 uL lysis buffer, 37 C". The place stays in the clause, where
# its wells are read; the liquid is what follows it.
# place_openers: the preposition that opens the place.
place_openers: [in, into, to, onto]
# place_quantifiers: a word that may follow it ("To all assay wells, ...").
place_quantifiers: [the, all, each, every, all the, both]
# place_nouns: the place's head noun ("columns 3-24", "the blank wells").
place_nouns: [well, wells, column, columns, col, cols, row, rows, plate, plates, lane, lanes]

# A lead time opening a terse line: "45 min before harvest: 10 uL lysis buffer into E2-G2",
# "1 h prior to the spin, 20 uL Triton X-100 into H10-H12". It says when the line is done;
# the line after it is read as written.
# lead_words: what says the time comes before an event.
lead_words: [before, prior to, ahead of, in advance of]
# lead_approximations: a word that may stand before the time ("about 30 min before ...").
lead_approximations: [about, approx, approx., approximately, ca., "~", roughly, around]

# A condition said before a verbless line's volume: "In the dark, 100 uL TMB per well, 15 min",
# "On ice, 20 uL lysis buffer per well" (a temperature alone counts too: "At 37 °C, ..."). It
# names no liquid; it holds for the wait the line gives (plateflow/parse/fronted_places.py).
fronted_conditions: [in the dark, in darkness, in the dark room, protected from light,
  away from light, shielded from light, under foil, covered, on ice, on the bench,
  at room temperature, at room temp, at rt, at ambient temperature, in the cold room,
  in the hood, working quickly, quickly, fast]
