# A text that numbers its steps in one order and says they run in another: "Run order = 1, 2,
# 4, 3, 5, 6", "correct order: 1-2-4-3" (parse/run_order.py). `phrases` name such an order; the
# item numbers follow them (after "is", "=", ":" or a dash), three or more, apart by commas,
# dashes, arrows or "then". Lower case; spaces match any run of spaces.
phrases: [run order, running order, step order, order of steps, order of the steps,
          execution order, order of execution, correct order, actual order, true order,
          real order, order to run, order to run them, steps run in the order, run them in the order,
          perform the steps in the order, do the steps in the order, do them in the order]
