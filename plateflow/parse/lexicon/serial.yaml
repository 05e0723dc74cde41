# In-plate serial dilutions (parse/serial_dilution.py). Lower case; other languages reach
# these words through languages.yaml (the sentence is rewritten into English first).
# A sentence names a serial dilution with one of `frames`; `fold` words give its factor
# ("2-fold", "twofold", "1:2", "1 in 2"); `mix_with` introduces the volume of each mixing
# cycle ("mix 5 times with 40 µL").
frames:
  - serial dilution
  - serial dilutions
  - serially dilute
  - serially diluted
  - serial twofold dilution
  - serial two-fold dilution
  - dilution series
  - dilute serially
  - titrate
fold_words:
  twofold: 2
  two-fold: 2
  threefold: 3
  three-fold: 3
  fourfold: 4
  four-fold: 4
  fivefold: 5
  five-fold: 5
  tenfold: 10
  ten-fold: 10
  doubling: 2
mix_with:
  - with
  - using
  - of
