# A FAQ whose answers are the steps (parse/faq_answers.py): "How do I wash?" over "3 times with
# 300 µl PBS-T", "What do I read?" over "450 nm, 620 nm reference". The answer says only the
# quantities; the question says the action. A question that names one of these actions (a
# word of the question, lower case) lends its verb to an answer that opens with none. Only the
# actions whose verbless quantities read as something else are here: a verbless "100 µl TMB"
# is an addition and "1 h at RT" a wait already.
actions:
  wash: [wash, washes, washing, washed, rinse, rinses, rinsing]
  read: [read, reads, reading, measure, measured, measuring, measurement]
  shake: [shake, shaking, shaken, mix, mixing]
  aspirate: [aspirate, aspiration, empty, emptying]
# a question that asks for a count ("How many washes ...?"): an answer that opens with a
# number ("Five, 300 µl each", "3.") gives the action's count: "Wash Five times, ..."
count_openers: ["how many", "how often", "how many times"]
# answers that refer to an earlier question of the numbered FAQ ("same as question 5"): the
# step of that number (the FAQ's questions are its numbered items), as the reader knows it
references:
  same as question: as in step
  as in question: as in step
  as for question: as in step
  see question: as in step
  like question: as in step
# replies that refuse the step the question asks about: the answer lends it no verb
refusals: ["no", "don't", "do not", "never", "not needed", "not necessary", "nope"]
# an action word that ends a compound noun names a liquid, not the action the question asks
# about: "And the detection reagent - the luciferase mix?" (a determiner, then a noun, then
# the word). Modifiers between the determiner and the word keep it an action ("the final
# wash", "the second read"); a number's suffix ("the 2nd wash") is no noun either.
compound_nouns:
  determiners: [the, a, an, this, that, these, those, my, your, our, their, its, his, her]
  modifiers: [first, second, third, fourth, fifth, last, final, next, other, same,
    previous, initial, extra, additional, later, early, kinetic, plate, each, every]
