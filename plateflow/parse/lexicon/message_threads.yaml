# A chat thread pasted as the protocol ("Dana 07:42   then 25ul TMB", "[09:14] Kofi: wash 4x",
# "15/12/2026, 07:42 - Dana: seal, 1h RT"): each message opens with who sent it and when
# (plateflow/parse/message_threads.py). Words that stand before a clock without being a
# sender: a notebook's "Mon 09:00", "Day 2 10:00", "Start 10:15". Lower case.
not_senders: [
  mon, tue, tues, wed, thu, thur, thurs, fri, sat, sun, monday, tuesday, wednesday, thursday,
  friday, saturday, sunday, today, yesterday, tomorrow, day, night, morning, afternoon,
  evening, noon, am, pm, at, by, from, to, until, till, start, started, end, ended, stop,
  stopped, time, run, step, read, t, jan, feb, mar, apr, may, jun, jul, aug, sep, sept, oct,
  nov, dec, incubate, incubation, wait, approx, about, ca, around,
]
