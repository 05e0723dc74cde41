# A plate's colour, for the labware the robot scripts load and the deck map the user reads.
#
# Fluorescence is read in black plates (no light through the walls, low background),
# luminescence in white ones (the walls reflect the little light there is), absorbance in
# clear ones. A protocol or layout that names the plate's colour ("a black 96-well plate",
# "white opaque microplates", "black-walled, clear-bottom plate") decides; otherwise the
# run's reads do. A new way of saying a colour is a word here, with a test sentence.
# The first colour found decides, in this order ("black clear-bottom plate" is black).
colours:
  black: [black, black-walled, black-wall, black walled]
  white: [white, white-walled, white-wall, white walled, opaque white]
  clear: [clear, transparent, clear-walled]
# Words that make the colour word a plate's: it must stand within a few words before one.
nouns: [plate, plates, microplate, microplates, well plate, wellplate]
# Words allowed between the colour and the noun ("black 96-well clear-bottom plate").
between_words: 4
# The read mode that implies a colour when the text names none.
by_read:
  fluorescence: black
  luminescence: white
