# An instrument's audit trail or event log exported as text: a header row names a time-stamp
# column, an event column and a details column ("Timestamp | User | Event | Details"), and
# each row under it is one event (parse/event_logs.py). A header needs one word of each of
# `time_columns`, `event_columns` and `detail_columns` (a cell's words, lower case).
time_columns: [timestamp, time stamp, time, date/time, datetime, date time, logged, zeit, heure]
event_columns: [event, event type, action, activity, operation, type, ereignis, événement]
detail_columns: [details, detail, description, message, info, information, parameters,
                 comment, comments, value, values, data, text]
# events that only keep the record (who, when, which file, progress) and hold no plate work:
# an event's name, lower case, with its "_" and "-" read as spaces, is one of these or ends
# with one of `status_endings`
bookkeeping: [login, logout, log in, log out, sign, signature, signed, export, exported,
              audit, user, password, protocol open, protocol opened, protocol save,
              protocol saved, file save, data save, data saved, cycle done, cycle end,
              run end, run complete, run completed, run done, plate out, door open,
              door close, door closed, self test, selftest, init, initialize, startup,
              shutdown]
status_endings: [stable, done, reached, ok, complete, completed, end, ended, saved]
# events whose details are the author's own words: read as written, without the event's name
comment_events: [comment, note, remark, annotation, user comment, operator comment]
# events named for the instrument's state whose details are a step: read by the step's word
# ("RUN_START | Absorbance 562 nm" is the read the run makes)
renamed: {run start: read, run started: read, kinetic start: read, measurement start: read,
          measurement started: read, read start: read}
