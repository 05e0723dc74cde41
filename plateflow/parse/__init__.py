"""The offline rule-based parser: protocol text -> structured protocol, no model needed.

Public API: :func:`parse_protocol`, :func:`to_bench` (the benchmark prediction
format) and :func:`get_parser` / :func:`register_parser` (parser specs such as
``rules``).  The model-based specs are added by :mod:`plateflow.agents`, which this
package never imports: :func:`plateflow.parsers.get_parser` knows them all.
"""

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol
from plateflow.parse.registry import get_parser, parser_names, register_parser

__all__ = ["get_parser", "parse_protocol", "parser_names", "register_parser", "to_bench"]
