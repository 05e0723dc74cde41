# Phrases that point at plate wells without naming them, lower case, one per line.
# A new way of saying it is a line here (with a test sentence), not a new pattern.
range_words:       # between two well names, a range: "B1 to G1" (also "-" and "–")
  - to
  - through
  - at               # es "pocillos B1 a G1", fr "puits B1 à G1": the tables read a/à as "at"
  - hasta            # es "B1 hasta G1"
  - bis              # de "Vertiefungen B1 bis G1"
same_wells:        # the wells the previous step aimed at
  - the same wells
  - the same well
  - same wells
  - these wells
  - those wells
  - these same wells
  - the same columns
  - the same column
  - the same rows
  - the same row
  - each of these wells
  - the wells above
  - the wells just filled
  - dieselben vertiefungen
  - denselben vertiefungen
  - les mêmes puits
  - ces puits
  - los mismos pocillos
  - estos pocillos
remaining_wells:   # every well of the plate that no earlier step named
  - the remaining wells
  - remaining wells
  - all remaining wells
  - all other wells
  - the other wells
  - the rest of the wells
  - the rest of the plate
  - every other well
  - restlichen vertiefungen
  - übrigen vertiefungen
  - puits restants
  - autres puits
  - pocillos restantes
  - demás pocillos
edge_wells:        # the outer ring of the plate (first and last row and column)
  - outer wells
  - the outer wells
  - outermost wells
  - edge wells
  - the edge wells
  - perimeter wells
  - border wells
  - wells on the edge
  - wells around the edge
  - the plate edge
# What a sentence whose subject is wells says they hold, with no volume ("Perimeter wells
# contain water only", "Column 12 holds medium alone", "Edge wells: PBS only"): listed as
# plate setup for the person, with a warning (parse/well_states.py).
content_states:
  [contain, contains, hold, holds, receive, receives, get, gets, have, has, only, alone,
   remain, remains, stay, stays, "left empty", "left blank", "filled with", "are for",
   "is for", "reserved for", "used for"]
# Verbs that say where a liquid sits on the plate, the liquid first ("Purified His-GFP goes in
# column 1 as the standard", "Standards go in row A", "the blank belongs in H12"): with no volume
# a statement of the layout for the person, listed as plate setup (parse/well_states.py).
placing_verbs: [goes, go, went, belongs, belong, sits, sit, "is placed", "are placed", "is put",
  "are put", "is loaded", "are loaded"]
