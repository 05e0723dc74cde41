"""The loop's members from what the caller gave: spec strings or ready parsers and validators.

Only what a run asks for is imported: an offline run builds the rules parser and leaves the
provider and prompt modules unloaded.
"""

from __future__ import annotations

from typing import Any

from plateflow.agents.config import AgentConfig
from plateflow.agents.spec import ProviderSpec, parse_spec
from plateflow.errors import InputError
from plateflow.loop.support import spec_of
from plateflow.model.platform import Platform
from plateflow.validate.pairing import check_pairing


def build_members(parser: Any, validator: Any, mapping: str, robot: Platform,
                  config: AgentConfig, allow_self_validation: bool
                  ) -> tuple[Any, ProviderSpec, Any, ProviderSpec | None, str | None]:
    """(parser member, its spec, model validator or None, its spec, pairing note)."""
    if isinstance(parser, str):
        parser_spec = parse_spec(parser)
        member: Any
        if mapping == "rules" and not parser_spec.is_llm:
            # The offline parser: the provider and prompt modules stay unloaded.
            from plateflow.agents.parser_agent import RulesParser

            member = RulesParser()
        else:
            from plateflow.agents.factory import build_direct_mapper, build_parser

            member = (build_direct_mapper(parser_spec, robot, config) if mapping == "direct"
                      else build_parser(parser_spec, robot, config))
    else:
        member, parser_spec = parser, spec_of(parser) or ProviderSpec(kind="rules")
        if mapping == "direct" and not hasattr(parser, "map"):
            from plateflow.agents.direct_mapping import DirectMapper

            if not isinstance(parser, DirectMapper):
                raise InputError("mapping='direct' needs a direct mapper as the parser")
    if isinstance(validator, str) or validator is None:
        validator_spec = parse_spec(validator or "rules")
        llm_validator = None  # rules: the symbolic validator alone
        if validator_spec.is_llm:
            from plateflow.agents.factory import build_llm_validator

            llm_validator = build_llm_validator(validator_spec, config)
    else:
        llm_validator, validator_spec = validator, spec_of(validator)
    note = check_pairing(parser_spec, validator_spec, allow=allow_self_validation)
    return member, parser_spec, llm_validator, validator_spec, note
