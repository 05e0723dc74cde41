# Liquids that are added to wells of layout roles as a buffer, not as those wells' own
# liquid ("10 µL matrix solution to the standard and control wells"), lower case; a
# phrase matches across spaces. A new buffer word is a line here (with a test sentence).
buffer_like:
  - buffer
  - buffers
  - diluent
  - diluents
  - matrix
  - matrices
  - serum matrix
  - medium
  - media
  - water
  - saline
  - pbs
  - tbs
  - sheath fluid
# Words for the blank wells besides the roles' own ("background" wells are the blanks).
blank_words:
  - background
  - backgrounds
  - zero standard
  - "0 standard"
# Words that put a buffer on top of what role wells already hold ("Blank well add additional
# 30 uL buffer", "a further 50 µL diluent to the blank wells"): even for the blanks alone the
# buffer is then an addition from a reservoir, not the blanks' own liquid a second time.
top_up: [additional, extra, further, another, more, top up, topped up, top-up]
