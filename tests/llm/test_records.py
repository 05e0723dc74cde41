"""Run records: cost from configured prices, interruption, provenance, the LLM review input."""

from __future__ import annotations

import pytest
from llm_http_fakes import FakeChatServer
from llm_scripted import ScriptedProvider

from plateflow.agents.config import AgentConfig, ClientPolicy, Price
from plateflow.agents.parser_agent import LLMParser
from plateflow.compile import compile_protocol
from plateflow.loop import outcome_name, translate
from plateflow.parsers import get_parser
from plateflow.simulate import simulate
from plateflow.store import RunStore
from plateflow.validate.llm_validator import command_listing, review_message
from plateflow.validate.subject import Subject


def test_outcome_names() -> None:
    assert [outcome_name(n) for n in (1, 2, 3, 4, 11, 21, None)] == [
        "1st pass", "2nd pass", "3rd pass", "4th pass", "11th pass", "21st pass", "final fail"]


def test_cost_is_estimated_from_reported_usage(fig5_text, fig5_layout, fig5_truth,
                                               platform) -> None:
    provider = ScriptedProvider([fig5_truth], model="scripted-parser")
    spec = str(provider.spec)
    config = AgentConfig(prices={spec: Price(input=1.0, output=10.0)})
    record = translate(fig5_text, fig5_layout, platform,
                       parser=LLMParser(provider, platform, config), config=config)
    usage = record.attempts[0].parser_usage
    assert usage is not None and usage.input_tokens > 0
    expected = (usage.input_tokens * 1.0 + usage.output_tokens * 10.0) / 1e6
    assert record.cost_usd() == pytest.approx(expected)
    no_price = translate(fig5_text, fig5_layout, platform, parser=LLMParser(
        ScriptedProvider([fig5_truth], model="scripted-parser"), platform))
    assert no_price.cost_usd() is None  # never a made-up price


def test_an_interrupted_run_stays_on_record(fig5_text, fig5_layout, fig5_truth, platform,
                                            store_path) -> None:
    def stop(event) -> None:
        if event.stage == "compile":
            raise KeyboardInterrupt

    store = RunStore(store_path)
    agent = LLMParser(ScriptedProvider([fig5_truth], model="scripted-parser"), platform)
    with pytest.raises(KeyboardInterrupt):
        translate(fig5_text, fig5_layout, platform, parser=agent, store=store, progress=stop)
    (summary,) = store.list_runs()
    record = store.get_run(summary.id)
    assert record.outcome == "final fail" and "interrupted" in record.error
    assert record.finished_at is not None


def test_review_input_lists_commands_with_their_steps(fig5_text, fig5_layout, fig5_protocol,
                                                      platform) -> None:
    sequence = compile_protocol(fig5_protocol, fig5_layout, platform)
    subject = Subject(text=fig5_text, layout=fig5_layout, protocol=fig5_protocol,
                      sequence=sequence, simulation=simulate(sequence, platform))
    message = review_message(subject)
    assert "<protocol>" in message and '"op":"wash"' in message
    assert "0 [step 0] SELECT_4_CHANNEL" in message and "accepted every command" in message
    short = command_listing(sequence, limit=20)
    assert "more commands of this step" in short
    assert len(short.splitlines()) < len(sequence.commands)


def test_model_specs_are_parser_specs(fig5_text, fig5_truth, monkeypatch) -> None:
    monkeypatch.delenv("PLATEFLOW_CONFIG", raising=False)
    with FakeChatServer(["not json", fig5_truth]) as server:
        parse = get_parser(f"openai-compatible:{server.url}#scripted")
        protocol = parse(fig5_text)
    assert [s.op for s in protocol.instrument] == ["remove", "wash", "dispense", "incubate",
                                                  "read"]


def test_validator_usage_and_snapshot_are_recorded(fig5_text, fig5_layout, fig5_truth,
                                                   platform) -> None:
    from plateflow.validate.llm_validator import LLMValidator

    validator = LLMValidator(ScriptedProvider([{"passed": True, "findings": []}],
                                              model="scripted-validator"),
                             AgentConfig(client=ClientPolicy(backoff_s=0)))
    record = translate(fig5_text, fig5_layout, platform, validator=validator)
    assert record.outcome == "1st pass"
    assert record.providers["validator"]["snapshot"] == "scripted-validator-snapshot"
    assert record.attempts[0].validator_usage is not None
    assert record.validator.endswith("#scripted-validator")
