# What the plate holds before the run: sentences that say a person already put something
# in the wells (parse/plate_start.py). Phrases are lower case English: other languages reach
# them through languages_*.yaml. Longer phrases win over their words.

# What is seeded and stays on the well bottom when the medium is taken off.
cells: [cells, cell, monolayers, monolayer, spheroids, organoids, cell culture, cultures]

# Seeding verbs: "cells were seeded / plated / grown".
seed_verbs: [seeded, plated, grown, cultured, cultivated, sown, seed, plate, grow, culture]

# A materials list's label for what the plate holds: "Cells: HeLa, 80 % confluent, in a black
# 96-well plate" (a start only where the same line names the plate).
cell_labels: [cells, cell, cell line, cell lines, cell type, culture, cultures, monolayers]

# Work done before this protocol starts.
prior: [the day before, the previous day, the night before, the previous night, the day prior,
        one day before, a day before, a day earlier, the evening before, the week before,
        days before, overnight before, yesterday, beforehand, in advance, previously, earlier,
        already, prior to the assay, prior to treatment, prior to the experiment, on day 0,
        before the run, before the assay, at the start, day -1, day −1, day –1, on day -1]

# Past passive: "were seeded", "have been plated" is work already done.
past_passive: [were, was, have been, has been, had been]

# Cells said to stand in a volume ("cells are in 100 µL medium per well", "the HeLa sit in
# 90 µL of DMEM", "cells are growing in 100 µL per well"): what each well holds before the
# run, with the cells, a state verb and its volume.
cell_states: [are in, is in, sit in, sits in, are sitting in, are growing in, grow in,
              stand in, are kept in, are already in, remain in, are covered by, are under]

# A sentence that describes what the plate holds ("the plate already contains cells").
state_verbs: [contains, contain, containing, holds, hold, holding]

# The reader (or writer) as the owner of cells already in the plate, in an answer or a note
# to a colleague: "You said you have cells in 100 µL medium per well in a white plate", "we've
# got HeLa in 100 µL per well in a 96-well plate". A start only with cells, a volume and a plate.
owner_states: [you have, you've got, you already have, you now have, we have, we've got,
               i have, i've got]

# Liquids cells grow in; "medium" is the name when the text gives a volume and no medium.
media: [complete growth medium, complete culture medium, complete medium, growth medium,
        culture medium, assay medium, fresh medium, medium, media, dmem, rpmi-1640, rpmi 1640,
        rpmi, opti-mem, mem, f-12, f12]

# A plate that comes coated (or coated and blocked) before the run.
coated: [pre-coated, precoated, pre coated, pre-blocked, preblocked, coated and blocked,
         has been coated, have been coated, already coated]

# A plain past tense is a start only with a word of the prior list: a methods section tells
# its own steps in the past tense ("plates were coated overnight with 100 µL of antibody").
# A notebook drops the verb: "Plate coated yesterday (cap Ab 2 ug/ml, 100 ul/w)".
coated_past: [were coated, was coated, plate coated, plates coated]

# A kit insert's present tense describes the plate it ships: "The plate is coated with goat
# anti-mouse IgG", "The wells are coated with a capture antibody". A start only where the
# clause gives no volume and no time (a methods text may say its own coating that way:
# "the plate is coated with 100 µL of antibody overnight").
coated_present: [is coated, are coated, comes coated, come coated, is supplied coated,
                 are supplied coated]

# A person pipettes into the plate before the robot runs.
# A plate that comes to the run holding a volume ("Plate arrives with 100 µL medium per well",
# "the plates come with 50 µL of cells in each well"): its start, whatever the tense.
# The verb comes before "with" and a number: "the kit comes with a plate" is no start.
arrives: [arrives, arrive, arrived, comes, come, is delivered, are delivered, ships,
          is shipped, are shipped]
by_hand: [by hand, manually]
before_run: [before the run, before starting the run, before starting the robot,
             before the robot starts, before placing the plate on the deck,
             before loading the plate, before starting the program]
