# What a reagent does in an assay, recognised from words in its name (case folded).
# The first role whose word occurs wins, in the order written here (stop before
# substrate: "substrate stop solution" is a stop).  Used by the assay-logic checks.
roles:
  wash: ["wash"]
  stop: ["stop", "h2so4", "sulfuric", "sulphuric", "phosphoric acid", "hcl", "naoh"]
  # the Griess reaction: nitrite is diazotized by sulfanilamide, then coupled by NED
  diazotizing: ["sulfanilamide", "sulphanilamide", "sulfanilic", "sulphanilic"]
  coupling: ["naphthylethylenediamine", "naphthyl-ethylenediamine", "n-1-naphthyl",
             "n-(1-naphthyl)", "ned"]
  substrate: ["substrate", "tmb", "pnpp", "opd", "abts", "luminol", "chromogen",
              "chemiluminescent", "luciferin", "amplex", "resazurin", "alamar",
              # soluble tetrazolium dyes (MTT is no substrate here: its formazan stays in the
              # cells while the medium is removed, which a substrate forbids)
              "xtt", "mts", "wst-", "cck-8",
              # chromogenic and fluorogenic enzyme substrates named by their compound
              # (beta-galactosidase, phosphatase, beta-lactamase, caspase, glucuronidase)
              "cprg", "onpg", "x-gal", "4-mug", "methylumbelliferyl", "nitrophenyl",
              "nitrocefin", "bcip", "quantablu", "chromogenic", "fluorogenic", "devd-",
              # kits' names for the mix that develops the signal (LDH, glucose, NAD(P)H kits)
              "reaction mixture", "reaction mix", "developer", "colour reagent",
              "color reagent"]
  block: ["block", "blocking"]
  coat: ["coat", "capture antibody", "coating"]
  binding: ["antibod", "conjugate", "streptavidin", "avidin", "hrp", "biotin", "tracer",
            "antiserum", "antisera", "serum", "igg", "primary", "secondary", "detection",
            "antigen", "enzyme", "standard", "sample", "calibrant", "calibrator", "control",
            "specimen", "blank", "unknown", "phage"]

# Assay order: "A must follow B". A step of role `step` needs a step of role `after` earlier in
# the run (roles as above; `read` is the read operation).  `severity` is for a `after` step
# that comes only later (certainly the wrong order); `missing` for a run with no such step at
# all (the name may simply not say its role); `layers: true` limits a rule to the families
# with binding layers (ELISA) whose text adds the samples itself.  A read after the stop is
# check read_last (a stop or substrate after the last read is an error there); the wash
# between an incubated conjugate and the substrate is check wash_between_layers.
order:
  - id: stop_after_substrate
    step: stop
    after: substrate
    severity: error
    missing: warning
    why: "a stop solution ends the reaction the substrate starts; added first, it stops nothing and the substrate develops unstopped"
    fix: "put the stop solution after the substrate and its incubation in the text"
  - id: coupling_after_diazotizing
    step: coupling
    after: diazotizing
    severity: error
    missing: warning
    why: "NED couples only to the diazonium salt that sulfanilamide makes from nitrite; added first, it finds nothing to couple and the colour does not form as the standards assume"
    fix: "add the sulfanilamide solution first, then the NED solution (or one premixed Griess reagent)"
  - id: substrate_after_binding
    step: substrate
    after: binding
    layers: true
    severity: error
    missing: warning
    why: "the substrate shows the enzyme conjugate bound in the wells; before the conjugate is bound there is nothing for it to show"
    fix: "put the substrate after the conjugate, its incubation and a wash in the text"

# The binding layers of an ELISA, for checks layer_order and substrate_enzyme.  A reagent's
# layer comes from words in its name, tried in this order: a word of `enzyme` (the label the
# substrate needs), then `avidin`, then `detection`, then `enzyme_weak` ("Biotin-Conjugate" is a detection
# antibody; a bare "Conjugate" carries the enzyme), then `analyte` (standards and samples;
# anything dispensed from the layout is analyte).  `biotin` marks a detection reagent that
# carries no enzyme of its own: a streptavidin-enzyme layer must follow it.
layers:
  enzyme: ["hrp", "peroxidase", "horseradish", "sa-hrp", "sav-hrp", "polyhrp", "poly-hrp", "alkaline phosphatase", "ap-conjugate", "ap conjugate",
           "enzyme", "glucose oxidase", "beta-galactosidase", "β-galactosidase"]
  detection: ["detection", "det ab", "det. ab", "det-ab", "biotin", "secondary",
              "second antibody", "2nd antibody", "reporter antibody"]
  enzyme_weak: ["conjugate", "conjugated"]
  analyte: ["standard", "std", "sample", "calibrant", "calibrator", "control", "specimen",
            "unknown", "serum", "plasma", "supernatant", "lysate"]
  biotin: ["biotin"]
  # Streptavidin without an enzyme word may be the label's carrier or a coat that captures a
  # biotinylated analyte: it may stand for the enzyme before a substrate, but has no rank.
  avidin: ["streptavidin", "avidin", "neutravidin", "extravidin"]
# Substrates that need an enzyme label in the wells (a dye or a luciferin for cells does not).
enzyme_substrates: ["substrate", "tmb", "pnpp", "opd", "abts", "luminol", "chromogen",
                    "chemiluminescent", "amplex", "ecl"]
