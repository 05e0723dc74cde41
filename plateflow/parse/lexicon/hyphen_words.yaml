# Words that follow a real hyphen in lab texts ("pre-coated", "HRP-labelled", "flat-bottom"):
# a line broken after such a hyphen keeps it ("well-" + "mixed" is "well-mixed").  Any other
# lower-case fragment that stands nowhere else in the text as a word of its own is the rest
# of a word a PDF broke at the line end ("incu-" + "bate" is "incubate"; parse/dehyphen.py).
keep:
  [based, free, coated, bound, labelled, labeled, linked, mixed, treated, specific,
   conjugated, fold, step, well, wells, plate, time, point, channel, bottom, bottomed, walled,
   like, dependent, independent, sensitive, stable, derived, containing, only, binding,
   activated, blocked, diluted, purified, reactive, acid, buffered, sealing, sealed, shaking,
   dried, frozen, thawed, made, ready, use, house, life, term, volume, speed, temperature,
   and, or, to, with, in, "on"]
