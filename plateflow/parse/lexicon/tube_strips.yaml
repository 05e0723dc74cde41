# A strip of tubes is a tube, not a strip of plate wells (plateflow/parse/tube_strips.py).
# Phrases that name one (lower case; "strip" or "strips" is the word the stage reads):
tube_strips: [pcr strip, pcr strips, pcr 8-strip, pcr 8-strips, 8-strip, 8-strips, 8-tube strip,
  8-tube strips, tube strip, tube strips, strip tube, strip tubes, pcr strip tube, pcr strip tubes,
  0.2 ml strip, 0.2 ml strips, 0.2 ml pcr strip, 0.2 ml pcr strips]
# Words that name a strip of plate wells: a text with one of them keeps its bare "strips" as
# plate strips (only the phrases above are tubes there).
plate_strips: [strip plate, strip well, strip wells, stripwell, microwell strip, microwell strips,
  elisa strip, elisa strips, plate strip, plate strips, well strip, well strips, coated strip,
  coated strips, strip holder, strip frame, frame]
