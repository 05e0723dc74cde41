# A letter that quotes its methods (a reply to reviewers, an e-mail answering "how did you do
# it?"): the quoted passage is the protocol, the letter around it is discussion ("We also
# added a supplementary figure", "the inhibitor was added 30 min before stimulation").
# parse/quoted_methods.py reads only the quoted passage when the text outside the quotes holds
# at least two of these markers. Lower case; each is matched as a whole word or phrase.
markers:
  - reviewer
  - reviewers
  - referee
  - response
  - reply
  - rebuttal
  - we thank
  - thank you
  - comment
  - the authors
  - editor
  - manuscript
  - revised
  - revision
  - the methods section
  - now reads
  - now states
  - dear
  - best regards
  - kind regards
  - cheers
