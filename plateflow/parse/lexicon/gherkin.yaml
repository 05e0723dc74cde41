# A Gherkin feature file ("Feature:", "Background:", "Scenario:" over "Given/When/Then/And/But"
# lines): parse/gherkin.py writes its steps as the instructions they are. English keywords;
# another language's go beside them.
#
# a line "<keyword>: <name>" that opens a part of the file
feature: [Feature, Business Need, Ability]
background: [Background]
scenario: [Scenario, Example, Rule]
# an outline's steps are run once for each row of its Examples table ("<volume>": the row's)
outline: [Scenario Outline, Scenario Template]
examples: [Examples, Scenarios]
# the part a text must have (one of these, with a "When" line) to be read as a feature file
gate: [Scenario Outline, Scenario Template, Scenario]
# step keywords: a precondition, an action, an expected result; "And" and "But" go on with
# the kind of the step above them; "*" names none (a doer's step is an action)
given: [Given]
when: [When]
then: [Then]
more: [And, But]
any: ["*"]
# the heading the Background is written under: its lines are bench preparation
background_heading: "Preparation (background)"
# who does an action in a first- or third-person step ("When I dispense ...", "And the reader
# shakes ..."): the subject is left out and the verb written as an instruction ("Dispense ...")
actors: [I, we, you, the user, the operator, the technician, the scientist, someone, the robot,
         the liquid handler, the pipettor, the dispenser, the instrument, the system,
         the plate reader, the reader, the plate washer, the washer, the shaker]
# words that may stand between the actor and its verb ("I then add", "we gently mix")
adverbs: [then, now, next, first, also, gently, carefully, quickly, immediately, finally,
          slowly, again]
