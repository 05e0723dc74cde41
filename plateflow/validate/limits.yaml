# Bounds on stated values that no assay family, platform or wording may pass
# (plateflow/validate/limits.py).  Volumes in microlitres, durations in seconds.

# The smallest volume a platform pipettes when its file states none (no tips.min_volume_ul,
# no pipette set, no head minimum): below about 1 µL an air-displacement pipette does not
# deliver a known amount.
min_volume_ul: 1

# The longest single step of a plate protocol: cell-based assays culture for days, nothing
# on a plate robot runs for weeks.  Beyond this a time is a wrong unit or a typo.
max_duration_s: 1209600   # 14 days

# An addition the text asks for "as fast as possible" that takes longer than this from its
# first well to its last (plateflow/validate/reaction_start.py): a person with a multichannel
# pipette fills a 96- or 384-well plate in about a minute.
prompt_addition_s: 60

# A timed development (substrate to stop or read) that each well lives through longer than
# the text says, on the plan's clock (plateflow/validate/development_times.py): over the
# stated wait by this fraction (and at least development_over_min_s) is a warning; by
# development_error an error. A person with a multichannel fills a plate in about a minute;
# a few channels over 384 wells take ten.
development_over: 0.25
development_over_min_s: 60
development_error: 0.5
