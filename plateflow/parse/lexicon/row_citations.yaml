# A step that takes its volume from a labelled row of a pipetting table ("Add the medium
# (Table 2, line A)", "volume: see row C of the scheme"), the table given later as text
# ("Line A - Glucose-free medium ...... 80 ul"): the words a table's row is labelled by
# (parse/row_citations.py). Lower case.
row_words: [line, row, item, entry, position, zeile, ligne, fila, riga, regel, rad]
