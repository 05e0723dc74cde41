# A liquid in the wells replaced by another in one clause: "Replace the medium with 100 µL
# of fresh medium", "the medium was removed and replaced with 100 µL ...", "exchange the
# supernatant for 50 µL PBS".  The old liquid goes out, then the stated volume goes in.

# verbs that replace (imperative, then past participle)
replace: [replace, exchange, substitute, swap]
replaced: [replaced, exchanged, substituted, swapped]
# the preposition before the new liquid
with: [with, for, by]
# an emptying verb that may stand before "and replaced" ("was aspirated and replaced with")
emptied: [removed, aspirated, discarded, taken off, withdrawn, decanted, flicked out]
# the liquid that leaves the wells: the head word of its noun phrase
old: [medium, media, supernatant, supernatants, buffer, solution, liquid, contents]
