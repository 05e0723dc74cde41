"""A compressed copy of a large JSON record for the run store.

An attempt's record holds its whole command sequence and simulation: about 7.7 MB of
JSON for a 1536-well plate, growing with every command.  Stored as zlib-compressed
bytes it is ~40 times smaller (a plan repeats the same few command shapes), and
compressing at level 1 costs less than writing the uncompressed text did.

The packed copy is text (a marker, then base64 of the zlib stream), so the same TEXT
column holds it on SQLite and PostgreSQL.  Rows written before compression hold the
JSON itself; :func:`unpack` reads both, so an old store needs no migration.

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


def pack(text: str) -> str:
    """The JSON ``text`` as a compressed, base64-encoded text value."""
    return MAGIC + base64.b64encode(zlib.compress(text.encode("utf-8"), LEVEL)).decode("ascii")


def is_packed(value: str | bytes | memoryview | None) -> bool:
    """Whether a stored value is a packed copy (not the JSON text of an older row)."""
    if value is None:
        return False
    if isinstance(value, str):
        return value.startswith(MAGIC)
    return bytes(value[:len(MAGIC)]) == MAGIC.encode("ascii")


def unpack(value: str | bytes | memoryview) -> str:
    """The JSON text of a stored value: a packed copy, or text from an older row."""
    if not isinstance(value, str):
        value = bytes(value).decode("utf-8", errors="strict")
    if not value.startswith(MAGIC):
        return value
    try:
        return zlib.decompress(base64.b64decode(value[len(MAGIC):], validate=True)).decode("utf-8")
    except (zlib.error, binascii.Error, UnicodeDecodeError) as exc:
        raise CorruptRecordError(
            f"a stored record is damaged ({exc}): the run store file was changed outside "
            "plateflow; restore it from a backup or remove that run") from None
