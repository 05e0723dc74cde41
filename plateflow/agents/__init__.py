"""Model providers, prompts and the model-backed agents (parser, direct mapper).

The model specs (``openai:...``, ``anthropic:...``, ``openai-compatible:...``,
``llamacpp:...``) become parser specs of :func:`plateflow.parsers.get_parser` when it is
first asked for one (:func:`plateflow.agents.registration.register_llm_parsers`), not on
import: importing this package (for the run records' call types, or the model config)
must not load the rule-based parser with it (issue 15: ~0.35 s of start-up for
``plateflow runs``, ``export --run`` and the web app's record readers).
"""
