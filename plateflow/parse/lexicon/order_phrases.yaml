# An order phrase: "in the same order as the substrate was added", "following the sequence
# in which the TMB was pipetted", "in the same way as the samples were dispensed". It names
# the order (or manner) of an earlier addition, so the passive after it adds no liquid
# (plateflow/parse/subordinates.py). The phrase is "<opener> the [same] <noun>". Lower case.
openers: [in, following, using, keeping, with, maintaining, respecting, preserving, observing]
nouns: [order, sequence, way, manner, pattern, timing]
