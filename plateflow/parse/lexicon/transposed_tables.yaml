# A step table written on its side: the header row names the steps ("Step 1 | Step 2 | ..."),
# and each later row is one field of every step ("What", "Volume", "Time", "Where" ...), so a
# step is a COLUMN (parse/transposed_tables.py). A header cell is one of `step_words` with its
# number ("Step 1", "stage 2", "Schritt 3", "#4" is none): only such a header turns the table.
step_words: [step, stage, phase, schritt, étape, etape, paso, passo, stap, fase]
