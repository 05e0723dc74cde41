# Misspellings seen in real protocols and their words, lower case. Applied to whole words
# before reading (a capital first letter is kept). A new one is a line here plus a test.
adde: add
addd: add
aad: add
ad: null          # too short to correct: "ad" may be an abbreviation
pippete: pipette
pipete: pipette
pipet: pipette
dispence: dispense
aspriate: aspirate
asprate: aspirate
incuabte: incubate
incbuate: incubate
incubaton: incubation
wahs: wash
wsah: wash
standart: standard
standarts: standards
standars: standards
stanards: standards
sampels: samples
smaples: samples
samlpes: samples
controll: control
controlls: controls
substarte: substrate
subtrate: substrate
absorbace: absorbance
absorbtion: absorption
wavelenght: wavelength
supernatent: supernatant
supernatents: supernatants
supernantant: supernatant
carefuly: carefully
# Spoken English of a video transcript or a chat: "we're gonna put 100 µL into ...", "you
# wanna add the drug now" - the written words, so the future and the wish read as they do.
gonna: going to
wanna: want to
gotta: got to
