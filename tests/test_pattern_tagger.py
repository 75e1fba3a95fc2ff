"""The tagger's lexicon copy: the same entries as textblob's own parse, and never trusted when stale."""

from __future__ import annotations

import marshal
from pathlib import Path

import pytest

from htask.ontology import pattern_tagger


def _fresh_lexicon() -> dict:
    from textblob._text import Lexicon

    return Lexicon(path=pattern_tagger.english_parser().lexicon.path)


@pytest.fixture
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("HTASK_CACHE", str(tmp_path))
    return tmp_path / "tagger" / "lexicon.marshal"


def test_the_copy_holds_exactly_what_textblob_parses(cache: Path) -> None:
    parsed = dict(_fresh_lexicon().items())  # textblob's own lazy load
    first = _fresh_lexicon()
    pattern_tagger._fill_lexicon(first)  # parses, writes the copy
    assert cache.is_file()
    second = _fresh_lexicon()
    pattern_tagger._fill_lexicon(second)  # reads the copy
    assert dict.copy(second) == dict.copy(first) == parsed
    assert len(parsed) > 90_000


def test_a_stale_or_damaged_copy_is_replaced_by_a_parse(cache: Path) -> None:
    lexicon = _fresh_lexicon()
    key = pattern_tagger._lexicon_key(lexicon.path)
    cache.parent.mkdir(parents=True)
    cache.write_bytes(marshal.dumps([[key[0], key[1] + 1, key[2]], {"tea": "VB"}]))  # another file's copy
    pattern_tagger._fill_lexicon(lexicon)
    assert dict.get(lexicon, "tea") == "NN" and dict.__len__(lexicon) > 90_000
    cache.write_bytes(b"\x00not marshal")
    damaged = _fresh_lexicon()
    pattern_tagger._fill_lexicon(damaged)
    assert dict.get(damaged, "tea") == "NN"
    assert marshal.loads(cache.read_bytes())[0] == key  # rewritten from the parse


def test_an_unwritable_cache_still_tags(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("HTASK_CACHE", str(blocker))
    lexicon = _fresh_lexicon()
    pattern_tagger._fill_lexicon(lexicon)
    assert dict.get(lexicon, "tea") == "NN"
