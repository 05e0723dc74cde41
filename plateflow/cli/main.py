"""Entry point of the ``plateflow`` command; each subcommand lives in its own module."""

from __future__ import annotations

import importlib

import typer

app = typer.Typer(
    name="plateflow",
    help=(
        "Turn a natural-language microplate protocol (ELISA, Bradford, BCA, dispensing) and a "
        "plate layout into a verified command sequence for a lab robot.\n\n"
        "Typical use, fully offline:\n\n"
        "  plateflow translate examples/elisa_kit_manual.txt "
        "--layout examples/elisa_kit_manual_layout.csv -o out/\n\n"
        "Step by step: 'parse' (text -> structured protocol), 'compile' (-> commands), "
        "'simulate' (digital twin check), 'export' (Opentrons / PyLabRobot script). "
        "Around them: 'serve' (web app), 'eval'/'report' (benchmarks), 'analyze' (plate-reader "
        "data), 'runs' (the run store). Every command has --help with examples."
    ),
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _register() -> None:
    # Imported for their side effect of adding commands to ``app``; the order here is the
    # order ``plateflow --help`` lists them in (the whole job first, then its stages).
    for name in ("translate", "parse", "compile", "export", "serve", "runs", "eval", "analyze",
                 "verify_bench"):
        importlib.import_module(f"plateflow.cli.cmd_{name}")


_register()
