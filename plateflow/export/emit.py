"""The one way values get into generated robot scripts.

An exported script is Python that the operator runs (and that ``plateflow export``
runs to verify it), so every value written into it — a reagent name from a parser
or a model, a label from a platform file, a volume — goes through one of these
functions, each safe for the place it lands in:

* :func:`comment` — a ``#`` comment that stays one line, whatever the text holds;
* :func:`literal` — a Python string literal (``repr``, which escapes every
  non-printable character, line and paragraph separators included);
* :func:`number` — a finite number, written so that it reads back exactly;
* :func:`ident` — a Python identifier made from a name (ASCII, never a keyword);
* :func:`symbol` — a name the script uses as code (a labware factory, a load name
  used as a class): it must already be an identifier, or the export is refused;
* :func:`docstring` — a module docstring from lines of free text.

:func:`audit` is the second lock: it parses a finished script with :mod:`ast` and
refuses anything the exporters never write (other imports, ``exec``, dunder access,
calls on names they do not define).
"""

from __future__ import annotations

import ast
import keyword
import math
import unicodedata
from collections.abc import Iterable

from plateflow.errors import PlatformError


def one_line(text: object) -> str:
    """``text`` as one line of printable characters: controls and separators become spaces."""
    out = []
    for ch in str(text):
        category = unicodedata.category(ch)
        # Cc/Cf/Cs/Co/Cn: controls, format marks (bidi overrides), surrogates, private,
        # unassigned; Zl/Zp: the Unicode line and paragraph separators. Any of them can
        # end a line for some reader (an editor, the Opentrons App, str.splitlines).
        out.append(" " if category[0] == "C" or category in ("Zl", "Zp") else ch)
    return "".join(out)


def comment(text: object) -> str:
    """A one-line ``#`` comment holding ``text``."""
    return "# " + one_line(text).strip()


def literal(text: object) -> str:
    """A Python string literal whose value is ``str(text)``."""
    return repr(str(text))


def number(value: float | int) -> str:
    """A finite number as Python source; it reads back to the same float."""
    as_float = float(value)
    if not math.isfinite(as_float):
        raise PlatformError(f"cannot write the number {value!r} into a robot script: "
                            "volumes, times and temperatures must be finite")
    if as_float == int(as_float) and abs(as_float) < 1e15:
        return str(int(as_float))
    return repr(as_float)


def integer(value: int | float) -> str:
    """A whole number (a count, a slot) as Python source."""
    if isinstance(value, bool) or float(value) != int(value):
        raise PlatformError(f"expected a whole number for the robot script, got {value!r}")
    return str(int(value))


def boolean(value: object) -> str:
    """``True`` or ``False``."""
    return "True" if bool(value) else "False"


def ident(text: object, prefix: str = "v") -> str:
    """A Python identifier made from ``text`` (letters, digits and ``_``, ASCII only)."""
    cleaned = "".join(ch if (ch.isascii() and ch.isalnum()) else "_"
                      for ch in str(text).lower()).strip("_")
    if not cleaned or cleaned[0].isdigit() or keyword.iskeyword(cleaned):
        cleaned = f"{prefix}_{cleaned}"
    return cleaned


def symbol(text: str, what: str) -> str:
    """``text`` unchanged if it is a plain ASCII identifier; otherwise the export is refused."""
    if not (text.isascii() and text.isidentifier()) or keyword.iskeyword(text):
        raise PlatformError(f"{what} {text!r} is not a plain Python name: fix the platform "
                            "file (letters, digits and '_' only)")
    return text


def docstring(lines: Iterable[str]) -> str:
    """A triple-quoted module docstring holding ``lines`` as free text."""
    # Quotes and backslashes are the only characters that can end or bend a
    # triple-quoted string; the text is for people, so plain substitutes do.
    body = "\n".join(one_line(line).rstrip().replace("\\", "/").replace('"', "'")
                     for line in lines)
    return f'"""{body}\n"""'


# --- the second lock: what a generated script may contain ---------------------------------

_FORBIDDEN_NAMES = frozenset({
    "exec", "eval", "compile", "__import__", "open", "globals", "locals", "vars", "getattr",
    "setattr", "delattr", "breakpoint", "memoryview", "importlib", "os", "sys",
    "subprocess", "socket", "shutil", "builtins", "__builtins__",
})


def audit(script: str, *, imports: Iterable[str], where: str = "exported script") -> None:
    """Refuse a generated script that holds anything its exporter never writes.

    ``imports`` lists the modules the script may import from (``opentrons``,
    ``asyncio``, ``pylabrobot...``).  Raises PlatformError naming the line.
    """
    allowed = tuple(imports)
    try:
        tree = ast.parse(script)
    except SyntaxError as exc:
        raise PlatformError(f"{where} does not parse as Python (line {exc.lineno}: "
                            f"{exc.msg}); this is a plateflow bug, please report it") from None
    for node in ast.walk(tree):
        line = getattr(node, "lineno", "?")
        if isinstance(node, ast.Import | ast.ImportFrom):
            modules = ([alias.name for alias in node.names] if isinstance(node, ast.Import)
                       else [node.module or ""])
            for module in modules:
                if not any(module == ok or module.startswith(ok + ".") for ok in allowed):
                    raise PlatformError(f"{where}, line {line}: imports {module!r}, which "
                                        "plateflow never writes; export refused")
        elif isinstance(node, ast.Name) and node.id in _FORBIDDEN_NAMES:
            raise PlatformError(f"{where}, line {line}: uses {node.id!r}, which plateflow "
                                "never writes; export refused")
        elif isinstance(node, ast.Attribute) and node.attr.startswith("__"):
            raise PlatformError(f"{where}, line {line}: touches {node.attr!r}, which "
                                "plateflow never writes; export refused")
        elif isinstance(node, ast.Lambda | ast.Global | ast.Nonlocal | ast.Delete):
            raise PlatformError(f"{where}, line {line}: holds a {type(node).__name__}, "
                                "which plateflow never writes; export refused")
