"""Model providers, prompts and the model-backed agents (parser, direct mapper).

Importing this package makes the model specs (``openai:...``, ``anthropic:...``,
``openai-compatible:...``, ``llamacpp:...``) known to :func:`plateflow.parsers.get_parser`.
"""

from plateflow.agents.registration import register_llm_parsers

register_llm_parsers()
