# A step said as its start ("..., then the script starts the kinetic read: 460 nm", "...; the
# reader begins the measurement", "..., then start the read") (plateflow/parse/started_steps.py):
# a starting verb and the step's noun. Lower case.
start_verbs: [start, starts, begin, begins, launch, launches, initiate, initiates, trigger,
  triggers, kick off, kicks off, fire off, fires off]
step_nouns: [read, reads, reading, readings, measurement, measurements, kinetic, kinetics, scan,
  scans, kinetic read, kinetic run]
