# Reader settings beside a read. Those a ReadStep holds (model/reader_settings.py) are read
# into its fields (`held`); the others stay one warning on the read, so the person sets them on
# the reader, never dropped without a word.
# Lower case; a phrase matches across spaces or hyphens. A setting whose word takes a number
# ("gain 60", "50 flashes") keeps the number beside it.
phrases:        # settings no field holds: a warning names them
  - well scan
  - area scan
  - orbital averaging
  - top and bottom read     # both sides: the person picks, no field says it
  - top and bottom reading
  - top and bottom optics
numbered:        # a word with its number, either order: "settle time 50 ms", "z-height 7"
  - settle time
  - z-height
  - focal height
  - bandwidth
microseconds:    # a time-resolved read's timings, only with a µs time ("delay 50 µs", "60 µs lag")
  - delay
  - lag time
  - lag
  - time window
  - window
held:            # settings a read holds in its own fields
  bottom:        # read_from = bottom ("from the bottom of the well(s)" is pipetting, not optics)
    - bottom read
    - bottom reading
    - bottom read mode
    - bottom optics
    - read from the bottom
    - reading from the bottom
    - read through the bottom
    - through the plate bottom
    - from the bottom
    - from below
  top:
    - top read
    - top reading
    - top read mode
    - top optics
    - read from the top
    - reading from the top
    - from the top
    - from above
  auto_gain:     # gain = auto
    - optimal gain
    - optimum gain
    - auto gain
    - autogain
    - automatic gain
  gain:          # numbered: "gain 80", "gain: 100", "a gain of 120"
    - gain
  flashes:       # numbered: "50 flashes", "flashes: 25", "number of flashes 10"
    - flashes
    - flashes per well
    - number of flashes
  integration_s: # numbered, with its unit (s, ms, µs); without one it stays a warning
    - integration time
    - integration
    - integration period
# labels: a line that opens with one of these and a colon lists the reader's settings for the
# read a step gives elsewhere ("Reader settings requested: luminescence, integration 0.5 s,
# plate read top"): it is a note, no read of its own
labels:
  - reader settings
  - plate reader settings
  - reader setup
  - instrument settings
  - read settings
  - readout settings
  - detection settings
  - measurement settings
  - settings requested
  - requested settings
