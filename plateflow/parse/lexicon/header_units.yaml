# The unit a step table's column header carries, for the bare numbers in its cells
# (plateflow/parse/header_units.py): "VOL_UL | 10", "Volume (µL) | 50", "Time [min] | 15",
# "SHAKE_RPM | 500". The unit closes the header, after "_", a space or in brackets.
# Each unit (as the parser writes it) with the header spellings that mean it, lower case.
µL: [ul, µl, μl, microliters, microlitres, microliter, microlitre]
mL: [ml]
min: [min, mins, minutes]
s: [s, sec, secs, seconds]
h: [h, hr, hrs, hours]
°C: [c, °c, degc, deg c, celsius]
rpm: [rpm]
nm: [nm]
