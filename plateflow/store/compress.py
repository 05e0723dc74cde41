"""A compressed copy of a large JSON record for the run store.

An attempt's record holds its whole command sequence and simulation: about 7.7 MB of
JSON for a 1536-well plate, growing with every command.  Stored as zlib-compressed
bytes it is ~40 times smaller (a plan repeats the same few command shapes), and
compressing at level 1 costs less than writing the uncompressed text did.

On PostgreSQL the packed copy is text (a marker, then base64 of the zlib stream), which
its TEXT columns take; on SQLite, whose TEXT columns hold bytes as they are, it is the
marker :data:`BINARY_MAGIC` and the zlib stream itself, a quarter smaller than base64
(issue 15).  Rows written before compression hold the JSON itself; :func:`unpack` reads
all three, so an old store needs no migration.

Which columns are packed: ``attempts.record_json``, and since issue 15 ``runs.record_json``
(the record without its attempts and without the layout, kept once in ``runs.layout_json``)
and ``runs.layout_json`` (~0.2 MB of JSON for 1536 wells, ~20 times smaller packed).
"""

from __future__ import annotations

import base64
import binascii
import zlib

from plateflow.errors import PlateflowError

MAGIC = "PFZ1:"
"""Marks a packed value (and its format) so it is never mistaken for plain JSON bytes."""

LEVEL = 1
"""zlib level: 1 is ~3x faster than the default 6 and still ~40x smaller than the text."""


class CorruptRecordError(PlateflowError):
    """A stored compressed record cannot be read back."""


BINARY_MAGIC = b"PFZB"
"""Marks a packed value stored as bytes (SQLite): the zlib stream follows directly."""


def pack(text: str | bytes, *, binary: bool = False) -> str | bytes:
    """The JSON ``text`` (or its UTF-8 bytes, as pydantic serializes it) compressed: bytes
    where ``binary`` (a SQLite store), else a base64-encoded text value (PostgreSQL's TEXT
    columns take no bytes)."""
    data = zlib.compress(text.encode("utf-8") if isinstance(text, str) else text, LEVEL)
    if binary:
        return BINARY_MAGIC + data
    return MAGIC + base64.b64encode(data).decode("ascii")


def is_packed(value: str | bytes | memoryview | None) -> bool:
    """Whether a stored value is a packed copy (not the JSON text of an older row)."""
    if value is None:
        return False
    if isinstance(value, str):
        return value.startswith(MAGIC)
    head = bytes(value[:len(MAGIC)])
    return head.startswith(BINARY_MAGIC) or head == MAGIC.encode("ascii")


def unpack(value: str | bytes | memoryview) -> str:
    """The JSON text of a stored value: a packed copy, or text from an older row."""
    try:
        if not isinstance(value, str):
            data = bytes(value)
            if data.startswith(BINARY_MAGIC):
                return zlib.decompress(data[len(BINARY_MAGIC):]).decode("utf-8")
            value = data.decode("utf-8", errors="strict")
        if not value.startswith(MAGIC):
            return value
        return zlib.decompress(base64.b64decode(value[len(MAGIC):], validate=True)).decode("utf-8")
    except (zlib.error, binascii.Error, UnicodeDecodeError) as exc:
        raise CorruptRecordError(
            f"a stored record is damaged ({exc}): the run store file was changed outside "
            "plateflow; restore it from a backup or remove that run") from None
