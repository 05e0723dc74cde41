"""A model's JSON, as pydantic writes it, with each repeated command object written once.

The compiler emits a repeated transfer as one command object (every wash cycle draws and
empties the same way: :meth:`plateflow.compile.context.CompileContext.aspirate`), so a
1536-well plan lists ~24,000 commands but holds ~5,000 distinct objects.  pydantic
serializes each list entry again; here each distinct command is serialized once and the
list is joined from those pieces, and the rest of the model around it is pydantic's own
output of the other fields.  The bytes are the same as ``to_json`` gives (tests/core
compare them); only where that is certain (a plain command list, a top-level ``exclude``
set) is this way taken, any other case is pydantic's ``to_json`` as it is.

JSON strings never hold a raw newline (it is written ``\\n``), so an indented piece is
moved deeper into the document by indenting after each newline.
"""

from __future__ import annotations

from pydantic import BaseModel

from plateflow.model.commands import CommandSequence

_WORTH = 64
"""Fewer commands than this: pydantic's own pass (the pieces would save nothing)."""


def with_field_json(model: BaseModel, name: str, value: bytes, indent: int | None = None,
                    exclude: set[str] | frozenset[str] = frozenset()) -> bytes:
    """``model``'s JSON (``to_json(model, indent=indent, exclude=exclude)``) where ``value``
    is the JSON already written of its field ``name`` (indented as a top-level document).

    The fields before and after ``name`` are written by pydantic (``include``: in field
    order, as a whole dump writes them) and the three joined as one object.
    """
    serializer = type(model).__pydantic_serializer__
    fields = type(model).model_fields
    if type(model).model_computed_fields or name in exclude or fields[name].exclude:
        # computed fields come after the fields; an excluded field is not written at all
        return serializer.to_json(model, indent=indent, exclude=set(exclude) or None)
    names = list(fields)
    at = names.index(name)
    before = {n for n in names[:at] if n not in exclude}
    after = {n for n in names[at + 1:] if n not in exclude}
    # b'{"a":1}' -> b'"a":1'; indented, b'{\n  "a": 1\n}' -> b'  "a": 1' (b'{}': nothing)
    cut = 1 if indent is None else 2

    def written(part: set[str]) -> list[bytes]:
        if not part:
            return []
        piece = serializer.to_json(model, include=part, indent=indent)[cut:-cut]
        return [piece] if piece else []

    key = b'"' + name.encode() + b'":'
    if indent is None:
        members = [*written(before), key + value, *written(after)]
        return b"{" + b",".join(members) + b"}"
    pad = b"\n" + b" " * indent
    member = b" " * indent + key + b" " + value.replace(b"\n", pad)
    members = [*written(before), member, *written(after)]
    return b"{\n" + b",\n".join(members) + b"\n}"


def sequence_json(sequence: CommandSequence, indent: int | None = None,
                  exclude: set[str] | frozenset[str] = frozenset()) -> bytes:
    """``CommandSequence.__pydantic_serializer__.to_json(sequence, indent=indent,
    exclude=exclude)``, each distinct command object serialized once (see the module doc).
    """
    commands = sequence.commands
    if type(sequence) is not CommandSequence or len(commands) < _WORTH \
            or "commands" in exclude:
        return type(sequence).__pydantic_serializer__.to_json(
            sequence, indent=indent, exclude=set(exclude) or None)
    return with_field_json(sequence, "commands", commands_json(commands, indent), indent,
                           exclude)


def commands_json(commands: list, indent: int | None = None) -> bytes:
    """The JSON list of ``commands`` as a dump of them writes it (each command by its own
    class's serializer, as ``SerializeAsAny`` on the list has it), each object once."""
    if not commands:
        return b"[]"
    # by identity: the list holds every command alive meanwhile
    distinct = {id(command): command for command in commands}
    pieces = {key: type(command).__pydantic_serializer__.to_json(command, indent=indent)
              for key, command in distinct.items()}
    pad = None if indent is None else b"\n" + b" " * indent
    if pad is not None:
        pieces = {key: pad[1:] + piece.replace(b"\n", pad) for key, piece in pieces.items()}
    listed = [pieces[id(command)] for command in commands]
    if pad is None:
        return b"[" + b",".join(listed) + b"]"
    return b"[\n" + b",\n".join(listed) + b"\n]"
