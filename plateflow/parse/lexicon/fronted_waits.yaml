# A wait told in a phrase before the main clause: "After 1 h incubation at 37 °C, wash ...",
# "Following 6 h of stimulation at 37 °C, the plates were ...", "After pre-treatment for
# 1 h, 5 µL of X was added". The phrase says a time that passes before the main clause's
# step: it is an incubation of its own, first. (parse/fronted_waits.py)
#
# nouns: words that name the wait itself; they are dropped from the incubation's text.
# words: the other words such a phrase may hold besides its times and temperatures
# (conditions, articles, prepositions). A phrase with any other word ("After adding the
# substrate for 5 min") is no wait: it names an action.
nouns:
  - incubation
  - incubations
  - incubating
  - pre-incubation
  - preincubation
  - pre-incubating
  - pre-treatment
  - pretreatment
  - treatment
  - treating
  - stimulation
  - stimulating
  - exposure
  - equilibration
  - equilibrating
  - development
  - developing
  - colour
  - color
  - reaction
  - binding
  - standing
  - cooling
  - cool-down
  - resting
  - sitting
  - waiting
  - wait
  # cells left to settle after seeding: "After overnight attachment at 37 °C, ..."
  - attachment
  - adhesion
  - adherence
  - recovery
  - settling
words:
  - a
  - an
  - the
  - of
  - for
  - at
  - in
  - "on"  # (quoted: YAML reads a bare on as true)
  - under
  - with
  - and
  - further
  - additional
  - another
  - total
  - period
  - time
  - approximately
  - about
  - ca
  - plate
  - plates
  - cells
  - room
  - temperature
  - ambient
  - rt
  - dark
  - darkness
  - protected
  - from
  - light
  - shaking
  - gentle
  - agitation
  - orbital
  - shaker
  - rpm
  - humidified
  - humidity
  - atmosphere
  - containing
  - co
  - incubator
  - static
  - bench
  - benchtop
# A verbless clause that names its wait by one of these nouns ("Drug exposure, 37 °C, 72 h",
# "Treatment: 96 h at 37 °C") is a wait of up to a week (parse/read_implicit.py); another
# verbless time over two days is no wait ("stable for 3 days"). Lower case, whole words.
long_wait_nouns: [exposure, exposures, treatment, treatments, pre-treatment, pretreatment,
  stimulation, incubation, incubations, culture, culturing, growth]
