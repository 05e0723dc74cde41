# "Mon: I seeded ...", "Wed morning (you): medium change", "Tuesday - transfected": an e-mail
# or a notebook that tells its run by weekday opens a line with the day (and perhaps a part
# of it and who does it). The label says when, not what: it is no part of the step or of a
# liquid's name. Lower case; each day with its abbreviations (a "." after one is allowed).
days:
  - monday
  - mon
  - tuesday
  - tues
  - tue
  - wednesday
  - wed
  - thursday
  - thurs
  - thur
  - thu
  - friday
  - fri
  - saturday
  - sat
  - sunday
  - sun
parts_of_day:
  - morning
  - afternoon
  - evening
  - night
  - noon
  - am
  - pm
