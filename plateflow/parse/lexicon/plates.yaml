# Words that give a plate its role when a protocol works in more than one plate.
# Lower case; a word (or two) standing before "plate" or "block": "the dilution plate",
# "a 96-well polypropylene plate", "the deep-well block". A new way of naming a plate's
# role is a word here (with a test sentence), not a new pattern.
#
# preparation: liquids are made ready there (dilutions, mixing, pre-incubation) and then
#   moved into the assay plate; the work in it is manual preparation, the move is the
#   dispense of the assay plate.
preparation:
  - dilution
  - dilutions
  - serial dilution
  - preparation
  - prep
  - intermediate
  - mother
  - master
  - source
  - sample
  - samples
  - compound
  - mixing
  - pre-incubation
  - preincubation
  - pre incubation
  - neutralization
  - neutralisation
  - polypropylene
  - pp
  - low-binding
  - low binding
  # a plate of cells whose supernatant or lysate is moved into the assay plate (LDH,
  # cytokine release): a preparation plate only when liquid leaves it and it is never read
  - cell
  - cells
  - culture
  - cell culture
  - cell-culture
  - tissue culture
  - tc
  - treatment
  - stimulation
# (a "deep-well block" or "dilution block" is a preparation plate too: the noun "block"
# counts as a plate only after such words, "Block the plate" is the verb)
# assay: the plate the assay runs in (coated, washed, developed, read).
assay:
  - assay
  - elisa
  - reaction
  - black
  - white
  - coated
  - antibody-coated
  - pre-coated
  - precoated
  - capture
  - test
  - detection
  - maxisorp
  - immuno
  - high-binding
  - high binding
  # a plate that only takes the mixture to be read ("a clear 96-well read plate")
  - read
  - reading
  - readout
  - read-out
  - measurement
  - measuring
# holders of reagents or waste, not a place of assay work ("the REAGENTS plate").
other:
  - reagent
  - reagents
  - waste
  - tip
  - tips
# Words between the name and "plate" that say only its format: "the Costar 96 well strip
# plate" is the Costar plate.
format:
  - "96"
  - "384"
  - "48"
  - "24"
  - "12"
  - "6"
  - well
  - wells
  - 96-well
  - 384-well
  - 48-well
  - 24-well
  - strip
  - flat
  - flat-bottom
  - flat-bottomed
  - bottom
  - round
  - round-bottom
  - u-bottom
  - v-bottom
  - clear
  - transparent
  - sterile
  - new
  - fresh
  - clean
  - empty
  - second
  - first
  - microtiter
  - microtitre
  - micro
  - titer
  - titre
  - 2ml
  - 2-ml
  - deep
  - deep-well
  - deepwell
# Words before "plate" (among the format words) that make it another plate than the one in
# use: "transfer 80 µL of each well into a fresh flat-bottom plate".
fresh:
  - new
  - fresh
  - second
  - another
  - clean
  - empty
# A plate noun followed by one of these is an instrument, not a plate ("plate reader").
instrument_after:
  - reader
  - readers
  - washer
  - washers
  - shaker
  - shakers
  - sealer
  - sealers
  - lid
  - lids
  - holder
  - adapter
  - adaptor
  - carrier
  - map
  - layout
  - icon
  - cover
  - covers
  - sealing
  - seal
  - seals
  - hotel
  - stacker
# Words that are no name of a plate even when written with a capital ("Invert plate").
not_a_name:
  - the
  - a
  - an
  - this
  - that
  - these
  - those
  - each
  - every
  - same
  - other
  - one
  - your
  - our
  - its
  - their
  - per
  - whole
  - full
  - entire
  - heating
  - heated
  - hot
  - cold
  - cooling
  - plate
  - microplate
# Words of a move's destination that name no wells of their own: "into the matching wells of
# a fresh assay plate", "to the corresponding wells": each well of the layout gets the
# liquid of its own well in the preparation plate (the other words are plate words above).
generic_destination:
  - to
  - into
  - onto
  - in
  - of
  - "on"  # (quoted: YAML reads a bare on as true)
  - the
  - a
  - an
  - each
  - every
  - all
  - well
  - wells
  - matching
  - corresponding
  - respective
  - same
  - equivalent
  - identical
  - position
  - positions
  - fresh
  - new
  - clean
  - empty
  - plate
  - plates
# Plates whose wells each hold their own material (cells grown and treated well by well):
# moved into the assay plate, replicate wells are different samples, while the run takes
# each layout liquid from one source; the step says so.
own_material:
  - cell
  - cells
  - culture
  - cell culture
  - cell-culture
  - tissue culture
  - tc
  - treatment
  - stimulation
# Plate formats that hold cell cultures, never the assay plate (plateflow runs 96, 384 and
# 1536 wells): work "per well of the 24-well culture plate" (lysing the cells, seeding,
# a medium change) is bench work before the assay, listed as MANUAL.
culture_formats: [4, 6, 8, 12, 24, 48]

# A move between plates that keeps each well's liquid apart: every source well goes to its
# twin ("to the same wells of the assay plate", "into the corresponding wells", "well to
# well", "stamp the compound plate"). Matched as words in the move's sentence
# (parse/per_well_moves.py); the source plate's wells are the liquids, one per well.
per_well:
  - same well
  - same wells
  - same position
  - same positions
  - corresponding well
  - corresponding wells
  - matching well
  - matching wells
  - respective well
  - respective wells
  - equivalent wells
  - identical wells
  - well to well
  - well-to-well
  - well for well
  - well-for-well
  - one to one
  - one-to-one
  - replica
  - replicate the plate
  - stamp
  - stamps
  - stamped
  - stamping
