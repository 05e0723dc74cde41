# Phrases that say a dispense takes each well's own liquid from the plate layout
# (DispenseStep.from_layout): "add 100 µL compound dilutions to B2-G11 per map",
# "pipette the samples according to the plate map". Lower case; a phrase matches across
# spaces or hyphens; "the", "plate" and "our" may stand before the map word.
# map: the phrase always means the layout's liquids, whatever the liquid is called.
map_lead:        # words before the map noun
  - per
  - as per
  - according to
  - following
  - as laid out in
  - as shown in
  - as shown on
  - as given in
  - as defined in
  - as in
  - as on
  - by
  - using
map_noun:
  - map
  - plate map
  - layout
  - plate layout
  - plate plan
  - pipetting scheme
  - pipetting plan
  - plate scheme
  - plate diagram
  - well map
  - layout file
standalone:      # the whole phrase, no noun after it
  - as laid out
  - as mapped
  - as planned on the map
# wells: "into the designated wells": each well's own liquid, unless the liquid is an assay
# reagent from a reservoir ("50 µL substrate to the designated wells" stays one trough).
wells:
  - designated wells
  - assigned wells
  - their wells
  - their own wells
  - their designated wells
  - their assigned wells
  - respective designated wells
  # a liquid per row or per well in the text's words: "each serum to column 1 of its row"
  - its row
  - its own row
  - its well
  - its own well
  - its column
  - its own column
  - their rows
  - their own rows
  - their columns
