# "Fill in the plate map in your lab book", "fill out the sample sheet", "complete the
# worksheet": what a "fill" verb can fill that is paper or a file, not wells. Such a clause
# moves no liquid; it is bench work for the reader (a stated volume still makes it a
# dispense). Lower case; a phrase matches across spaces or hyphens, after "in"/"out", an
# article or a possessive and up to two other words ("in your own plate map").
objects:
  - plate map
  - plate layout
  - map
  - layout
  - form
  - forms
  - sheet
  - worksheet
  - spreadsheet
  - template
  - table
  - chart
  - log
  - logbook
  - lab book
  - notebook
  - eln
  - record
  - records
  - report
  - questionnaire
  - checklist
  - label
  - labels
