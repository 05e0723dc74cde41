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

# A dispense of at most this many uL from the top of a well leaves its drop hanging on the
# tip (surface tension holds up to ~10 uL): the Opentrons script touches the tip on the
# well's wall after it (touch_tip, 1 mm below the rim, above the liquid, so the tip stays
# as clean as the dispense from the top left it).
touch_tip_max_ul: 10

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
