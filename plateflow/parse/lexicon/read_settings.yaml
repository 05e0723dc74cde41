# Reader settings a read step cannot hold (plateflow's ReadStep has mode and wavelengths only):
# they are kept as a warning on the read, so the person sets them on the reader, never dropped.
# Lower case; a phrase matches across spaces or hyphens. A setting whose word takes a number
# ("gain 60", "50 flashes") keeps the number beside it.
phrases:
  - bottom read
  - bottom reading
  - read from the bottom
  - read from below
  - top read
  - top reading
  - read from the top
  - bottom optics
  - top optics
  - well scan
  - area scan
  - orbital averaging
  - optimal gain
  - auto gain
  - autogain
  - automatic gain
numbered:        # a word with its number, either order: "gain 60", "gain: 100", "25 flashes"
  - gain
  - flashes
  - flashes per well
  - integration time
  - settle time
  - z-height
  - focal height
  - bandwidth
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
