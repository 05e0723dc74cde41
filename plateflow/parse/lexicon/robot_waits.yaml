# A robot description's wait said with its script's word: "plate stays on slot 1 - just
# delay 15 min at room temperature", "lid off, delay 20 min at 25 °C" (parse/robot_waits.py).
# After a clause's joint, one of `words` (perhaps after one of `openers`) and a time in
# minutes or hours opens a clause of its own: the wait; seconds and microseconds stay a
# read's settings ("delay 50 µs, integration 400 µs").
words: [delay, wait, pause, hold]
openers: [just, simply, then, only, now]
