"""A remark that names the role of the liquid just added: "This is your blank."

"Pipet 200 µL medium into A1 and A2. NOTE This is your blank.", "These wells are the
standards.", "(this serves as the negative control)": the dispense before the remark
adds the layout's blank (standard, control) liquid, so its reagent says so.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import DispenseStep
from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import lazy_re

_ROLES = {"blank": "blank", "blanks": "blank", "standard": "standard", "standards": "standard",
          "calibrator": "standard", "calibrators": "standard", "control": "control",
          "controls": "control", "negative control": "control",
          "positive control": "control", "background": "blank", "reference": "blank"}
_ROLE_REMARK = lazy_re(
    r"^\W*(?:notes?\W+)?(?:this|these|they|it|those(?:\s+wells)?|these\s+wells|this\s+well)\s+"
    r"(?:is|are|will\s+be|serves?\s+as|act\s+as|acts\s+as|forms?)\s+(?:your|the|our|a|an)?\s*"
    r"['‘’\"“”]?(?P<role>negative\s+control|positive\s+control|blanks?|standards?|"
    r"calibrators?|controls?|background|reference)\b", re.I)


def name_role(ctx: ParseContext, text: str) -> bool:
    """Mark the last dispense with the role a remark gives it ("This is your blank.").

    True when ``text`` was such a remark (it is then no step of its own).
    """
    match = _ROLE_REMARK.match(text)
    if not match or not ctx.drafts or not isinstance(ctx.drafts[-1].step, DispenseStep):
        return False
    step = ctx.drafts[-1].step
    role = _ROLES[" ".join(match.group("role").lower().split())]
    if role not in step.reagent.lower():
        step.reagent = f"{step.reagent} ({role})"
    return True
