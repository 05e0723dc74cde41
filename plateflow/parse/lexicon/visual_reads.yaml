# "Read by tilting the plate", "read the titre by eye", "score the wells visually": a reading
# the person makes by looking, with no plate reader. Such a "read" is bench work (listed for
# the reader, no read step); a stated wavelength still makes it the reader's. Lower case; a
# phrase matches across spaces or hyphens, anywhere in the read's clause.
phrases:
  - by eye
  - by-eye
  - naked eye
  - visually
  - visual inspection
  - by inspection
  - by tilting
  - tilting the plate
  - tilt the plate
  - under a microscope
  - under the microscope
  - against a white background
  - against a light box
  - on a light box
