# A count that a reference to an earlier wash restates: "Repeat the wash as in step 12 (4
# washes of 300 uL)" is that wash once more, not four copies of it
# (plateflow/parse/restated_counts.py). Lower case.
#
# wash_count_nouns: the noun of a count of washes ("4 washes", "three wash cycles"); a count
# of runs ("3 times", "twice") still repeats the named step.
wash_count_nouns: [
  washes, washings, rinses, rinsings, cycles, wash cycles, rinse cycles, wash steps,
  washing steps, washing cycles,
]
