# An incubation told as the one before it going on: "the cells were incubated for a further
# 48 h", "incubate for another 30 min", "plates were returned to the incubator for 3-4 h".
# With no temperature of its own it keeps the temperature (and atmosphere) of the last
# incubation that had one.  Lower case; matched as whole words.

# a word before the duration that says the wait goes on ("a further 48 h")
more: [further, another, additional, extra]
# phrases that put the plate back where it waited before
back: [returned to the incubator, return to the incubator, returned to the 37 °C incubator,
       put back in the incubator, put back into the incubator, placed back in the incubator,
       back into the incubator, back in the incubator, back to the incubator,
       continued incubation, continue the incubation, continue incubating, continue to incubate,
       incubation was continued, incubation continued]
