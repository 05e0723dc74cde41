# A clock with "h" after it that opens a line is a time stamp ("10:40 h washed 3x") unless the
# words after it say what lasted that long ("01:30 h incubation at room temperature",
# "00:15 h Inkubation im Dunkeln", "0:30 h agitación"): then it is a duration
# (plateflow/parse/time_stamps.py, parse/durations.py). Word beginnings, any case.
lasting_words: [
  incubat, inkubat, incubac, incubaz, shak, schüttel, agitat, agitac, develop, entwickl,
  wait, warte, attend, espera, stand, rest, soak,
]
