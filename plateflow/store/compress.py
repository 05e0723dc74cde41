"""A compressed copy of a large JSON record for the run store.

An attempt's record holds its whole command sequence and simulation: about 7.7 MB of
JSON for a 1536-well plate, growing with every command.  Stored as zlib-compressed
bytes it is ~40 times smaller (a plan repeats the same few command shapes), and
compressing at level 1 costs less than writing the uncompressed text did.

Rows written before compression hold the JSON as text; :func:`unpack` reads both, so
an old store needs no migration.
"""

from __future__ import annotations

import zlib

from plateflow.errors import PlateflowError

MAGIC = b"PFZ1"
"""Marks a packed value (and its format) so it is never mistaken for plain JSON bytes."""

LEVEL = 1
"""zlib level: 1 is ~3x faster than the default 6 and still ~40x smaller than the text."""


class CorruptRecordError(PlateflowError):
    """A stored compressed record cannot be read back."""


def pack(text: str) -> bytes:
    """The JSON ``text`` as compressed bytes for a BLOB value."""
    return MAGIC + zlib.compress(text.encode("utf-8"), LEVEL)


def unpack(value: str | bytes | memoryview) -> str:
    """The JSON text of a stored value: a packed copy, or text from an older row."""
    if isinstance(value, str):
        return value
    data = bytes(value)
    if not data.startswith(MAGIC):
        return data.decode("utf-8", errors="strict")
    try:
        return zlib.decompress(data[len(MAGIC):]).decode("utf-8")
    except (zlib.error, UnicodeDecodeError) as exc:
        raise CorruptRecordError(
            f"a stored record is damaged ({exc}): the run store file was changed outside "
            "plateflow; restore it from a backup or remove that run") from None
