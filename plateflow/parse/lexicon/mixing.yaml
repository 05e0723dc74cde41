# Mixing by pipetting: aspirate/dispense cycles in the wells with the tip that just
# dispensed. Not a shake. Lower case; a sentence with a mixing verb and a pipetting
# means (or a means alone, "pipette up and down") mixes the wells of its dispense.
verbs:
  - mix
  - mixing
  - mixed
  - homogenize
  - homogenise
  - triturate
  - resuspend
  - mischen
  - durchmischen
  - mélanger
  - homogénéiser
  - mezclar
  - homogeneizar
means:
  - by pipetting
  - by pipette
  - by gentle pipetting
  - pipetting up and down
  - pipette up and down
  - pipetting it up and down
  - up and down
  - by aspirating and dispensing
  - by repeated pipetting
  - with the pipette
  - auf- und abpipettieren
  - durch pipettieren
  - en pipetant
  - par pipetage
  - pipeteando
  - por pipeteo
alone:             # means that mix on their own, without a mixing verb
  - pipette up and down
  - pipet up and down
  - pipetting up and down
  - pipette the contents up and down
  - auf- und abpipettieren
default_cycles: 3  # when the text gives no count (listed as a warning on the step)
