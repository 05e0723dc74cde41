"""The rule compiler: structured protocol + plate layout + platform -> command sequence.

Five tiers of rules, as in the design paper's Fig. 4, one module each:
:mod:`~plateflow.compile.grouping` (1: coordinates and well grouping),
:mod:`~plateflow.compile.liquid` (2: dispense, remove, wash, transfer),
:mod:`~plateflow.compile.tips` (3: tip policy), :mod:`~plateflow.compile.transport`
(4: plate moves and lid) and :mod:`~plateflow.compile.environment` (5: incubate,
shake, temperature, read).  :mod:`~plateflow.compile.compiler` runs them step by
step; :mod:`~plateflow.compile.trace` prints the rule-assignment table.
"""

from plateflow.compile.compiler import (
    SAMPLE_MODES,
    TIP_POLICIES,
    WASH_POLICIES,
    SampleMode,
    TipPolicy,
    compile_protocol,
)
from plateflow.compile.trace import (
    RuleRow,
    format_assumptions,
    format_listing,
    format_rule_table,
    rule_table,
)

__all__ = [
    "SAMPLE_MODES", "TIP_POLICIES", "RuleRow", "SampleMode", "TipPolicy", "WASH_POLICIES",
    "compile_protocol",
    "format_assumptions",
    "format_listing", "format_rule_table", "rule_table",
]
