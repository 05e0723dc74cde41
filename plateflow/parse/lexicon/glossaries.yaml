# A glossary or a list of abbreviations in the text ("Glossary", "Abbreviations used:",
# "Key to abbreviations"), at its end or its start: each entry is a term and what it stands
# for ("WB xN   wash N times with wash buffer", "CB = coating buffer, pH 9.6", "o/n: overnight,
# here 16-18 h"). parse/glossaries.py writes each term out where the steps use it and takes
# the glossary's lines out of the procedure. Lower case; a heading is matched whole.
headings: [glossary, abbreviations, abbreviations used, list of abbreviations,
  key to abbreviations, acronyms, abbreviations and definitions, definitions, legend,
  abkürzungen, abréviations, abreviaturas, abbreviazioni, glossar, glossaire, glosario]
# the count placeholder a term may carry ("WB xN", "Wn"): the definition says it again
counts: [n, "#"]
