# Labware and instrument names: never a liquid, whatever verb comes before them.
# Lower case; a phrase whose last words are one of these names labware ("a Corning
# 384-well flat-bottom plate", "the P300 multichannel pipette").
nouns:
  - plate
  - plates
  - microplate
  - microplates
  - microtiter plate
  - strip plate
  - strips
  - microwell strips
  - deep-well plate
  - deepwell plate
  - reservoir
  - reservoirs
  - trough
  - tip rack
  - tip racks
  - tiprack
  - tipracks
  - tips
  - pipette
  - pipettes
  - pipettor
  - pipetter
  - multipipetter
  - multipipette
  - multistepper
  - repeater
  - repeating pipette
  - dispenser
  - washer
  - plate washer
  - multichannel
  - multi-channel
  - single-channel
  - single channel
  - 8-channel
  - tube rack
  - tuberack
  - rack
  - module
  - temperature module
  - magnetic module
  - heater-shaker
  - thermocycler
  - adapter
  - deck
  - slot
  - gripper
  # a robot's heads and arms, by their generic and vendor names: "Head96: aspirate 100 µl",
  # "MCA96: dispense ...", "LiHa: ...", "RoMa: plate to the reader"
  - head
  - 96-channel head
  - 384-channel head
  - multichannel head
  - head96
  - mca
  - mca96
  - mca384
  - liha
  - roma
  - arm
  - robotic arm
  - injector
  - injectors
  - labware
  - lid
  # de / fr / es
  - platte
  - mikrotiterplatte
  - pipette
  - plaque
  - microplaque
  - placa
  - microplaca
  - pipeta
models:            # pipette model tokens, matched as whole words
  - "p\\d{2,4}"
  - "p\\s\\d{2,4}"
  - "gen2"
fronted:           # words that open an instrument phrase before the verb: "Using the P20, add ..."
  - using
  - with
  - employing
  - by means of
  - mit
  - avec
  - à l'aide de
  - con
  - usando
  - utilizando
# Words that describe a vessel: "into a clean, dry microplate" is one vessel, and the comma
# between two of them is no new clause (the verb "dry" there is an adjective).
vessel_adjectives: [clean, dry, new, fresh, sterile, empty, clear, black, white, opaque,
                    transparent, flat, flat-bottom, flat-bottomed, round-bottom, u-bottom,
                    v-bottom, low-binding, untreated, treated, polystyrene, polypropylene,
                    non-binding, non-sterile, second, separate, labelled, labeled]
# Short forms of a source's labware in a step's remark: "(res. A1)", "(resv 2)" - where
# the liquid is drawn from (parse/labware.py, is_source_remark), no part of its name.
source_abbreviations: [res, resv, rsv, trgh, rk]
