# What a reagent does in an assay, recognised from words in its name (case folded).
# The first role whose word occurs wins, in the order written here (stop before
# substrate: "substrate stop solution" is a stop).  Used by the assay-logic checks.
roles:
  wash: ["wash"]
  stop: ["stop", "h2so4", "sulfuric", "sulphuric", "phosphoric acid", "hcl", "naoh"]
  substrate: ["substrate", "tmb", "pnpp", "opd", "abts", "luminol", "chromogen",
              "chemiluminescent", "luciferin", "amplex", "resazurin", "alamar"]
  block: ["block", "blocking"]
  coat: ["coat", "capture antibody", "coating"]
  binding: ["antibod", "conjugate", "streptavidin", "avidin", "hrp", "biotin", "tracer",
            "antiserum", "antisera", "serum", "igg", "primary", "secondary", "detection",
            "antigen", "enzyme", "standard", "sample", "calibrant", "calibrator", "control",
            "specimen", "blank", "unknown", "phage"]
