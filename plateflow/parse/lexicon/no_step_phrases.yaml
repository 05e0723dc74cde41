# Verbless clauses whose words say something other than a step (plateflow/parse/
# no_step_clauses.py). Lower case.

# A hurry said as a comparison ("200 uL buffer into all wells, as fast as you can", "as
# quickly as possible"): how the step is done, with a "can" that is no modal statement. The
# phrase is "as <speed> as <tail>".
hurry_speeds: [fast, quick, quickly, rapidly, swiftly, soon, promptly, fast and evenly]
hurry_tails: [you can, we can, one can, possible, you are able, practical, practicable]

# A time that bounds the data of an analysis ("slope from 5-25 min, linear part only", "rate
# from the first 10 min", "fit over 3-12 min"): which reads are used, no wait of the plate.
# Word beginnings.
analysis_words: [
  slope, linear part, linear range, linear portion, linear phase, linear region, fit,
  regression, initial rate, rate from, rate over, rate between, vmax, v0, auc,
  area under, integrat, analy, evaluat, calculat, comput,
]

# A time the text saw in its data ("lag ~1 min in all wells", "plateau after 8 min", "signal
# half-life about 2 h", "rates nonlinear after 2 min"): an observation of the run, no wait.
# Word beginnings, as above.
observed_words: [
  lag, onset, plateau, half-life, half life, t1/2, t½, peak, peaked, saturat, nonlinear,
  non-linear, went flat, levelled off, leveled off,
]

# How a tip dispenses, said with the verb and no liquid ("dispense without touching the
# liquid", "dispense at the top of the well", "pipette above the meniscus"): the technique of
# the addition already written, no step (no_step_clauses.py, only_manner; besides the
# manner words there: "gently", "down the well wall").
tip_positions: [
  without touching the liquid, without touching the liquid surface, without touching the
  meniscus, without touching the well contents, without touching the wells, above the liquid,
  above the liquid surface, above the meniscus, at the top of the well, at the top of the
  wells, near the top of the well, at the well top, into the air gap, from the top,
  as a free jet, contact-free, non-contact, without contact, with a touch-off, with touch-off,
  then touch off, touching off on the well wall,
]
