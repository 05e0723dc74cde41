# A project plan's task table, Gantt style (parse/plan_tables.py): a header line names a task
# column, a duration column and a start column or calendar columns (weekdays, dates, weeks),
# space-aligned:  "ID  Task  Start  Dur.  Mon  Tue  Wed". Lower case; a header cell is matched
# whole, its trailing "." or ":" taken off.
task_columns: [task, tasks, "task name", activity, activities, "work item", "work package",
               description, step, action, "what"]
duration_columns: [dur, duration, "duration (h)", length, "time needed", "planned duration",
                   effort, time]
start_columns: [start, begin, "start time", "planned start", "start date", when, date, day,
                slot]
# the calendar of the bars: weekdays (weekdays.yaml), "wk 23", "W1", "Day 1", "D0", dates
calendar_patterns:
  - '(?:wk|week|w)\s*\d{1,2}'
  - '(?:day|d)\s*\d{1,2}'
  - '\d{1,2}[./-]\d{1,2}(?:[./-]\d{2,4})?'
# The duration column of a task is the plate's own time when the task is a wait, a shake or a
# development (an attachment overnight, a drug exposure, an equilibration, a signal's
# stabilisation): a word of it starts so (its bracketed remarks aside) and it states no
# volume. Any other task
# (seeding, an addition, a read, an export) plans a person's or an instrument's time: its
# duration column is no step parameter and is dropped.
wait_words: [incubat, equilibrat, attach, adher, expos, stabilis, stabiliz, develop, shak,
             mix, stand, wait, settl, recover, treatment, stimulat, starv, block, soak,
             pre-incubat, preincubat]
