# How a wash fills the wells, said in a sentence after the wash: "Fill each well with 300 µL
# using a squirt bottle, manifold dispenser or automated washer", "Each cycle fills the wells
# with 350 µL", "fill the wells to the top with wash buffer" (plateflow/parse/wash_fills.py).
# Lower case.

# tools that fill wells only in a wash: a fill done with one is the wash's own
tools: [squirt bottle, wash bottle, manifold, manifold dispenser, multichannel manifold,
        autowasher, auto-washer, automated washer, automatic washer, plate washer,
        microplate washer, strip washer, washer, wash station]
# the verbs of such a fill
verbs: [fill, fills, filling, filled, top up, flood]
