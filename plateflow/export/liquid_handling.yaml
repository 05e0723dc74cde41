# Liquid-handling settings per kind of liquid, for the robot scripts plateflow writes.
#
# A liquid's kind comes from words in its name (whole words, case-insensitive; the first
# kind that matches wins, else "aqueous"). Emptying wells (a remove, the emptying half of a
# wash) has its own kind. Rates are fractions of each pipette's own default flow rate (so
# one table serves a p20, a p300 and a 1000 uL channel); heights are mm above the well
# bottom where the tip aspirates from a plate well.
#
# Emptying a well (the aspiration that takes the last of it) draws more than the well
# holds: over_aspirate is the margin as a fraction of the volume, over_aspirate_min_ul its
# floor, both within the room the tip has left. Once the well is empty the extra is air, so
# that no residue stays at the bottom for the next liquid; the ledgers do not count it.
# A dispense onto cells (wells that hold cells on their bottom) has its own kind,
# onto_cells, whatever the tips hold: wall_offset is the fraction of the well's radius the
# tip stands off the centre toward the wall, dispense_top_mm how far below the rim.
kinds:
  - kind: viscous
    words: [glycerol, glycerin, serum, plasma, blood, viscous, oil, sucrose, peg]
  - kind: wash
    words: [wash, pbst, tbst, washing]
  - kind: foaming
    words: [detergent, triton, sds, tween, surfactant, lysis]

settings:
  aqueous:  {aspirate_rate: 1.0, dispense_rate: 1.0, blow_out: false, aspirate_height_mm: 1.0}
  # Wash fills go in from the rim: a blow-out leaves no drop on the tip.
  wash:     {aspirate_rate: 1.0, dispense_rate: 1.0, blow_out: true, aspirate_height_mm: 1.0}
  # Slow both ways, so that the tip fills and empties completely.
  viscous:  {aspirate_rate: 0.3, dispense_rate: 0.3, blow_out: true, aspirate_height_mm: 1.0}
  # Slow dispensing keeps foam down.
  foaming:  {aspirate_rate: 0.5, dispense_rate: 0.3, blow_out: false, aspirate_height_mm: 1.0}
  # Slow, close to the bottom: take what the well holds without scratching its coating.
  # 15 % more than the well holds (at least 10 uL): the last drops, then air.
  emptying: {aspirate_rate: 0.5, dispense_rate: 1.0, blow_out: true, aspirate_height_mm: 0.5,
             over_aspirate: 0.15, over_aspirate_min_ul: 10}
  # Emptying wells that hold cells on their bottom (a seeded plate start): the tip stays
  # 1 mm above the monolayer (twice the plain emptying height) and draws at a fifth of the
  # rate, so the cells are neither scraped nor sucked off. It leaves a film of medium a
  # little thicker than a plain emptying does, which keeps the cells from drying. It
  # over-aspirates less than a plain emptying (a tenth, at least 5 uL): the tip stays where
  # it is, so the extra takes what stands above its end, not the film under it.
  # max_aspirate_ul_s: never faster than 20 uL/s, whatever the pipette (a fifth of a Flex
  # 1000 uL channel's 716 uL/s would still be 143 uL/s over the monolayer).
  # aspirate_wall_offset: the tip stands off the centre, three fifths of the radius toward
  # the wall, where the medium drains to and the tip is not over the middle of the
  # monolayer (which a reader or a microscope looks at).
  emptying_cells: {aspirate_rate: 0.2, dispense_rate: 1.0, blow_out: true,
                   aspirate_height_mm: 1.0, over_aspirate: 0.1, over_aspirate_min_ul: 5,
                   max_aspirate_ul_s: 20, aspirate_wall_offset: 0.6}
  # Onto adherent cells: a quarter of the pipette's dispense rate, 2 mm below the rim and
  # three quarters of the radius off the centre, so that the liquid runs down the wall
  # instead of a jet striking the monolayer in the middle; the tip stays above the liquid
  # (it may go back to its source) and blows out there. aspirate_rate is not used: the
  # kind only ever dispenses.
  # Onto cells at most 25 uL/s (a quarter of an OT-2 p300's rate) on any pipette.
  onto_cells: {aspirate_rate: 1.0, dispense_rate: 0.25, blow_out: true, aspirate_height_mm: 1.0,
               wall_offset: 0.75, dispense_top_mm: -2.0, max_dispense_ul_s: 25}

# A dispense from the top of a well of at most this many uL leaves its drop hanging on the
# tip: the well gets nothing. Surface tension holds a pendant drop of up to about
# 2*pi*r*gamma/(rho*g) at the tip's end (Tate's law), some 60 % of which falls off:
# about 8 uL from a 20-50 uL tip's end (r ~0.3 mm), 10 uL from a 200-300 uL tip's
# (r ~0.4 mm), 15 uL from a 1000 uL tip's (r ~0.6 mm); rounded up to 10 for the small
# tips, since a touch costs seconds and a drop left on the tip the well's whole addition
# (a foaming or viscous liquid hangs more). Keys: the largest tip capacity
# (uL) a row covers; a larger tip takes the last row. Such a dispense is either followed by
# a touch of the tip on the well's wall, 1 mm below the rim, above the liquid (where the
# platform's head can: liquid_handler.touch_off, Opentrons touch_tip; the tip stays as
# clean as the dispense from the top left it), or goes in contact with the well's bottom
# or contents (the tip then carries the well's contents: fresh tips before the source).
hanging_drop_ul: {50: 10, 300: 10, 1000: 15}
# A drop wider than the well's opening meets the well's walls as it forms at the tip's end
# (at the rim), and the well takes it: no drop hangs there. Plate size (wells) -> the
# widest opening of its wells (mm; ANSI/SLAS plates: 96 round ~6.9, 384 square ~3.7, 1536
# square ~1.5-1.7, the larger end, so that a drop counts as held by the well only when it
# surely is). A drop of V uL is (6 V / pi)^(1/3) mm across: in a 1536-well plate up to about
# 2.5 uL hangs, in the others every volume of the rows above does.
well_opening_mm: {96: 7.0, 384: 3.8, 1536: 1.7}
# Where those two go: the touch 1 mm below the rim (into the well's wall, still above a
# well's contents of a few uL); the contact dispense (into a dry or nearly empty well, or
# on a platform that cannot touch off) 0.5 mm above the bottom, so that the drop meets the
# bottom or what the well holds even at 1 uL (a 1 uL drop is 1.2 mm across; Opentrons'
# default 1 mm clearance would leave a smaller one hanging).
touch_off_below_rim_mm: 1.0
contact_bottom_mm: 0.5
# A pipette mix whose volume the text leaves out ("mix by pipetting 3 times") draws this
# part of what the wells hold (and no more than the tip holds): drawing all of it pulls air
# at the end of each stroke, which foams and leaves bubbles that skew the read.
mix_fraction: 0.6

# PyLabRobot takes absolute rates: a fraction above times this (uL/s).
pylabrobot_flow_ul_s: 100

# Each Opentrons pipette's own default flow rates (uL/s: aspirate, dispense) with the tips
# plateflow mounts on it, as opentrons 8.8 reports them at API 2.23 (flow_rate.aspirate,
# flow_rate.dispense). The scripts scale these by the fractions above; the plan's clock
# divides each volume by the same product, so that the plan times what the robot does.
pipette_flow_ul_s:
  p300_multi_gen2:    [94.0, 94.0]
  p300_single_gen2:   [92.86, 92.86]
  p20_multi_gen2:     [7.6, 7.6]
  p20_single_gen2:    [7.56, 7.56]
  flex_8channel_1000: [716.0, 716.0]
  flex_1channel_1000: [716.0, 716.0]
  flex_8channel_50:   [35.0, 57.0]
  flex_1channel_50:   [35.0, 57.0]
