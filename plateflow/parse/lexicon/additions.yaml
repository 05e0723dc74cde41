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
