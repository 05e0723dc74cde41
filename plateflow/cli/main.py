"""Entry point of the ``plateflow`` command; each subcommand lives in its own module.

Start-up is kept short: a command's module (and whatever it imports) is loaded only when
that command runs, and ``plateflow --help`` loads none of them.  The table below is the
list ``--help`` prints; a test checks that it matches each command's own docstring.
"""

from __future__ import annotations

import functools
import gc
import importlib
import importlib.util
import os
import sys
import types
from collections.abc import Callable
from typing import Any, TypeVar

from plateflow import code_cache

F = TypeVar("F", bound=Callable[..., Any])


class _StartUp:
    """The cyclic garbage collector is off while the command starts, on for its own work.

    Start-up is imports (typer, pydantic, the command's module) and the parsing of the
    arguments (typer builds pydantic adapters for them): objects that live as long as the
    process, which the collector's passes over a growing heap only slow down.  When the
    command's own code begins they are frozen (:func:`gc.freeze`: no later collection
    scans them again) and the collector is as it was: ``translate`` pauses it again
    itself (:mod:`plateflow.gcpause`), a long-running command (``serve``) collects as
    usual.  Together ~75 ms of a ``plateflow translate`` (issue 15).
    """

    def __init__(self) -> None:
        self._paused = False
        self.in_call = False
        """True while ``app()`` runs: the process ends with the command (the command line's
        own call; typer's CliRunner and a caller of a command's function never set it)."""

    def pause(self) -> None:
        """Turn the collector off until :meth:`end`, when it is on."""
        if gc.isenabled():
            gc.disable()
            self._paused = True

    def end(self, freeze: bool = False) -> None:
        """Give the collector back its state, after freezing what exists when ``freeze``
        (idempotent: only the first call after :meth:`pause` does anything)."""
        if self._paused:
            self._paused = False
            if freeze:
                gc.freeze()
            gc.enable()


_start_up = _StartUp()
_start_up.pause()
# pydantic looks for plugins in every installed distribution's entry points (importing
# importlib.metadata and scanning them: ~50 ms of each CLI start); plateflow uses none.
# A user who does can say so: an explicit PYDANTIC_DISABLE_PLUGINS is kept.
os.environ.setdefault("PYDANTIC_DISABLE_PLUGINS", "__all__")
_PLUGINS_OFF = ("__all__", "1", "true")
"""The values of PYDANTIC_DISABLE_PLUGINS with which pydantic's plugin loader finds none."""


class _PluginLoaderStandIn:
    """Imported in place of pydantic's plugin loader while plugins are off.

    Even with plugins off, that module imports :mod:`importlib.metadata` (and with it
    email, csv, zipfile: ~25-40 ms of CPU, 5 % of a ``plateflow translate``) only to return
    no plugins.  This finder gives ``pydantic.plugin._loader`` a module whose
    ``get_plugins`` returns none while PYDANTIC_DISABLE_PLUGINS says off; once it says
    otherwise, or anything else of the loader is asked for, the real module is imported
    and takes its place, so pydantic behaves exactly as without the stand-in.
    """

    NAME = "pydantic.plugin._loader"

    def find_spec(self, name: str, path: Any = None, target: Any = None) -> Any:
        if name != self.NAME or os.environ.get("PYDANTIC_DISABLE_PLUGINS") not in _PLUGINS_OFF:
            return None
        return importlib.util.spec_from_loader(name, self)

    def create_module(self, spec: Any) -> None:
        return None  # the usual module object

    def exec_module(self, module: types.ModuleType) -> None:
        sys.meta_path.remove(self)  # one stand-in; a later import of the name is the real one

        def real() -> types.ModuleType:
            if sys.modules.get(self.NAME) is module:
                del sys.modules[self.NAME]
            return importlib.import_module(self.NAME)

        def get_plugins() -> Any:
            if os.environ.get("PYDANTIC_DISABLE_PLUGINS") in _PLUGINS_OFF:
                return ()
            return real().get_plugins()

        def other(name: str) -> Any:
            if name.startswith("__"):  # the import system asking (``__path__``: a package?)
                raise AttributeError(name)
            return getattr(real(), name)

        module.get_plugins = get_plugins  # type: ignore[attr-defined]
        module.__getattr__ = other  # type: ignore[attr-defined]


if os.environ.get("PYDANTIC_DISABLE_PLUGINS") in _PLUGINS_OFF and \
        _PluginLoaderStandIn.NAME not in sys.modules:
    sys.meta_path.insert(0, _PluginLoaderStandIn())
code_cache.install()  # before typer, pydantic and plateflow define their dataclasses
import typer  # noqa: E402 - after the setting above (typer imports pydantic)
from typer.core import TyperGroup  # noqa: E402

_start_up.end()  # an importer of this module (a test, the web app) keeps its collector

COMMANDS: dict[str, tuple[str, str]] = {
    "translate": ("translate", "Translate a protocol into a verified robot command sequence."),
    "parse": ("parse", "Parse a natural-language protocol into a structured protocol, "
              "offline."),
    "score": ("parse", "Score a parser on benchmark cases (docs/benchmark-format.md): per "
              "case, per op, and the mean."),
    "compile": ("compile", "Compile a structured protocol into the robot's command sequence."),
    "simulate": ("compile", "Run a command sequence on the digital twin and report what "
                 "would happen."),
    "export": ("export", "Write a robot script for a structured protocol: Opentrons or "
               "PyLabRobot."),
    "serve": ("serve", "Start the web app: paste a protocol, lay out the plate, review and "
              "approve."),
    "eval": ("eval", "Measure parsers and validators on a benchmark: Parameter Accuracy, "
             "passes, latency."),
    "report": ("eval", "Redraw the evaluation report of a sweep folder from its results.json."),
    "analyze": ("analyze", "Fit the calibrants of a read plate and report each sample's "
                "concentration."),
    "runs": ("runs", "Look at past translation runs kept in the run store (SQLite or "
                     "PostgreSQL)."),
    "users": ("users", "Manage the accounts of a shared plateflow server: add, list, API "
              "tokens."),
    "verify-bench": ("verify_bench", "Translate every case offline and set its outcome "
                     "beside its benchmark score."),
}
"""Command name -> (module ``plateflow.cli.cmd_<module>``, the line ``--help`` shows)."""


class LazyGroup(TyperGroup):
    """A command group that imports a command's module only when it is asked for."""

    def list_commands(self, ctx: Any) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        command = self.commands.get(cmd_name)
        if command is None and cmd_name in COMMANDS:
            command = self.commands[cmd_name] = _load(cmd_name)
        return command

    def format_commands(self, ctx: Any, formatter: Any) -> None:
        # The short help comes from the table: listing the commands imports none of them.
        with formatter.section("Commands"):
            formatter.write_dl([(name, text) for name, (_, text) in COMMANDS.items()])


class _Typer(typer.Typer):
    """The ``plateflow`` application: start-up (up to a command's own code) without the
    cyclic collector, which is as it was once the call returns or raises (a call that
    never reaches a command, such as ``--help`` or a usage error, freezes nothing)."""

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        _start_up.pause()
        outer, _start_up.in_call = _start_up.in_call, True
        try:
            return super().__call__(*args, **kwargs)
        finally:
            _start_up.in_call = outer
            _start_up.end()


app = _Typer(
    name="plateflow",
    cls=LazyGroup,
    help=(
        "Turn a natural-language microplate protocol (ELISA, Bradford, BCA, dispensing) and a "
        "plate layout into a verified command sequence for a lab robot.\n\n"
        "Typical use, fully offline:\n\n"
        "  plateflow translate examples/elisa_kit_manual.txt "
        "--layout examples/elisa_kit_manual_layout.csv -o out/\n\n"
        "Step by step: 'parse' (text -> structured protocol), 'compile' (-> commands), "
        "'simulate' (digital twin check), 'export' (Opentrons / PyLabRobot script). "
        "Around them: 'serve' (web app), 'eval'/'report' (benchmarks), 'analyze' (plate-reader "
        "data), 'runs' (the run store). Every command has --help with examples.\n\n"
        "Runs are recorded in a run store: by default ~/.plateflow/runs.sqlite, shared by every "
        "checkout on this machine; set PLATEFLOW_HOME=DIR (store DIR/runs.sqlite) or pass "
        "--store PATH to a command to use another, or --no-store to keep no record."
    ),
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    # Plain help for the top level: rich's help renderer alone costs more than the whole
    # start-up budget of ``plateflow --help``.  Each command's own --help stays rich.
    rich_markup_mode=None,
)


@app.callback()
def _main() -> None:
    # A callback makes typer build a group even before any command module is imported.
    pass


def _load(name: str) -> Any:
    """Import the module of command ``name`` and build its click command."""
    from typer.main import get_command_from_info, get_group_from_info

    from plateflow import regex_cache

    # re's own compiles through the on-disk cache from here on: the command's modules and
    # its work (the parser's inline patterns: ~12 ms of a translate's CPU).  Not for the top
    # level's --help, which compiles a few patterns only and would read the whole file.
    regex_cache.install()
    module, _ = COMMANDS[name]
    importlib.import_module(f"plateflow.cli.cmd_{module}")
    for info in app.registered_commands:
        callback = info.callback
        found = info.name or (callback.__name__.replace("_", "-") if callback else None)
        if found == name:
            return _collecting(get_command_from_info(info, pretty_exceptions_short=True,
                                                     rich_markup_mode="rich"))
    for group in app.registered_groups:
        if group.name == name:
            return _collecting(get_group_from_info(group, pretty_exceptions_short=True,
                                                   rich_markup_mode="rich",
                                                   suggest_commands=True))
    raise LookupError(f"plateflow.cli.cmd_{module} does not define the command {name!r}")


def _collecting(command: Any) -> Any:
    """``command``, whose invocation (its arguments parsed) first ends the start-up."""
    invoke = command.invoke

    @functools.wraps(invoke)
    def invoke_collecting(ctx: Any) -> Any:
        _start_up.end(freeze=True)
        return invoke(ctx)

    command.invoke = invoke_collecting
    return command


def one_run(func: F) -> F:
    """Run a command that does one bounded piece of work (one translation) with the cyclic
    collector paused (:func:`plateflow.gcpause.gc_paused`); when the process ends with the
    command, what the work made is frozen at its end, so that neither the next collection
    nor the one at exit scans it (~45 ms of a ``plateflow translate``).  Called any other way
    (CliRunner, a test), nothing is frozen: that process goes on collecting as usual."""

    @functools.wraps(func)
    def run(*args: Any, **kwargs: Any) -> Any:
        from plateflow.gcpause import gc_paused  # not at import: --help loads main alone

        with gc_paused(freeze=_start_up.in_call):
            return func(*args, **kwargs)

    return run  # type: ignore[return-value]
