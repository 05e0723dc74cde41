"""The parser's word tables are read through one loader, once per process each."""

from __future__ import annotations

from plateflow.parse import additions, group_targets, lexicons, plate_headings, plates


def test_a_table_two_modules_use_is_parsed_once(monkeypatch):
    """``groups.yaml`` (additions, group_targets) and ``plates.yaml`` (plates, plate_headings)
    each feed two modules' patterns: one parse of the file serves both."""
    read: list[str] = []
    real = lexicons.safe_load

    def counting(text: str):
        read.append(text)
        return real(text)

    monkeypatch.setattr(lexicons, "safe_load", counting)
    lexicons.lexicon.cache_clear()
    for builder in (additions._words, group_targets._table, plates._lexicon,
                    plate_headings._preparation_words):
        builder.cache_clear()
        builder()
    try:
        assert len(read) == 3  # additions.yaml, groups.yaml, plates.yaml
        assert len(set(read)) == len(read)
        assert lexicons.lexicon("groups.yaml") is lexicons.lexicon("groups.yaml")
        assert group_targets._table() is lexicons.lexicon("groups.yaml")
    finally:
        for builder in (additions._words, group_targets._table, plates._lexicon,
                        plate_headings._preparation_words):
            builder.cache_clear()  # (the next user rebuilds them from the real loader)
        lexicons.lexicon.cache_clear()
