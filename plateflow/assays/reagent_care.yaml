# Reagents that must not stand on the deck for the whole run: the robot loads them at a
# pause just before the step that first dispenses them (a console line, a pause in the
# run and a note in the bill of materials say so).  Lower case; a reagent matches when
# its name contains one of the words as a whole word (or its plural).
#
# light: light-sensitive chromogenic, fluorogenic and luminescent substrates.
light:
  - tmb
  - tetramethylbenzidine
  - substrate
  - opd
  - o-phenylenediamine
  - abts
  - pnpp
  - p-nitrophenyl
  - luminol
  - ecl
  - amplex
  - resazurin
  - alamar
  - alamarblue
  - dab
  - chromogen
  - chromogenic
  - quantablu
  - fluorogenic
# Cues in the user's preparation steps (MANUAL) that a reagent named in the same
# sentence must be kept cold or dark until its step.  "…" stands for a few words
# ("protect … from light": "protect the substrate from light").
cold_cues:
  - on ice
  - ice-cold
  - ice cold
  - keep … cold
  - kept cold
  - keep … chilled
  - kept chilled
  - keep … on ice
  - store … at 4 °c until
  - store … at 2-8 °c until
  - at 4 °c until
  - at 4°c until
  - at 4 c until
  - at 2-8 °c until
  - at 2-8°c until
  - at 2–8 °c until
  - in the fridge until
  - refrigerated until
  - cold until use
  - on a cold block
dark_cues:
  - protect … from light
  - keep … away from light
  - away from light
  - shield … from light
  - in the dark
  - light-sensitive
  - light sensitive
  - wrapped in foil
  - in foil
  - amber tube
