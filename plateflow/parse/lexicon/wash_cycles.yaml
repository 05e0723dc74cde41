# A wash written as its cycle ("Flick out the liquid. / Add 250 µL PBS-T to each well. /
# Soak 1 min.", then "Repeat steps 3.1-3.3 twice"): plateflow/parse/wash_rounds.py.
# liquids: words of a liquid that washes (lower case, whole words of the liquid's name).
# A cycle the text counts ("repeat ... twice") is a wash with any liquid; one written out
# in full with no count is a wash only when its liquid has one of these words.
liquids:
  - wash
  - washing
  - pbs
  - pbst
  - pbs-t
  - dpbs
  - tbs
  - tbst
  - tbs-t
  - pbs-tween
  - tbs-tween
  - saline
  - hbss
  - water
  - h2o
  - ddh2o
  - dh2o
  - waschpuffer
  - lavage
  - lavado
# longest_soak_s: a wait inside the cycle up to this long is the wash's soak; longer is an
# incubation of its own (the wells would wait on it).
longest_soak_s: 1800
